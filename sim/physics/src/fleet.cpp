#include "fleet.hpp"

#include <cmath>

namespace tmprl::sim::detail {
namespace {
// A robot-robot touch is a contact point this close (metres; negative is penetration), as a
// robot-person touch is.
constexpr double kTouchDistance = 0.005;
}  // namespace

Fleet::Fleet(const world::WorldSpec& spec) : spec_(spec) {
  const int n = spec.robotCount();
  for (int r = 0; r < n; ++r) {
    bases_.push_back(std::make_unique<RobotBase>(spec.robotModel(r)));
    names_.push_back(spec.robotName(r));
  }
  discs_.resize(n);
  bodies_.resize(n);
  touching_.assign(static_cast<std::size_t>(n) * n, 0);
}

int Fleet::find(const std::string& name) const {
  for (int r = 0; r < size(); ++r)
    if (names_[r] == name) return r;
  return -1;
}

void Fleet::build(BulletWorld& bullet) {
  for (int r = 0; r < size(); ++r) {
    bases_[r]->build(bullet, spec_.robotStart(r), r);
    bodies_[r] = bases_[r]->body();
  }
}

void Fleet::applyCommands(double dt) {
  for (auto& b : bases_) b->applyCommand(dt);
}

void Fleet::moved() {
  for (auto& b : bases_) b->moved();
}

bool Fleet::atRest() const {
  for (const auto& b : bases_)
    if (!b->atRest()) return false;
  return true;
}

const RobotDiscs& Fleet::discs() {
  for (int r = 0; r < size(); ++r) {
    const world::Pose2 p = bases_[r]->pose();
    // The velocity is for the other robots of a fleet (a closer waits for one coming): a world of
    // one robot does not pay for it on every step.
    const Vec2 velocity = size() > 1 ? Vec2(bases_[r]->drive().twist().v * p.heading()) : Vec2::Zero();
    discs_[r] = {p.position, bases_[r]->model().footprint_radius, velocity};
  }
  return discs_;
}

// A touch is robot a's (or b's, or both's) when, as it began, its wheels drove it toward the other
// faster than kRobotMovingInto.
void Fleet::countTouches(BulletWorld& bullet, double time) {
  const int n = size();
  if (n < 2) return;
  now_.assign(touching_.size(), 0);
  for (int m = 0; m < bullet.dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* man = bullet.dispatcher.getManifoldByIndexInternal(m);
    if (man->getBody0()->getUserIndex() != kRobot || man->getBody1()->getUserIndex() != kRobot) continue;
    double closest = std::numeric_limits<double>::infinity();
    for (int p = 0; p < man->getNumContacts(); ++p)
      closest = std::min<double>(closest, man->getContactPoint(p).getDistance());
    if (!(closest <= kTouchDistance)) continue;
    const int i = man->getBody0()->getUserIndex2(), j = man->getBody1()->getUserIndex2();
    now_[static_cast<std::size_t>(std::min(i, j)) * n + std::max(i, j)] = 1;
  }
  auto movingInto = [&](int self, int other) {
    const world::Pose2 p = bases_[self]->pose();
    const Vec2 toward = (bases_[other]->pose().position - p.position).normalized();
    const double v = bases_[self]->drive().twist().v;
    return Vec2(v * std::cos(p.yaw), v * std::sin(p.yaw)).dot(toward) > kRobotMovingInto;
  };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const std::size_t k = static_cast<std::size_t>(a) * n + b;
      if (now_[k] && !touching_[k]) touches_.push_back({time, a, b, movingInto(a, b), movingInto(b, a)});
      touching_[k] = now_[k];
    }
}

void Fleet::reset() {
  for (auto& b : bases_) b->drive().reset();
  touches_.clear();
  std::fill(touching_.begin(), touching_.end(), 0);
}

}  // namespace tmprl::sim::detail
