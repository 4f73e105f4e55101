#pragma once
// The timed door controller. open_door asks for a door; the controller draws how long it will
// take from the door's open-time distribution (a normal truncated at zero, by rejection), and
// the door opens once that much simulated time has passed. A `never` door stays shut.
// All draws come from the stream handed in; reset() closes every door.

#include <limits>
#include <vector>

#include "tmprl/sim/rng.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::sim {

using world::OpenTimeSpec;

enum class DoorState { Closed, Opening, Open };

const char* toString(DoorState s);

class DoorController {
 public:
  DoorController(std::vector<OpenTimeSpec> open_times, Rng rng);

  /// Asks door `d` to open at simulated time `now`. Returns the time at which it will open
  /// (+inf for a door that never opens). Asking again while it opens, or once open, changes
  /// nothing and returns the same time.
  double request(int d, double now);
  /// Opens every door whose time has come; appends the doors that opened now to `opened`.
  void update(double now, std::vector<int>& opened);

  DoorState state(int d) const { return doors_[d].state; }
  bool isOpen(int d) const { return doors_[d].state == DoorState::Open; }
  /// When door d opens (or opened); +inf if not requested or never.
  double openTime(int d) const { return doors_[d].open_at; }
  int size() const { return static_cast<int>(doors_.size()); }

  /// Closes every door and forgets every request. The random stream goes on unless reseeded.
  void reset();
  void reseed(Rng rng) { rng_ = rng; }

  /// One draw from a door's open-time distribution, in seconds (+inf for never).
  static double drawOpenDelay(const OpenTimeSpec& spec, Rng& rng);

 private:
  struct Door {
    OpenTimeSpec spec;
    DoorState state = DoorState::Closed;
    double open_at = std::numeric_limits<double>::infinity();
  };
  std::vector<Door> doors_;
  Rng rng_;
};

}  // namespace tmprl::sim
