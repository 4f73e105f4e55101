#include "tmprl/learning/build_info.hpp"

#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/planning/task_planner.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/version.hpp"

namespace tmprl::learning {

std::vector<std::pair<std::string, std::string>> buildInfo() {
  return {{"tmprl", version()},
          {"revision", gitRevision()},
          {"bullet", sim::bulletVersion()},
          {"ompl", planning::omplVersion()},
          {"clingo", planning::clingoVersion()}};
}

}  // namespace tmprl::learning
