// The video of `tmprl replay --video` (and --gif): a recording drawn frame by frame off-screen
// (OSMesa) and encoded in-process (video.cpp). Frame k shows simulated time k * speed / fps.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "replay.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/render/renderer.hpp"
#include "video.hpp"

namespace tmprl::cli {
namespace {

using world::Pose2;
using world::Vec2;

Vec2 vec(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

// The last record at or before t; records are in time order. -1 when none.
int lastAt(const std::vector<nlohmann::json>& list, double t) {
  const auto it = std::upper_bound(list.begin(), list.end(), t, [](double v, const nlohmann::json& r) {
    return v < r["t"].get<double>();
  });
  return static_cast<int>(it - list.begin()) - 1;
}

std::string clock(double seconds) {
  const long s = static_cast<long>(std::floor(std::fmod(std::fmod(seconds, 86400.0) + 86400.0, 86400.0)));
  return fmt::format("{:02d}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace

world::WorldSpec recordedWorld(const Recording& r) {
  world::WorldSpec w;
  const nlohmann::json& h = r.header;
  w.name = h.value("world", std::string("recording"));
  w.robot.footprint_radius = h.at("robot").value("radius", 0.25);
  for (const auto& b : h.at("walls")) {
    // A wall box [cx, cy, half length, half width, yaw]: its segment, extended by half its
    // thickness at both ends, is the box (world_spec.hpp).
    const Vec2 c(b.at(0).get<double>(), b.at(1).get<double>());
    const double hl = b.at(2).get<double>(), hw = b.at(3).get<double>(), yaw = b.at(4).get<double>();
    const Vec2 u(std::cos(yaw), std::sin(yaw));
    world::WallSpec wall;
    wall.thickness = 2.0 * hw;
    wall.from = c - (hl - hw) * u;
    wall.to = c + (hl - hw) * u;
    w.walls.push_back(wall);
  }
  for (const auto& d : h.at("doors")) {
    world::DoorSpec door;
    door.name = d.value("name", std::string());
    door.center = vec(d.at("center"));
    door.yaw = d.value("yaw", 0.0);
    door.width = d.value("width", 1.0);
    door.thickness = d.value("thickness", 0.05);
    door.model = world::DoorModel::Vanish;
    if (d.contains("leaf")) {
      const auto& leaf = d.at("leaf");
      door.model = world::DoorModel::Hinge;
      door.swing.hinge_end = leaf.value("hinge_end", 0);
      door.swing.toward = leaf.value("toward", 1.0);
      door.swing.open_angle = leaf.value("open_angle", door.swing.open_angle);
    }
    w.doors.push_back(door);
  }
  for (const auto& g : h.at("regions")) {
    world::RegionSpec region;
    region.name = g.value("name", std::string());
    for (const auto& p : g.at("polygon")) region.polygon.push_back(vec(p));
    w.regions.push_back(region);
  }
  return w;
}

Pose2 recordedPose(const Recording& r, double t) {
  const int i = std::max(0, lastAt(r.frames, t));
  const auto& f = r.frames[i]["pose"];
  const Pose2 a{Vec2(f[0].get<double>(), f[1].get<double>()), f[2].get<double>()};
  if (i + 1 >= static_cast<int>(r.frames.size())) return a;
  const double t0 = r.frames[i]["t"].get<double>(), t1 = r.frames[i + 1]["t"].get<double>();
  if (t <= t0 || t1 <= t0) return a;
  const auto& g = r.frames[i + 1]["pose"];
  const double s = (t - t0) / (t1 - t0);
  const double dyaw = std::remainder(g[2].get<double>() - a.yaw, 2.0 * M_PI);
  return Pose2{a.position + s * (Vec2(g[0].get<double>(), g[1].get<double>()) - a.position),
               a.yaw + s * dyaw};
}

double recordedDuration(const Recording& r) {
  return std::max(r.frames.back()["t"].get<double>(), r.end.value("sim_time", 0.0));
}

ReplayFrames::ReplayFrames(const Recording& r, const ReplayView& view)
    : r_(r), view_(view), world_(recordedWorld(r)), renderer_(view.width, view.height) {}

ReplayFrames::~ReplayFrames() = default;

render::Image ReplayFrames::at(double t) {
  const int fi = std::max(0, lastAt(r_.frames, t));
  const nlohmann::json& frame = r_.frames[fi];
  const Pose2 pose = recordedPose(r_, t);
  std::vector<bool> open(world_.doors.size(), false);
  if (frame.contains("doors"))
    for (std::size_t d = 0; d < open.size() && d < frame["doors"].size(); ++d)
      open[d] = frame["doors"][d] == 1;
  std::vector<double> angles;  // hinged leaves where they were (empty: no hinged doors)
  if (frame.contains("leaves"))
    for (const auto& a : frame["leaves"]) angles.push_back(a.get<double>());
  std::vector<render::PersonFigure> people;
  if (frame.contains("people"))
    for (const auto& q : frame["people"])
      people.push_back({vec(q), r_.header.value("person_radius", 0.25), 1.7});
  // The trail driven so far, from the frames.
  trail_.clear();
  for (int i = 0; i <= fi; ++i) trail_.push_back(vec(r_.frames[i]["pose"]));
  trail_.push_back(pose.position);
  const std::string title =
      fmt::format("{}   t = {:.1f} s   {}", clock(r_.header.value("start_of_day", 0.0) + t), t,
                  frame.value("action", std::string()));
  if (view_.kind == ReplayView::Kind::Perspective) {
    render::PerspectiveScene scene;
    scene.world = &world_;
    scene.door_open = open;
    scene.door_angle = angles;
    scene.robot = pose;
    scene.people = people;
    scene.trail = render::LabelledPath{trail_, "driven", std::nullopt};
    scene.title = title;
    return renderer_.perspective(scene);
  }
  render::TopDownScene scene;
  scene.world = &world_;
  scene.door_open = open;
  scene.door_angle = angles;
  scene.robot = pose;
  scene.people = people;
  scene.title = title;
  scene.landmark_names = false;
  const int pi = lastAt(r_.paths, t);
  if (view_.path && pi >= 0) {
    std::vector<Vec2> path;
    for (const auto& p : r_.paths[pi]["path"]) path.push_back(vec(p));
    scene.trajectories.push_back({path, "planned path", render::Rgba{31, 119, 180, 255}});
  }
  scene.trajectories.push_back({trail_, "driven", render::Rgba{255, 127, 14, 255}});
  const int si = lastAt(r_.scans, t);
  if (view_.lidar && si >= 0) {
    const auto& s = r_.scans[si];
    scan_.time = s["t"].get<double>();
    scan_.pose = Pose2{vec(s["from"]), s["from"][2].get<double>()};
    scan_.angle_min = r_.header["lidar"].value("angle_min", 0.0);
    scan_.angle_increment = r_.header["lidar"].value("angle_increment", 0.0);
    scan_.range_max = r_.header["lidar"].value("range_max", 20.0);
    scan_.ranges.assign(s["scan"].begin(), s["scan"].end());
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

void writeWhole(const std::filesystem::path& file, const std::string& text) {
  namespace fs = std::filesystem;
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  const fs::path part = file.string() + ".part";
  {
    std::ofstream out(part, std::ios::binary);
    out << text;
    if (!out) {
      fs::remove(part);
      throw ExitError(1, "cannot write " + part.string());
    }
  }
  fs::rename(part, file);
}

long writeReplayVideo(const Recording& r, const ReplayView& view, const std::string& file, double speed,
                      int fps) {
  VideoOptions vo;
  vo.file = file;
  vo.fps = fps;
  vo.width = view.width;
  vo.height = view.height;
  const double duration = recordedDuration(r);
  const long frames = static_cast<long>(std::floor(duration * fps / speed)) + 1;
  ReplayFrames draw(r, view);
  VideoEncoder enc(vo);
  for (long k = 0; k < frames; ++k) enc.add(draw.at(std::min(duration, k * speed / fps)));
  enc.finish();
  return frames;
}

int writeAgentReplays(const learning::ExperimentConfig& c, const std::filesystem::path& dir,
                      const std::filesystem::path& out) {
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
  int written = 0;
  for (const auto& [agent, episode] : last) {
    const std::filesystem::path rec = learning::recordingFile(c, dir.string(), agent, 0, episode);
    if (!std::filesystem::exists(rec)) continue;
    const Recording r = learning::readRecording(rec);
    writeReplayVideo(r, ReplayView{}, (out / "replays" / (agent + ".mp4")).string(), 10.0, 30);
    writeWhole(out / "replays" / (agent + ".html"), replayHtml(r));
    ++written;
  }
  return written;
}

}  // namespace tmprl::cli
