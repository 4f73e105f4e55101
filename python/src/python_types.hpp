#pragma once
// Conversions shared by the binding files: poses as (x, y, yaw) tuples, places by name, doors by
// name or index, times of day as HH:MM[:SS] text.
#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::python {

pybind11::tuple toTuple(const world::Pose2& p);
world::Pose2 toPose(const pybind11::sequence& s);
/// A place name (landmark or DOOR@REGION) or an (x, y, yaw) sequence; ValueError otherwise.
world::Pose2 placeOrPose(const world::WorldSpec& spec, const pybind11::object& where);
/// A door's index from its name or index; ValueError / IndexError otherwise.
int doorOf(const world::WorldSpec& spec, const pybind11::object& door);
/// Seconds since midnight; ValueError for anything but HH:MM[:SS].
double timeOfDayArg(const std::string& text);
/// The `time_of_day=` argument, or its old spelling `at=`, as seconds since midnight; nullopt
/// when neither is given. Both at once is a ValueError.
std::optional<double> timeOfDayArg(const std::optional<std::string>& time_of_day,
                                   const std::optional<std::string>& at);
/// {"robot_moving": n, "robot_stopped": n, "total": n}
pybind11::dict personContacts(const sim::PersonContacts& c);

}  // namespace tmprl::python
