#pragma once
// The robots of a sim::World as one of its parts (private to tmprl::sim; docs/fleet.md): a base
// per robot of the fleet, in fleet order (robot 0 first, built where the world of one robot
// builds its robot), where each stands as the other parts ask for it, and the touches between
// robots, each counted as it begins with who moved into whom.

#include <memory>
#include <string>
#include <vector>

#include "bullet_world.hpp"
#include "robot_base.hpp"
#include "robot_disc.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::sim::detail {

class Fleet {
 public:
  explicit Fleet(const world::WorldSpec& spec);

  int size() const { return static_cast<int>(bases_.size()); }
  RobotBase& base(int robot) { return *bases_.at(robot); }
  const RobotBase& base(int robot) const { return *bases_.at(robot); }
  const std::string& name(int robot) const { return names_.at(robot); }
  /// The robot of this name, or -1.
  int find(const std::string& name) const;

  /// Adds every robot's body to `bullet`, at rest at its start, in fleet order.
  void build(BulletWorld& bullet);
  /// Each base's wheels after dt, and its body's velocity from them (before the physics step).
  void applyCommands(double dt);
  /// After the physics step: each base reads its pose again.
  void moved();
  /// Every base stood still through the last step, commanded to stay so.
  bool atRest() const;
  /// Where each robot stands now (read from the bases on each call), and each one's body.
  const RobotDiscs& discs();
  const std::vector<const btRigidBody*>& bodies() const { return bodies_; }
  /// After the physics step: the touches between robots that began in it, stamped `time`.
  void countTouches(BulletWorld& bullet, double time);
  const std::vector<RobotTouch>& touches() const { return touches_; }
  /// Every drive at rest, the touches forgotten (the bodies are rebuilt by build()).
  void reset();

 private:
  const world::WorldSpec& spec_;
  std::vector<std::unique_ptr<RobotBase>> bases_;
  std::vector<std::string> names_;
  RobotDiscs discs_;
  std::vector<const btRigidBody*> bodies_;
  std::vector<RobotTouch> touches_;
  std::vector<char> touching_, now_;  // by pair (a * size + b, a < b): after the last step; scratch
};

}  // namespace tmprl::sim::detail
