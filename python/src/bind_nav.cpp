// The motion-level environments from Python: tmprl._core.NavBatch, which tmprl.env.NavEnv (n = 1)
// and tmprl.vector.NavVectorEnv wrap (docs/python.md, "Motion level"). Arrays cross as numpy
// arrays, one per quantity for the whole batch; stepping and resetting release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "python_types.hpp"
#include "tmprl/learning/nav_batch.hpp"
#include "tmprl/world/clock.hpp"

namespace py = pybind11;

namespace tmprl::python {
namespace {

using learning::NavBatch;
using learning::NavEnvConfig;

template <typename T>
T take(py::dict& d, const char* key, T value) {
  if (!d.contains(key)) return value;
  T v = d[key].cast<T>();
  d.attr("pop")(key);
  return v;
}

// Refuses what is left of an options dict once every known key was taken, naming the first.
void refuseLeftovers(const py::dict& d, const std::string& what, const std::string& known = "") {
  if (!d.empty())
    throw py::value_error("unknown " + what + " '" + py::str(d.begin()->first).cast<std::string>() + "'" +
                          known);
}

// The reward weights: a dict with any of NavReward's fields (the caller's dict is left as it was).
learning::NavReward rewardOf(const py::dict& weights) {
  py::dict d = weights.attr("copy")();
  learning::NavReward r;
  r.progress = take(d, "progress", r.progress);
  r.time = take(d, "time", r.time);
  r.success = take(d, "success", r.success);
  r.collision = take(d, "collision", r.collision);
  r.personal_space = take(d, "personal_space", r.personal_space);
  r.personal_space_radius = take(d, "personal_space_radius", r.personal_space_radius);
  refuseLeftovers(d, "reward weight",
                  " (progress, time, success, collision, personal_space, personal_space_radius)");
  return r;
}

// NavEnvConfig from keyword arguments; an unknown one is a ValueError naming it.
NavEnvConfig configOf(const py::dict& options) {
  py::dict kw = options.attr("copy")();
  NavEnvConfig c;
  c.beams = take(kw, "beams", c.beams);
  c.people_obs = take(kw, "people_obs", c.people_obs);
  c.discrete = take(kw, "discrete", c.discrete);
  c.control_hz = take(kw, "control_hz", c.control_hz);
  c.time_limit = take(kw, "time_limit", c.time_limit);
  c.goal_radius = take(kw, "goal_radius", c.goal_radius);
  const std::string scenario = take<std::string>(kw, "scenario", "random");
  const auto s = learning::parseNavScenario(scenario);
  if (!s) throw py::value_error("scenario is 'random', 'landmarks' or 'doors', not '" + scenario + "'");
  c.scenario = *s;
  c.min_distance = take(kw, "min_distance", c.min_distance);
  c.max_distance = take(kw, "max_distance", c.max_distance);
  const std::string doors = take<std::string>(kw, "doors", "open");
  if (doors != "open" && doors != "closed")
    throw py::value_error("doors is 'open' or 'closed', not '" + doors + "'");
  c.doors_open = doors == "open";
  if (kw.contains("time_of_day")) c.time_of_day = timeOfDayArg(take<std::string>(kw, "time_of_day", ""));
  c.max_speed = take(kw, "max_speed", c.max_speed);
  c.max_turn = take(kw, "max_turn", c.max_turn);
  c.lidar_noise = take(kw, "lidar_noise", c.lidar_noise);
  if (kw.contains("reward")) c.reward = rewardOf(take<py::dict>(kw, "reward", py::dict()));
  c.planner_seed = take<std::uint64_t>(kw, "planner_seed", c.planner_seed);
  refuseLeftovers(kw, "NavEnv option");
  return c;
}

py::dict metricsDict(const world::NavMetrics& m) {
  py::dict d;
  for (const auto& [name, value] : world::metricFields(m)) d[py::str(name)] = value;
  return d;
}

py::dict episodeDict(const learning::NavEpisode& e) {
  py::dict d;
  d["episode_seed"] = e.seed;
  d["start"] = toTuple(e.task.start);
  d["goal"] = py::make_tuple(e.task.goal.x(), e.task.goal.y());
  d["shortest_path"] = e.task.shortest_path;
  d["steps"] = e.steps;
  d["sim_time"] = e.time;
  d["distance_to_goal"] = e.distance_to_goal;
  d["return"] = e.return_;
  d["outcome"] = learning::toString(e.end);
  d["collision"] = e.collision;
  d["hit"] = e.hit;
  if (e.end != learning::NavEnd::Running) d["metrics"] = metricsDict(e.metrics);
  return d;
}

template <typename T>
py::array_t<T> array2(py::ssize_t n, py::ssize_t m) {
  return py::array_t<T>({n, m});
}

class PyNavBatch {
 public:
  PyNavBatch(const world::WorldSpec& spec, int n, int threads, std::uint64_t seed, bool autoreset,
             py::dict kw)
      : batch_(spec, n, configOf(kw), threads, seed, autoreset) {}

  py::array_t<float> reset(const std::optional<std::vector<std::uint64_t>>& seeds) {
    auto obs = array2<float>(batch_.size(), batch_.observationSize());
    float* o = obs.mutable_data();
    {
      py::gil_scoped_release release;
      batch_.reset(seeds.value_or(std::vector<std::uint64_t>{}), o);
    }
    return obs;
  }

  py::array_t<float> resetOne(int i, const std::optional<std::uint64_t>& seed) {
    check(i);
    py::array_t<float> obs(batch_.observationSize());
    float* o = obs.mutable_data();
    const std::uint64_t s = seed.value_or(0);
    {
      py::gil_scoped_release release;
      batch_.resetOne(i, seed ? &s : nullptr, o);
    }
    return obs;
  }

  py::array_t<float> resetEpisode(int i, std::uint64_t episode_seed) {
    check(i);
    py::array_t<float> obs(batch_.observationSize());
    float* o = obs.mutable_data();
    {
      py::gil_scoped_release release;
      batch_.resetEpisode(i, episode_seed, o);
    }
    return obs;
  }

  py::tuple step(const py::array_t<float, py::array::c_style | py::array::forcecast>& actions) {
    const py::ssize_t n = batch_.size();
    if (actions.size() != n * batch_.actionSize())
      throw py::value_error("step takes " + std::to_string(n * batch_.actionSize()) + " action values (" +
                            std::to_string(n) + " x " + std::to_string(batch_.actionSize()) + "), not " +
                            std::to_string(actions.size()));
    auto obs = array2<float>(n, batch_.observationSize());
    py::array_t<float> rewards(n);
    py::array_t<bool> terminated(n), truncated(n), reset_now(n);
    const float* a = actions.data();
    float* o = obs.mutable_data();
    float* r = rewards.mutable_data();
    auto* te = reinterpret_cast<std::uint8_t*>(terminated.mutable_data());
    auto* tr = reinterpret_cast<std::uint8_t*>(truncated.mutable_data());
    auto* rn = reinterpret_cast<std::uint8_t*>(reset_now.mutable_data());
    {
      py::gil_scoped_release release;
      batch_.step(a, o, r, te, tr, rn);
    }
    return py::make_tuple(obs, rewards, terminated, truncated, reset_now);
  }

  // Each metric's value for every environment's current episode (NaN while it runs), and the
  // outcome codes (0 running, 1 reached, 2 collision, 3 timeout).
  py::dict metrics() const {
    const py::ssize_t n = batch_.size();
    py::dict out;
    std::vector<std::pair<std::string, double>> fields = world::metricFields({});
    std::vector<py::array_t<double>> columns;
    for (std::size_t f = 0; f < fields.size(); ++f) columns.emplace_back(n);
    py::array_t<std::int8_t> outcome(n), collision(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto& e = batch_.env(static_cast<int>(i)).episode();
      const bool ended = e.end != learning::NavEnd::Running;
      fields = world::metricFields(e.metrics);
      for (std::size_t f = 0; f < fields.size(); ++f)
        columns[f].mutable_data()[i] = ended ? fields[f].second : std::numeric_limits<double>::quiet_NaN();
      outcome.mutable_data()[i] = static_cast<std::int8_t>(e.end);
      collision.mutable_data()[i] = e.collision == "wall"     ? 1
                                    : e.collision == "person" ? 2
                                    : e.collision == "robot"  ? 3
                                                              : 0;
    }
    for (std::size_t f = 0; f < fields.size(); ++f) out[py::str(fields[f].first)] = columns[f];
    out["outcome"] = outcome;
    out["collision_type"] = collision;
    return out;
  }

  py::dict episode(int i) const {
    check(i);
    return episodeDict(batch_.env(i).episode());
  }

  py::dict navigator(int i, std::uint64_t episode_seed) {
    check(i);
    const learning::NavEpisode* e = nullptr;
    {
      py::gil_scoped_release release;
      e = &batch_.env(i).driveWithNavigator(episode_seed);
    }
    return episodeDict(*e);
  }

  std::int64_t run(int steps, const py::array_t<float, py::array::c_style | py::array::forcecast>& actions) {
    if (actions.size() != batch_.size() * batch_.actionSize())
      throw py::value_error("one action per environment");
    const float* a = actions.data();
    py::gil_scoped_release release;
    return batch_.run(steps, a);
  }

  void setRecording(int i, bool on) {
    check(i);
    batch_.env(i).setRecording(on);
  }
  void saveRecording(int i, const std::string& path) {
    check(i);
    batch_.env(i).writeRecording(path);
  }

  NavBatch& batch() { return batch_; }

 private:
  void check(int i) const {
    if (i < 0 || i >= batch_.size())
      throw py::index_error("environment " + std::to_string(i) + " out of range");
  }
  NavBatch batch_;
};

}  // namespace

void bindNav(py::module_& m) {
  py::class_<PyNavBatch>(m, "NavBatch",
                         "n motion-level environments stepped in C++ on threads (tmprl.vector.NavVectorEnv)")
      .def(py::init<const world::WorldSpec&, int, int, std::uint64_t, bool, py::dict>(), py::arg("spec"),
           py::arg("n"), py::arg("threads") = 0, py::arg("seed") = 0, py::arg("autoreset") = true,
           py::arg("config") = py::dict())
      .def("reset", &PyNavBatch::reset, py::arg("seeds") = py::none(),
           "Starts every environment's next episode (seeds: one per environment); returns obs (n, m)")
      .def("reset_one", &PyNavBatch::resetOne, py::arg("i"), py::arg("seed") = py::none())
      .def("reset_episode", &PyNavBatch::resetEpisode, py::arg("i"), py::arg("episode_seed"),
           "Runs exactly the episode of world seed episode_seed in environment i")
      .def("step", &PyNavBatch::step, py::arg("actions"),
           "One control period: (obs, rewards, terminated, truncated, reset_now) arrays")
      .def("metrics", &PyNavBatch::metrics, "Each metric of every environment's episode (NaN while it runs)")
      .def("episode", &PyNavBatch::episode, py::arg("i"), "Environment i's episode so far, as a dict")
      .def("navigator", &PyNavBatch::navigator, py::arg("i"), py::arg("episode_seed"),
           "The episode of episode_seed in environment i driven by tmprl's Navigator")
      .def("set_recording", &PyNavBatch::setRecording, py::arg("i"), py::arg("on"),
           "Records environment i's episodes from its next reset (for tmprl replay)")
      .def("save_recording", &PyNavBatch::saveRecording, py::arg("i"), py::arg("path"),
           "Writes environment i's latest recorded episode")
      .def("run", &PyNavBatch::run, py::arg("steps"), py::arg("actions"),
           "steps batch steps with the same actions, all in C++; returns the environment steps")
      .def_property_readonly("n", [](PyNavBatch& b) { return b.batch().size(); })
      .def_property_readonly("threads", [](PyNavBatch& b) { return b.batch().threads(); })
      .def_property_readonly("observation_size", [](PyNavBatch& b) { return b.batch().observationSize(); })
      .def_property_readonly("action_size", [](PyNavBatch& b) { return b.batch().actionSize(); })
      .def_property_readonly("max_speed", [](PyNavBatch& b) { return b.batch().env(0).maxSpeed(); })
      .def_property_readonly("max_turn", [](PyNavBatch& b) { return b.batch().env(0).maxTurn(); })
      .def_property_readonly(
          "range_max", [](PyNavBatch& b) { return b.batch().env(0).world().spec().robot.lidar.range_max; })
      .def_property_readonly("beams", [](PyNavBatch& b) { return b.batch().config().beams; })
      .def_property_readonly("people_obs", [](PyNavBatch& b) { return b.batch().config().people_obs; })
      .def_property_readonly("discrete", [](PyNavBatch& b) { return b.batch().config().discrete; })
      .def_property_readonly("control_hz", [](PyNavBatch& b) { return b.batch().config().control_hz; })
      .def_property_readonly("discrete_actions", [](PyNavBatch& b) {
        std::vector<std::pair<double, double>> out;
        for (const auto& t :
             learning::discreteActions(b.batch().env(0).maxSpeed(), b.batch().env(0).maxTurn()))
          out.push_back({t.v, t.omega});
        return out;
      });
  m.def("nav_metric_names", [] {
    std::vector<std::string> out;
    for (const auto& f : world::metricFields({})) out.push_back(f.first);
    return out;
  });
}

}  // namespace tmprl::python
