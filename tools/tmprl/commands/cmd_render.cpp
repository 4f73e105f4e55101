// tmprl render WORLD --out PNG: pictures from a world and recorded drives, headless.
//   --trajectory FILE[=LABEL] ...             a map with these drives (t,x,y,yaw files)
//   --experiment DIR --agent A [--run R]      a map of the distinct plans that run executed
//   --experiment DIR --agent A --episode E    one recorded episode
//   --perspective --at T                      a perspective snapshot at time T of the (first) drive
//   --people FILE --at T                      the people at time T (from tmprl navigate --people;
//                                             an experiment's recorded episode brings its own)
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "media/pictures.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

struct RenderArgs {
  std::string world, out, experiment, agent = "tmp-rl", doors = "closed", title;
  std::vector<std::string> trajectories;
  std::string scans, people;
  int run = 0, episode = -1, width = 1024, height = 768;
  bool perspective = false;
  double at = 0.0;
};

void run(const RenderArgs& a) {
  const world::WorldSpec spec = world::loadWorld(world::resolveWorldPath(a.world));
  std::vector<render::LabelledPath> drives;
  std::vector<world::Trajectory> timed;
  for (const auto& arg : a.trajectories) {
    const auto eq = arg.find('=');
    const std::string file = arg.substr(0, eq);
    timed.push_back(world::readTrajectoryCsv(file));
    drives.push_back(
        {world::positions(timed.back()),
         eq == std::string::npos ? std::filesystem::path(file).stem().string() : arg.substr(eq + 1),
         std::nullopt});
  }
  std::vector<render::PersonFigure> people;
  if (!a.people.empty()) people = peopleFigures(spec, world::readPeopleCsv(a.people), a.at);
  std::string title = a.title;
  if (!a.experiment.empty()) {
    const auto config =
        learning::loadExperimentConfig((std::filesystem::path(a.experiment) / "config.yaml").string());
    bool known = false;
    for (int i = 0; i < static_cast<int>(config.agents.size()); ++i)
      known = known || config.agentName(i) == a.agent;
    if (!known) throw ExitError(2, "unknown agent '" + a.agent + "': the experiment has no such agent");
    if (a.episode >= 0) {
      const std::string f = learning::trajectoryFile(config, a.experiment, a.agent, a.run, a.episode);
      if (!std::filesystem::exists(f))
        throw ExitError(
            2, fmt::format("episode {} of {} run {} was not recorded (an experiment records the first "
                           "episode of each plan and the last one; see {}/trajectories/)",
                           a.episode, a.agent, a.run, a.experiment));
      timed.push_back(world::readTrajectoryCsv(f));
      drives.push_back({world::positions(timed.back()),
                        fmt::format("{}, run {}, episode {}", a.agent, a.run, a.episode), std::nullopt});
      if (a.people.empty()) people = peopleFiguresBeside(spec, f, a.at);
    } else {
      for (auto& t : planTrajectories(config, a.experiment, a.agent, a.run)) drives.push_back(std::move(t));
      if (title.empty()) title = fmt::format("{}: the distinct plans of run {}", a.agent, a.run);
    }
  }
  render::SceneMoment moment;
  moment.world = &spec;
  moment.door_open.assign(spec.doors.size(), a.doors == "open");
  moment.people = people;
  render::Renderer renderer(a.width, a.height);
  render::Image image;
  if (a.perspective) {
    if (timed.empty())
      throw ExitError(2, "--perspective needs a drive: --trajectory FILE or --experiment with --episode");
    std::unique_ptr<render::Mesh> mesh;
    if (!spec.robot.mesh.empty()) mesh = std::make_unique<render::Mesh>(render::loadMesh(spec.robot.mesh));
    moment.title = title.empty() ? fmt::format("t = {:.1f} s", a.at) : title;
    render::PerspectiveScene scene(std::move(moment));
    scene.robot = world::poseAt(timed.front(), a.at);
    scene.robot_mesh = mesh.get();
    scene.trail = drives.front();
    image = renderer.perspective(scene);
  } else {
    moment.title = title.empty() ? spec.name : title;
    render::TopDownScene scene(std::move(moment));
    scene.trajectories = drives;
    // With people, a moment is shown: the robot where it was then.
    if (!people.empty() && !timed.empty()) scene.robot = world::poseAt(timed.front(), a.at);
    // A fleet's world without a drive: every robot where it starts, in its own colour.
    if (!spec.robots.empty() && timed.empty() && a.scans.empty())
      for (int r = 0; r < spec.robotCount(); ++r) scene.fleet.push_back(spec.robotStart(r));
    std::vector<world::LidarScan> scans;
    if (!a.scans.empty()) {
      // The last scan taken at or before --at, and the robot where it was taken.
      scans = world::readScansCsv(a.scans);
      const world::LidarScan* pick = nullptr;
      for (const auto& s : scans)
        if (!pick || s.time <= a.at + 1e-9)
          pick = &s;
        else
          break;
      if (pick) {
        scene.scan = pick;
        scene.robot = pick->pose;
      }
    }
    image = renderer.topDown(scene);
  }
  ensureParentFolder(a.out);
  render::writePng(a.out, image);
  std::cout << a.out << '\n';
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Draw a world with recorded drives into a PNG, off-screen");
  cmd->add_option("world", a->world, "World name or file")->required();
  cmd->add_option("--out", a->out, "PNG to write")->required();
  cmd->add_option("--trajectory", a->trajectories, "A drive to draw: FILE (t,x,y,yaw) or FILE=LABEL");
  cmd->add_option("--experiment", a->experiment, "An experiment's output folder");
  cmd->add_option("--agent", a->agent, "The experiment's agent to draw");
  cmd->add_option("--run", a->run, "The experiment's run")->check(CLI::NonNegativeNumber);
  cmd->add_option("--episode", a->episode, "One recorded episode instead of the distinct plans")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--scans", a->scans,
                  "Draw the scan of this file (from tmprl navigate --scans) taken at --at");
  cmd->add_option("--people", a->people,
                  "Draw the people of this file (from tmprl navigate --people) at --at");
  cmd->add_flag("--perspective", a->perspective, "A lit perspective snapshot instead of the top-down map");
  cmd->add_option("--at", a->at,
                  "Simulated time of the snapshot, the scan and the people, seconds into the drive");
  cmd->add_option("--doors", a->doors, "Draw the doors open or closed")
      ->check(CLI::IsMember({"open", "closed"}));
  cmd->add_option("--width", a->width, "Pixels")->check(CLI::Range(64, 8192));
  cmd->add_option("--height", a->height, "Pixels")->check(CLI::Range(64, 8192));
  cmd->add_option("--title", a->title, "Title drawn at the top");
  cmd->callback([a] { run(*a); });
}

}  // namespace tmprl::cli
