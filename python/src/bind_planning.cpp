// Planning and experiments from Python: Navigator, TaskPlanner and run_experiment. Each long
// call (a navigation, a planning call, an experiment) releases the GIL.
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "python_types.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/results_folder.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/planning/task_planner.hpp"
#include "tmprl/seeds.hpp"

namespace py = pybind11;

namespace tmprl::python {
namespace {

// A Navigator with its own motion planner over the world's spec (the world outlives both).
class PyNavigator {
 public:
  PyNavigator(sim::World& world, std::uint64_t seed) : world_(world), planner_(world.spec(), seed) {}

  py::dict navigate(const py::object& goal, const std::string& doors, bool use_heading) {
    planning::NavGoal g;
    g.pose = placeOrPose(world_.spec(), goal);
    g.use_heading = use_heading;
    const std::size_t n = world_.spec().doors.size();
    if (doors == "open")
      g.open = planning::DoorSet::allOpen(n);
    else if (doors == "closed")
      g.open = planning::DoorSet::allClosed(n);
    else if (doors != "current")
      throw py::value_error("doors is 'current', 'open' or 'closed', not '" + doors + "'");
    planning::NavResult r;
    {
      py::gil_scoped_release release;
      planning::Navigator nav(world_, planner_);
      r = nav.navigate(g);
    }
    py::dict d;
    d["outcome"] = planning::toString(r.outcome);
    d["sim_time"] = r.sim_time;
    d["distance"] = r.distance_driven;
    d["path_length"] = r.path_length;
    d["replans"] = r.replans;
    d["blocked_door"] = r.blocked_door >= 0 ? py::object(py::str(world_.spec().doors[r.blocked_door].name))
                                            : py::object(py::none());
    d["final_pose"] = toTuple(r.final_pose);
    d["person_contacts"] = personContacts(r.person_contacts);
    return d;
  }

 private:
  sim::World& world_;
  planning::MotionPlanner planner_;
};

// The task planner over its own copy of a spec.
class PyTaskPlanner {
 public:
  PyTaskPlanner(const world::WorldSpec& spec, const std::string& backend)
      : spec_(std::make_unique<world::WorldSpec>(spec)), domain_(*spec_) {
    if (backend == "native")
      planner_ = planning::makeNativePlanner(domain_);
    else if (backend == "clingo")
      planner_ = planning::makeClingoPlanner(domain_);
    else
      throw py::value_error("backend is 'native' or 'clingo', not '" + backend + "'");
  }

  // rho: {(state key, action): value}, e.g. {("near(door_a),in(corridor)", "open_door(door_a)"): -20}.
  py::dict planFull(const std::string& start, const std::string& goal, const py::object& rho,
                    const py::object& bound, int horizon) {
    planning::PlanRequest req;
    const int l = spec_->landmarkIndex(start);
    if (l < 0) throw py::value_error(spec_->unknownLandmark(start));
    req.initial = domain_.initialState(l);
    req.goal_region = spec_->regionIndex(goal);
    if (req.goal_region < 0) throw py::value_error(spec_->unknownRegion(goal));
    planning::RhoTable table;
    if (!rho.is_none()) {
      for (const auto& [k, v] : rho.cast<py::dict>()) {
        const auto pair = k.cast<std::pair<std::string, std::string>>();
        const auto key = domain_.parseKey(pair.first);
        if (!key) throw py::value_error("not a state key: '" + pair.first + "'");
        const auto action = domain_.parseAction(pair.second);
        if (!action) throw py::value_error("not an action: '" + pair.second + "'");
        table.set(*key, *action, v.cast<double>());
      }
      req.rho = &table;
    }
    if (!bound.is_none()) req.bound = bound.cast<double>();
    req.horizon = horizon;
    planning::PlanResult r;
    {
      py::gil_scoped_release release;
      r = planner_->plan(req);
    }
    py::list actions;
    for (const auto& step : r.plan.steps) actions.append(domain_.actionName(step.action));
    py::dict d;
    d["status"] = planning::toString(r.status);
    d["actions"] = actions;
    d["quality"] = r.plan.quality;
    d["message"] = r.message;
    return d;
  }

 private:
  std::unique_ptr<world::WorldSpec> spec_;
  planning::SymbolicDomain domain_;
  std::unique_ptr<planning::TaskPlanner> planner_;
};

py::dict runExperiment(const std::string& config_path, const std::string& out, int threads, bool resume,
                       bool force, bool progress) {
  if (resume && force) throw py::value_error("resume and force exclude each other");
  const auto config = learning::loadExperimentConfig(config_path);
  learning::ExperimentReport r;
  {
    py::gil_scoped_release release;
    learning::ResultsFolder folder(out, "config.yaml", config.source_text,
                                   resume  ? learning::Existing::Resume
                                   : force ? learning::Existing::Replace
                                           : learning::Existing::Refuse);
    learning::RunOptions options;
    options.out_dir = folder.writeTo().string();
    options.threads = threads;
    options.resume = resume;
    options.progress = progress;
    r = learning::runExperiment(config, options);
    folder.commit();
  }
  py::dict d;
  d["jobs_run"] = r.jobs_run;
  d["jobs_skipped"] = r.jobs_skipped;
  d["episodes"] = r.episodes;
  d["threads"] = r.threads;
  d["wall_seconds"] = r.wall_seconds;
  return d;
}

}  // namespace

void bindPlanning(py::module_& m) {
  py::class_<PyNavigator>(m, "Navigator", "Drives navigation goals through the physics (docs/navigation.md)")
      .def(py::init<sim::World&, std::uint64_t>(), py::arg("world"), py::arg("seed") = 1,
           py::keep_alive<1, 2>())
      .def("navigate", &PyNavigator::navigate, py::arg("goal"), py::arg("doors") = "current",
           py::arg("use_heading") = true,
           "Drives to a place name (landmark or DOOR@REGION) or an (x, y, yaw) pose. doors: "
           "'current' plans through the doors open now, 'open' through all, 'closed' through none. "
           "Returns a dict: outcome, sim_time, distance, path_length, replans, blocked_door, "
           "final_pose, person_contacts.");
  py::class_<PyTaskPlanner>(m, "TaskPlanner",
                            "The symbolic task planner of section 5.1 (docs/task-planning.md)")
      .def(py::init<const world::WorldSpec&, const std::string&>(), py::arg("spec"),
           py::arg("backend") = "native")
      .def(
          "plan",
          [](PyTaskPlanner& p, const std::string& start, const std::string& goal, const py::object& rho,
             const py::object& bound, int horizon) -> py::object {
            const py::dict full = p.planFull(start, goal, rho, bound, horizon);
            return full["actions"];
          },
          py::arg("start"), py::arg("goal"), py::arg("rho") = py::none(), py::arg("bound") = py::none(),
          py::arg("horizon") = 15,
          "The best plan from landmark `start` into region `goal` whose quality beats `bound` (None: any "
          "plan), as a list of action names; [] when there is none. `rho` maps (state key, action) pairs to "
          "values, e.g. {('near(door_a),in(corridor)', 'open_door(door_a)'): -20}.")
      .def("plan_full", &PyTaskPlanner::planFull, py::arg("start"), py::arg("goal"),
           py::arg("rho") = py::none(), py::arg("bound") = py::none(), py::arg("horizon") = 15,
           "The best plan whose quality beats `bound`: a dict of status, actions, quality, message");
  static py::exception<learning::ResultsExist> results_exist(m, "ResultsExist", PyExc_FileExistsError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const learning::ResultsExist& e) {
      results_exist(e.what());
    }
  });
  m.def("run_experiment", &runExperiment, py::arg("config"), py::arg("out"), py::arg("threads") = 1,
        py::arg("resume") = false, py::arg("force") = false, py::arg("progress") = false,
        "Runs an experiment config (a YAML file) into the folder `out`, as `tmprl experiment` does");
  m.def("episode_seed", &seeds::episode, py::arg("seed"), py::arg("run"), py::arg("episode"),
        "The world seed of episode `episode` of run `run` in an experiment seeded `seed`");
}

}  // namespace tmprl::python
