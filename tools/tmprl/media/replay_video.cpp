// The video of `tmprl replay --video` (and --gif): a recording drawn frame by frame off-screen
// (the renderer's map, or its perspective view) and encoded in-process (video.cpp). Frame k
// shows simulated time k * speed / fps. An experiment's replays are each such a command, run
// as a child process (writeAgentReplays).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "child_process.hpp"
#include "commands.hpp"
#include "media/replay.hpp"
#include "media/video.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/render/renderer.hpp"

namespace tmprl::cli {
namespace {

using world::Pose2;
using world::Vec2;

std::string clock(double seconds) {
  const long s = static_cast<long>(std::floor(std::fmod(std::fmod(seconds, 86400.0) + 86400.0, 86400.0)));
  return fmt::format("{:02d}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace

world::WorldSpec recordedWorld(const Recording& r) {
  world::WorldSpec w;
  const learning::RecordingHeader& h = r.header;
  w.name = h.world;
  w.robot.footprint_radius = h.robot_radius;
  for (const auto& b : h.walls) {
    // A wall box: its segment, extended by half its thickness at both ends, is the box
    // (world_spec.hpp).
    const Vec2 c(b.x, b.y), u(std::cos(b.yaw), std::sin(b.yaw));
    world::WallSpec wall;
    wall.thickness = 2.0 * b.half_width;
    wall.from = c - (b.half_length - b.half_width) * u;
    wall.to = c + (b.half_length - b.half_width) * u;
    w.walls.push_back(wall);
  }
  for (const auto& c : h.cylinders) {
    world::ObstacleSpec o;
    o.shape = world::ObstacleSpec::Shape::Cylinder;
    o.pose.position = Vec2(c.x, c.y);
    o.radius = c.radius;
    w.obstacles.push_back(o);
  }
  for (const auto& d : h.doors) {
    world::DoorSpec door;
    door.name = d.name;
    door.center = d.center;
    door.yaw = d.yaw;
    door.width = d.width;
    door.thickness = d.thickness;
    door.model = world::DoorModel::Vanish;
    if (d.leaf) {
      door.model = world::DoorModel::Hinge;
      door.swing.hinge_end = d.leaf->hinge_end;
      door.swing.toward = d.leaf->toward;
      door.swing.open_angle = d.leaf->open_angle;
    }
    w.doors.push_back(door);
  }
  // A fleet's robots, by name and footprint, for drawing each in its colour.
  for (const auto& f : h.fleet) {
    world::FleetRobotSpec robot;
    robot.name = f.name;
    robot.model.footprint_radius = f.radius;
    w.robots.push_back(robot);
  }
  for (const auto& g : h.regions) {
    world::RegionSpec region;
    region.name = g.name;
    region.polygon = g.polygon;
    w.regions.push_back(region);
  }
  return w;
}

ReplayFrames::ReplayFrames(const Recording& r, const ReplayView& view)
    : r_(r), view_(view), world_(recordedWorld(r)), renderer_(view.width, view.height) {}

ReplayFrames::~ReplayFrames() = default;

render::Image ReplayFrames::at(double t) {
  const int fi = std::max(0, r_.frameAt(t));
  const learning::RecordedFrame& frame = r_.frames[fi];
  const Pose2 pose = r_.poseAt(t);
  render::SceneMoment moment;
  moment.world = &world_;
  moment.door_open.assign(world_.doors.size(), false);
  for (std::size_t d = 0; d < moment.door_open.size() && d < frame.doors.size(); ++d)
    moment.door_open[d] = frame.doors[d] == 1;
  moment.door_angle = frame.leaves;  // hinged leaves where they were (empty: none)
  for (const auto& q : frame.people) moment.people.push_back({q, r_.header.person_radius, 1.7});
  moment.title = fmt::format("{}   t = {:.1f} s   {}", clock(r_.header.time_of_day + t), t, frame.action);
  // The trail driven so far, from the frames.
  trail_.clear();
  for (int i = 0; i <= fi; ++i) trail_.push_back(r_.frames[i].pose.position);
  trail_.push_back(pose.position);
  if (view_.kind == ReplayView::Kind::Perspective) {
    render::PerspectiveScene scene(std::move(moment));
    scene.robot = pose;
    scene.trail = render::LabelledPath{trail_, "driven", std::nullopt};
    return renderer_.perspective(scene);
  }
  render::TopDownScene scene(std::move(moment));
  if (r_.header.fleet.empty()) {
    scene.robot = pose;
  } else {  // every robot of the fleet in its colour, the recorded one first
    scene.fleet.push_back(pose);
    for (const auto& p : frame.others) scene.fleet.push_back(p);
  }
  scene.landmark_names = false;
  const int pi = r_.pathAt(t);
  if (view_.path && pi >= 0)
    scene.trajectories.push_back({r_.paths[pi].points, "planned path", render::Rgba{31, 119, 180, 255}});
  scene.trajectories.push_back({trail_, "driven", render::Rgba{255, 127, 14, 255}});
  const int si = r_.scanAt(t);
  if (view_.lidar && si >= 0) {
    const learning::RecordedScan& s = r_.scans[si];
    scan_.time = s.t;
    scan_.pose = s.from;
    scan_.angle_min = r_.header.lidar.angle_min;
    scan_.angle_increment = r_.header.lidar.angle_increment;
    scan_.range_max = r_.header.lidar.range_max;
    scan_.ranges.assign(s.ranges.begin(), s.ranges.end());
    scene.scan = &scan_;
    scene.scan_rays = true;
  }
  if (view_.kind == ReplayView::Kind::Follow) {
    // A window 16 m wide around the robot, of the video's shape.
    const double half_w = 8.0, half_h = half_w * view_.height / view_.width;
    scene.view =
        std::pair{Vec2(pose.position - Vec2(half_w, half_h)), Vec2(pose.position + Vec2(half_w, half_h))};
  }
  return renderer_.topDown(scene);
}

long writeReplayVideo(const Recording& r, const ReplayView& view, const std::string& file, double speed,
                      int fps) {
  VideoOptions vo;
  vo.file = file;
  vo.fps = fps;
  vo.width = view.width;
  vo.height = view.height;
  const double duration = r.duration();
  const long frames = static_cast<long>(std::floor(duration * fps / speed)) + 1;
  ReplayFrames draw(r, view);
  VideoEncoder enc(vo);
  for (long k = 0; k < frames; ++k) enc.add(draw.at(std::min(duration, k * speed / fps)));
  enc.finish();
  return frames;
}

int writeAgentReplays(const learning::ExperimentConfig& c, const std::filesystem::path& dir,
                      const std::filesystem::path& out, int parallel) {
  // Run 0's last episode of each agent, from episodes.csv (a deployment's count varies).
  std::map<std::string, int> last;
  std::ifstream csv(dir / "episodes.csv");
  std::string line;
  std::getline(csv, line);  // agent,run,episode,...
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string agent, run, episode;
    std::getline(fields, agent, ',');
    std::getline(fields, run, ',');
    std::getline(fields, episode, ',');
    if (run == "0") last[agent] = std::max(last[agent], std::stoi(episode));
  }
  std::filesystem::create_directories(out / "replays");
  std::vector<std::pair<pid_t, std::string>> running;  // (child, agent)
  std::vector<std::string> failed;
  auto reap = [&] {
    if (!exitedWell(running.front().first)) failed.push_back(running.front().second);
    running.erase(running.begin());
  };
  int written = 0;
  for (const auto& [agent, episode] : last) {
    const std::filesystem::path rec = learning::recordingFile(c, dir.string(), agent, 0, episode);
    if (!std::filesystem::exists(rec)) continue;
    if (static_cast<int>(running.size()) >= std::max(1, parallel)) reap();
    running.emplace_back(
        startSelf({"replay", rec.string(), "--video", (out / "replays" / (agent + ".mp4")).string(), "--html",
                   (out / "replays" / (agent + ".html")).string(), "--speed", "10", "--fps", "30"}),
        agent);
    ++written;
  }
  while (!running.empty()) reap();
  if (!failed.empty())
    throw ExitError(1, "the replay of " + failed.front() + " failed (tmprl replay, above)");
  return written;
}

}  // namespace tmprl::cli
