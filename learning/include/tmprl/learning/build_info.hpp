#pragma once
// Which build wrote a result: tmprl's version and git revision, and the versions of Bullet, OMPL
// and clingo in use. `tmprl --version` prints it; summary.json and timing.json record it under
// "build".

#include <string>
#include <utility>
#include <vector>

namespace tmprl::learning {

/// (name, version) pairs, in a fixed order: tmprl, revision, bullet, ompl, clingo.
std::vector<std::pair<std::string, std::string>> buildInfo();

}  // namespace tmprl::learning
