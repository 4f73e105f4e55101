// Worlds and the physics from Python: LoadError, WorldSpec, load_world and World.
//
// Poses cross as (x, y, yaw) tuples, yaw in radians; doors are named or indexed; scans are
// numpy float32 arrays. World.step and World.step_for release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "python_types.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/clock.hpp"
#include "tmprl/world/world_loader.hpp"

namespace py = pybind11;

namespace tmprl::python {

py::tuple toTuple(const world::Pose2& p) {
  return py::make_tuple(p.position.x(), p.position.y(), p.yaw);
}

world::Pose2 toPose(const py::sequence& s) {
  if (py::len(s) != 3) throw py::value_error("a pose is (x, y, yaw), yaw in radians");
  return {{s[0].cast<double>(), s[1].cast<double>()}, s[2].cast<double>()};
}

world::Pose2 placeOrPose(const world::WorldSpec& spec, const py::object& where) {
  if (py::isinstance<py::str>(where)) {
    std::string error;
    if (const auto pose = spec.placePose(where.cast<std::string>(), &error)) return *pose;
    throw py::value_error(error);
  }
  return toPose(where.cast<py::sequence>());
}

int doorOf(const world::WorldSpec& spec, const py::object& door) {
  int d = -1;
  if (py::isinstance<py::str>(door)) {
    d = spec.doorIndex(door.cast<std::string>());
    if (d < 0) throw py::value_error(spec.unknownDoor(door.cast<std::string>()));
    return d;
  }
  d = door.cast<int>();
  if (d < 0 || d >= static_cast<int>(spec.doors.size()))
    throw py::index_error("door index " + std::to_string(d) + " out of range");
  return d;
}

double timeOfDayArg(const std::string& text) {
  const auto t = world::parseTimeOfDay(text);
  if (!t) throw py::value_error("expected a time of day HH:MM or HH:MM:SS, not '" + text + "'");
  return *t;
}

std::optional<double> timeOfDayArg(const std::optional<std::string>& time_of_day,
                                   const std::optional<std::string>& at) {
  if (time_of_day && at) throw py::value_error("give time_of_day= or its old spelling at=, not both");
  if (time_of_day) return timeOfDayArg(*time_of_day);
  if (at) return timeOfDayArg(*at);
  return std::nullopt;
}

namespace {

world::WorldSpec loadByName(const std::string& name_or_path) {
  return world::loadWorld(world::resolveWorldPath(name_or_path));
}

py::dict contactsDict(const sim::PersonContacts& c) {
  py::dict d;
  d["robot_moving"] = c.robot_moving;
  d["robot_stopped"] = c.robot_stopped;
  d["total"] = c.total();
  return d;
}

void bindSpec(py::module_& m) {
  py::class_<world::WorldSpec>(m, "WorldSpec", "A loaded, validated world file")
      .def_readonly("name", &world::WorldSpec::name)
      .def_property_readonly("regions",
                             [](const world::WorldSpec& w) {
                               std::vector<std::string> out;
                               for (const auto& r : w.regions) out.push_back(r.name);
                               return out;
                             })
      .def_property_readonly("doors",
                             [](const world::WorldSpec& w) {
                               std::vector<std::string> out;
                               for (const auto& d : w.doors) out.push_back(d.name);
                               return out;
                             })
      .def_property_readonly("landmarks",
                             [](const world::WorldSpec& w) {
                               std::vector<std::string> out;
                               for (const auto& l : w.landmarks) out.push_back(l.name);
                               return out;
                             })
      .def_property_readonly("start", [](const world::WorldSpec& w) { return toTuple(w.start); })
      .def_property_readonly("has_people", &world::WorldSpec::hasPeople)
      .def(
          "region_kind",
          [](const world::WorldSpec& w, const std::string& region) {
            const int r = w.regionIndex(region);
            if (r < 0) throw py::value_error(w.unknownRegion(region));
            return w.regions[r].kind;
          },
          py::arg("region"), "\"room\" or \"corridor\"")
      .def(
          "door_regions",
          [](const world::WorldSpec& w, const py::object& door) {
            const auto& d = w.doors[doorOf(w, door)];
            return py::make_tuple(w.regions[d.regions[0]].name, w.regions[d.regions[1]].name);
          },
          py::arg("door"), "The two regions a door joins")
      .def(
          "place",
          [](const world::WorldSpec& w, const std::string& name) {
            return toTuple(placeOrPose(w, py::str(name)));
          },
          py::arg("name"), "A landmark's pose, or DOOR@REGION's approach pose, as (x, y, yaw)")
      .def("__repr__", [](const world::WorldSpec& w) {
        return "<tmprl.WorldSpec '" + w.name + "': " + std::to_string(w.regions.size()) + " regions, " +
               std::to_string(w.doors.size()) + " doors, " + std::to_string(w.landmarks.size()) +
               " landmarks>";
      });
  m.def("load_world", &loadByName, py::arg("name_or_path"),
        "Loads a world file: a path, or the name of a file in tmprl's worlds/ (\"office\"). "
        "A broken file raises LoadError with its file:line:col: error: messages.");
}

// A robot of the world by number or name.
int robotOf(const sim::World& w, const py::object& robot) {
  if (py::isinstance<py::str>(robot)) {
    const std::string name = robot.cast<std::string>();
    const int r = w.robotIndex(name);
    if (r < 0) throw py::key_error("no robot '" + name + "'");
    return r;
  }
  const int r = robot.cast<int>();
  if (r < 0 || r >= w.robotCount()) throw py::index_error("no robot " + std::to_string(r));
  return r;
}

// The world's clock and episodes: construction, stepping, the time of day, reset.
void bindWorldTime(py::class_<sim::World>& cls) {
  cls.def(py::init([](const world::WorldSpec& spec, std::uint64_t seed,
                      const std::optional<std::string>& time_of_day, const std::optional<std::string>& at,
                      bool quiet_jumps) {
            sim::WorldConfig c;
            c.time_of_day = timeOfDayArg(time_of_day, at).value_or(world::kDefaultTimeOfDay);
            c.quiet_jumps = quiet_jumps;
            return std::make_unique<sim::World>(spec, seed, c);
          }),
          py::arg("spec"), py::arg("seed") = 1, py::kw_only(), py::arg("time_of_day") = py::none(),
          py::arg("at") = py::none(), py::arg("quiet_jumps") = true);
  cls.def_property_readonly("spec", &sim::World::spec, py::return_value_policy::reference_internal);
  cls.def(
      "step",
      [](sim::World& w, std::int64_t n) {
        for (std::int64_t i = 0; i < n; ++i) w.step();
      },
      py::arg("n") = 1, py::call_guard<py::gil_scoped_release>(), "n physics steps of dt");
  cls.def("step_for", &sim::World::stepFor, py::arg("seconds"), py::call_guard<py::gil_scoped_release>(),
          "Steps until at least `seconds` more simulated time has passed, jumping over quiet time "
          "(the same outcome as stepping); returns the steps");
  cls.def_property_readonly("steps_skipped", &sim::World::stepsSkipped,
                            "Steps skipped over quiet time since construction or reset");
  cls.def("time", &sim::World::time, "Simulated seconds since construction or reset");
  cls.def_property_readonly("dt", &sim::World::dt);
  cls.def(
      "time_of_day", [](const sim::World& w) { return world::formatTimeOfDay(w.timeOfDay()); }, "HH:MM:SS");
  cls.def(
      "reset",
      [](sim::World& w, std::uint64_t seed, const std::optional<std::string>& time_of_day,
         const std::optional<std::string>& at) {
        w.reset(seed, timeOfDayArg(time_of_day, at).value_or(w.timeOfDayAtStart()));
      },
      py::arg("seed"), py::kw_only(), py::arg("time_of_day") = py::none(), py::arg("at") = py::none(),
      "Pristine again: robot at the start, doors closed, time zero, streams from `seed`");
}

// The robots: commands, poses, scans and touches, any robot of a fleet by number or name.
void bindWorldRobots(py::class_<sim::World>& cls) {
  cls.def(
      "command",
      [](sim::World& w, double v, double omega, const py::object& robot) {
        w.command(robotOf(w, robot), v, omega);
      },
      py::arg("v"), py::arg("w"), py::kw_only(), py::arg("robot") = 0,
      "The base's linear (m/s) and angular (rad/s) velocity command; `robot`: a fleet's robot, by "
      "number or name");
  cls.def(
      "pose",
      [](const sim::World& w, const py::object& robot) { return toTuple(w.robotPose(robotOf(w, robot))); },
      py::kw_only(), py::arg("robot") = 0, "(x, y, yaw)");
  cls.def_property_readonly(
      "robots",
      [](const sim::World& w) {
        py::list out;
        for (int r = 0; r < w.robotCount(); ++r) out.append(w.robotName(r));
        return out;
      },
      "The robots' names, in fleet order (['robot'] in a world of one robot)");
  cls.def(
      "robot_touches",
      [](const sim::World& w) {
        py::list out;
        for (const sim::RobotTouch& t : w.robotTouches()) {
          py::dict d;
          d["time"] = t.time;
          d["a"] = w.robotName(t.a);
          d["b"] = w.robotName(t.b);
          d["a_moving"] = t.a_moving;
          d["b_moving"] = t.b_moving;
          out.append(d);
        }
        return out;
      },
      "The touches between robots since construction or reset, as they began");
  cls.def(
      "scan",
      [](const sim::World& w, const py::object& robot) {
        const auto& r = w.scan(robotOf(w, robot)).ranges;
        py::array_t<float> out(static_cast<py::ssize_t>(r.size()));
        std::copy(r.begin(), r.end(), out.mutable_data());
        return out;
      },
      py::kw_only(), py::arg("robot") = 0,
      "The latest lidar scan's ranges in metres (float32; empty before the first)");
  cls.def(
      "scan_angles",
      [](const sim::World& w) {
        const auto& s = w.scan();
        py::array_t<float> out(static_cast<py::ssize_t>(s.ranges.size()));
        for (std::size_t i = 0; i < s.ranges.size(); ++i)
          out.mutable_data()[i] = static_cast<float>(s.angleOf(static_cast<int>(i)));
        return out;
      },
      "The scan's ray angles, radians relative to the heading");
  cls.def(
      "teleport",
      [](sim::World& w, const py::object& where, const py::object& robot) {
        w.teleportRobot(robotOf(w, robot), placeOrPose(w.spec(), where));
      },
      py::arg("pose"), py::kw_only(), py::arg("robot") = 0,
      "Puts the robot, at rest, at (x, y, yaw) or at a named place");
  cls.def("in_contact", [](const sim::World& w) { return w.robotInContact(); });
}

// The doors and the people.
void bindWorldDoorsAndPeople(py::class_<sim::World>& cls) {
  cls.def(
      "request_open",
      [](sim::World& w, const py::object& door) {
        const double t = w.requestOpen(doorOf(w.spec(), door));
        return std::isfinite(t) ? t : std::numeric_limits<double>::infinity();
      },
      py::arg("door"), "Asks the door to open; returns the simulated time it will (inf: never)");
  cls.def(
      "door_open",
      [](const sim::World& w, const py::object& door) { return w.doorOpen(doorOf(w.spec(), door)); },
      py::arg("door"));
  cls.def(
      "close_door", [](sim::World& w, const py::object& door) { w.closeDoor(doorOf(w.spec(), door)); },
      py::arg("door"), "Shuts the door now; a later request_open draws a new delay");
  cls.def(
      "leaf_state",
      [](const sim::World& w, const py::object& door) {
        return std::string(sim::toString(w.leafState(doorOf(w.spec(), door))));
      },
      py::arg("door"), "'shut', 'opening', 'open', 'closing' or 'blocked'");
  cls.def(
      "leaf_angle",
      [](const sim::World& w, const py::object& door) { return w.leafAngle(doorOf(w.spec(), door)); },
      py::arg("door"), "A hinged leaf's angle from shut, radians");
  cls.def("person_contacts", [](const sim::World& w) { return contactsDict(w.personContacts()); });
  cls.def(
      "people",
      [](const sim::World& w) {
        py::list out;
        for (const auto& p : w.people())
          if (p.present) out.append(py::make_tuple(p.name, p.position.x(), p.position.y(), p.radius));
        return out;
      },
      "Those present: (name, x, y, radius)");
}

void bindPhysics(py::module_& m) {
  py::class_<sim::World> cls(m, "World", "The Bullet world: the robot, its lidar, the doors, and people");
  bindWorldTime(cls);
  bindWorldRobots(cls);
  bindWorldDoorsAndPeople(cls);
}

}  // namespace

py::dict personContacts(const sim::PersonContacts& c) {
  return contactsDict(c);
}

void bindWorld(py::module_& m) {
  static py::exception<world::LoadError> load_error(m, "LoadError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const world::LoadError& e) {
      load_error(e.what());
    }
  });
  bindSpec(m);
  bindPhysics(m);
}

}  // namespace tmprl::python
