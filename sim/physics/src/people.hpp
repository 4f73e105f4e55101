#pragma once
// The people of a world as they walk (private to tmprl::sim): who is in the world, where each is
// heading, its velocity by the social force (social_force.hpp, at the steering rate) and its
// position (every physics step, kept out of walls, closed doors and the robot). It knows no
// Bullet: the world moves a kinematic body per walker to where it says, so that the robot's
// contacts and its lidar see them.
//
// A walker is a person of the world file's `people:` (walking its route) or a member of a
// `crowds:` entry (wandering its regions over a roadmap of free points, with pauses). Crowds
// enter through their exits one by one as their window opens and leave through the nearest exit
// as it closes; a person enters and leaves at its route's first waypoint. docs/people.md.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "robot_disc.hpp"
#include "tmprl/rng.hpp"
#include "tmprl/sim/social_force.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::sim {

/// Oriented boxes (walls, obstacles, doors) in square buckets, for nearest-point queries.
class BoxIndex {
 public:
  struct Box {
    world::Vec2 centre, axis;  // axis: unit direction of the half length
    double half_length = 0.0, half_width = 0.0;
    int door = -1;  // the door this box is, or -1
    world::Vec2 nearest(const world::Vec2& p) const;
  };
  /// Which boxes to index.
  enum class Parts { All, Statics, Doors };
  explicit BoxIndex(const world::WorldSpec& spec, Parts parts = Parts::All, double bucket = 1.0);
  const std::vector<Box>& boxes() const { return boxes_; }
  /// Calls f(box) once for every box that may come within `reach` of p.
  template <class F>
  void near(const world::Vec2& p, double reach, F&& f) const;
  /// Distance from p to the nearest box, counting doors only where `door_closed` says so (and
  /// every door when it is empty); `cap` when none is within cap.
  double clearance(const world::Vec2& p, const std::vector<char>& door_closed, double cap) const;

 private:
  std::vector<Box> boxes_;
  world::Vec2 origin_ = world::Vec2::Zero();
  double bucket_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;
  mutable std::vector<unsigned> seen_;  // per box: the last query that visited it
  mutable unsigned query_ = 0;
};

/// For every cell of a grid over the world, the two static boxes (walls, obstacles) and the
/// door nearest the cell within reach: a walker finds its walls in O(1), and measures them
/// exactly.
class WallField {
 public:
  WallField(const world::WorldSpec& spec, const BoxIndex& statics, const BoxIndex& doors, double reach,
            double cell = 0.1);
  /// The boxes near p's cell (up to two; fewer where nothing is within reach).
  int boxesNear(const world::Vec2& p, const BoxIndex::Box* out[2]) const;
  /// The door nearest p's cell within reach, or -1.
  int door(const world::Vec2& p) const;

 private:
  int cellOf(const world::Vec2& p) const;

  std::vector<BoxIndex::Box> boxes_;
  world::Vec2 origin_ = world::Vec2::Zero();
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::int32_t> first_, second_;  // indices into boxes_, -1 for none
  std::vector<std::int16_t> door_;
};

/// A crowd's roadmap: free points of its regions on a lattice, their neighbours in sight, and
/// the next point toward every other (all-pairs shortest paths).
struct CrowdMap {
  std::vector<world::Vec2> nodes;
  std::vector<int> next;        // next[from * n + to]: the next node on the way, -1 if none
  std::vector<double> dist;     // dist[from * n + to], metres along the roadmap
  std::vector<int> exit_nodes;  // the nodes nearest the crowd's exits
  int size() const { return static_cast<int>(nodes.size()); }
  int nearestNode(const world::Vec2& p) const;
};

CrowdMap buildCrowdMap(const world::CrowdSpec& crowd, const world::WorldSpec& spec, const BoxIndex& boxes);

class People {
 public:
  struct Walker {
    enum class State { Away, Walking, Pausing, Leaving };
    std::string name;
    int crowd = -1;   // index into WorldSpec::crowds, or -1
    int person = -1;  // index into WorldSpec::people, or -1
    world::PedestrianBody body;
    double speed = 1.2;  // preferred, m/s
    State state = State::Away;
    world::Vec2 position = world::Vec2::Zero(), velocity = world::Vec2::Zero();
    int waypoint = 0, step = 1;  // a route's next waypoint and its direction along the route
    int at = -1, goal = -1;      // a crowd member's last roadmap node and where it heads
    double until = 0.0;          // end of a pause, or when an Away member may enter
    bool present() const { return state != State::Away; }
  };

  People(const world::WorldSpec& spec, const SocialForceParams& params);

  /// The walkers present at the start: those whose window holds `time_of_day` (absolute seconds
  /// of day, which may run past midnight), placed away from the robots.
  void reset(Rng rng, double time_of_day, const RobotDiscs& robots);

  /// A steering tick (10 Hz): who enters (appended to `entered`, placed at their door) and leaves
  /// (`left`), and every present walker's velocity until the next tick, `period` seconds on, by
  /// the social force. Walkers far from every robot (not near(), below) then move the whole
  /// period at once: they are where they should be at the next tick, when the lidar looks.
  void steer(double time_of_day, double period, const RobotDiscs& robots,
             const std::vector<char>& door_closed, std::vector<int>& entered, std::vector<int>& left);
  /// One physics step of dt for the walkers near a robot: each moves at its velocity, kept out
  /// of walls, obstacles, closed doors and the robots (it stops where it would overlap one, and
  /// yields to the robot).
  void move(double dt, const RobotDiscs& robots, const std::vector<char>& door_closed);
  /// Whether walker i is within `zone` metres of touching some robot: such a walker moves every
  /// physics step, and is a body in the physics.
  bool near(int i, const RobotDiscs& robots, double zone) const;

  const std::vector<Walker>& walkers() const { return walkers_; }
  /// The walkers' random stream as it stands (a world's reset without a seed goes on with it).
  const Rng& rng() const { return rng_; }
  int presentCount() const;

 private:
  bool shouldBeHere(const Walker& w, double time_of_day) const;
  world::Vec2 target(Walker& w, double time_of_day, const RobotDiscs& robots);
  void enterOrLeave(double time_of_day, const RobotDiscs& robots, std::vector<int>& entered);
  bool spotFree(const world::Vec2& p, double radius, const RobotDiscs& robots, double robot_gap) const;
  void pickGoal(Walker& w);
  void fillBuckets();
  void moveOne(Walker& w, double dt, const RobotDiscs& robots, const std::vector<char>& door_closed);
  BoxIndex::Box doorBox(int d) const;
  world::Vec2 acceleration(int i, const world::Vec2& goal, const RobotDiscs& robots,
                           const std::vector<char>& door_closed);

  const world::WorldSpec* spec_;
  SocialForceParams params_;
  BoxIndex boxes_;       // everything: for roadmaps
  BoxIndex door_boxes_;  // the doors, which open and close
  WallField walls_;      // the static rest, precomputed
  // Neighbour buckets of the present walkers, rebuilt every step.
  double bucket_ = 2.5;
  world::Vec2 bucket_origin_ = world::Vec2::Zero();
  int bnx_ = 1, bny_ = 1;
  std::vector<std::vector<int>> buckets_;
  std::vector<CrowdMap> maps_;  // by crowd
  std::vector<Walker> walkers_;
  std::vector<char> was_active_;  // by crowd: its window held at the last step
  std::vector<char> near_;        // by walker: near a robot at the last tick
  Rng rng_;
};

}  // namespace tmprl::sim
