#include "media/pictures.hpp"

#include <fmt/format.h>
#include <malloc.h>

#include <cstdlib>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "child_process.hpp"
#include "commands.hpp"
#include "tmprl/world/trajectory.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace fs = std::filesystem;
using learning::AgentKind;
using learning::EpisodeRow;
using learning::ExperimentConfig;

namespace {

constexpr int kMapWidth = 1024, kMapHeight = 768;  // pixels

// "through door_a, door_ab (6 actions)": how a plan gets where it goes.
std::string planLabel(const std::string& plan) {
  std::vector<std::string> through;
  std::istringstream in(plan);
  int n = 0;
  for (std::string action; in >> action; ++n)
    if (action.rfind("go_through(", 0) == 0) through.push_back(action.substr(11, action.size() - 12));
  std::string doors;
  for (const auto& d : through) doors += (doors.empty() ? "" : ", ") + d;
  return (doors.empty() ? std::string("no door") : "through " + doors) + fmt::format(" ({} actions)", n);
}

// The height of the person so named: a person's, a crowd member's (CROWD.K), or the default.
double heightOf(const world::WorldSpec& spec, const std::string& name) {
  for (const auto& p : spec.people)
    if (p.name == name) return p.body.height;
  const std::string crowd = name.substr(0, name.rfind('.'));
  for (const auto& c : spec.crowds)
    if (c.name == crowd) return c.body.height;
  return world::PedestrianBody{}.height;
}

// The top-down map of one recorded episode, with the robot and the people where it ended.
void drawEpisode(render::Renderer& renderer, const world::WorldSpec& spec, const std::string& file,
                 const EpisodeRow& row, const std::string& png) {
  const world::Trajectory t = world::readTrajectoryCsv(file);
  render::TopDownScene one;
  one.world = &spec;
  if (!t.empty()) one.people = peopleFiguresBeside(spec, file, t.back().t);
  one.title = fmt::format("{}, run 0, episode {}: reward {:.1f}", row.agent, row.episode, row.reward);
  one.trajectories.push_back({world::positions(t), planLabel(row.plan), std::nullopt});
  if (!t.empty()) one.robot = t.back().pose;
  render::writePng(png, renderer.topDown(one));
}

// A perspective snapshot halfway through a recorded episode, drawn by `tmprl render
// --perspective` as a child process (waited for with exitedWell): the perspective renderer
// loads OSMesa and LLVM (some 60 MB resident), which then stay with the process that loaded them.
pid_t startSnapshot(const ExperimentConfig& c, const std::string& file, const std::string& png) {
  const world::Trajectory t = world::readTrajectoryCsv(file);
  const double at = t.empty() ? 0.0 : 0.5 * t.back().t;
  std::vector<std::string> args{"render",
                                c.world,
                                "--trajectory",
                                file,
                                "--perspective",
                                "--at",
                                fmt::format("{:.17g}", at),
                                "--title",
                                fmt::format("t = {:.1f} s", at),
                                "--width",
                                std::to_string(kMapWidth),
                                "--height",
                                std::to_string(kMapHeight),
                                "--out",
                                png};
  if (const std::string people = learning::peopleFile(file); fs::exists(people)) {
    args.push_back("--people");
    args.push_back(people);
  }
  return startSelf(args);
}

}  // namespace

std::vector<render::PersonFigure> peopleFigures(const world::WorldSpec& spec,
                                                const world::PeopleRecord& people, double t) {
  std::vector<render::PersonFigure> out;
  for (const auto& p : world::peopleAt(people, t))
    out.push_back({p.position, p.radius, heightOf(spec, p.name)});
  return out;
}

std::vector<render::PersonFigure> peopleFiguresBeside(const world::WorldSpec& spec,
                                                      const std::string& trajectory_file, double t) {
  const std::string file = learning::peopleFile(trajectory_file);
  if (!fs::exists(file)) return {};
  return peopleFigures(spec, world::readPeopleCsv(file), t);
}

std::vector<render::LabelledPath> planTrajectories(const ExperimentConfig& c, const std::string& dir,
                                                   const std::string& agent, int run) {
  if (run < 0 || run >= c.runs)
    throw std::invalid_argument(fmt::format("the experiment has runs 0 to {}", c.runs - 1));
  std::map<std::string, std::pair<int, int>> plans;  // plan -> (first episode, count)
  std::vector<std::string> order;
  for (const EpisodeRow& r : learning::readEpisodeRows(fs::path(dir) / "episodes.csv")) {
    if (r.agent != agent || r.run != run) continue;
    auto [entry, fresh] = plans.try_emplace(r.plan, r.episode, 0);
    if (fresh) order.push_back(r.plan);
    ++entry->second.second;
  }
  std::vector<render::LabelledPath> out;
  for (const auto& plan : order) {
    const std::string f = learning::trajectoryFile(c, dir, agent, run, plans[plan].first);
    if (!fs::exists(f)) continue;
    const int n = plans[plan].second;
    out.push_back({world::positions(world::readTrajectoryCsv(f)),
                   fmt::format("{}: {} episode{}", planLabel(plan), n, n == 1 ? "" : "s"), std::nullopt});
  }
  return out;
}

std::vector<std::string> renderExperimentImages(const ExperimentConfig& c, const std::string& dir) {
  const fs::path images = fs::path(dir) / "images";
  fs::create_directories(images);
  const world::WorldSpec spec = learning::experimentWorld(c);
  const std::vector<EpisodeRow> rows = learning::readEpisodeRows(fs::path(dir) / "episodes.csv");
  // Each agent's last episode of run 0, and its drive where it was recorded.
  std::vector<const EpisodeRow*> last(c.agents.size(), nullptr);
  std::vector<std::string> last_traj(c.agents.size());
  std::string snapshot_of;  // the last agent's recorded last episode
  for (int i = 0; i < static_cast<int>(c.agents.size()); ++i) {
    for (const auto& r : rows)
      if (r.agent == c.agentName(i) && r.run == 0) last[i] = &r;
    if (!last[i]) continue;
    last_traj[i] = learning::trajectoryFile(c, dir, c.agentName(i), 0, last[i]->episode);
    if (fs::exists(last_traj[i])) snapshot_of = last_traj[i];
  }
  // The snapshot is drawn by a child process while the maps are drawn here.
  std::optional<pid_t> snapshot;
  const std::string snapshot_png = (images / "snapshot.png").string();
  if (!snapshot_of.empty()) snapshot = startSnapshot(c, snapshot_of, snapshot_png);
  render::Renderer renderer(kMapWidth, kMapHeight);
  std::vector<std::string> written;
  for (int i = 0; i < static_cast<int>(c.agents.size()); ++i) {
    if (!last[i]) continue;
    const std::string agent = c.agentName(i);
    render::TopDownScene map;
    map.world = &spec;
    map.trajectories = planTrajectories(c, dir, agent, 0);
    map.title = fmt::format("{}: the {} distinct plans of run 0", agent, map.trajectories.size());
    written.push_back((images / (agent + "-plans.png")).string());
    render::writePng(written.back(), renderer.topDown(map));
    if (!fs::exists(last_traj[i])) continue;
    written.push_back((images / (agent + "-last-episode.png")).string());
    drawEpisode(renderer, spec, last_traj[i], *last[i], written.back());
  }
  if (snapshot) {
    if (!exitedWell(*snapshot))
      throw ExitError(1, "the perspective snapshot " + snapshot_png + " failed (tmprl render, above)");
    written.push_back(snapshot_png);
  }
  return written;
}

void experimentPictures(const ExperimentConfig& config, const std::string& out) {
  // The runs are over and their planners freed; give that memory back before the renderer
  // takes its own, so that the two peaks do not stack (docs/performance.md).
  malloc_trim(0);
  const std::string script = dataDirectory() + "/tools/plot_learning.py";
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "' > /dev/null";
  // The plots are drawn by Python while the maps are drawn here: neither reads what the other
  // writes, and on two cores the one no longer waits for the other.
  auto plots = std::async(std::launch::async, [&cmd] { return std::system(cmd.c_str()); });
  const auto images = renderExperimentImages(config, out);
  const int rc = plots.get();
  std::cerr << fmt::format("tmprl: {} maps in {}/images/{}\n", images.size(), out,
                           rc == 0 ? ", plots in " + out + "/" : "; the plots failed (" + script + ")");
}

}  // namespace tmprl::cli
