#include "recording.hpp"

#include <cmath>

#include "commands.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

// Millimetres and milliradians are finer than anything drawn; rounding keeps files small.
double mm(double v) {
  return std::round(v * 1e4) / 1e4;
}
nlohmann::json point(const world::Vec2& p) {
  return {mm(p.x()), mm(p.y())};
}

nlohmann::json describe(const sim::World& world, const std::string& title) {
  const world::WorldSpec& s = world.spec();
  nlohmann::json walls = nlohmann::json::array(), doors = nlohmann::json::array(),
                 regions = nlohmann::json::array();
  for (const auto& w : s.walls) {
    const world::Vec2 u = w.axis();
    walls.push_back({mm(w.center().x()), mm(w.center().y()), mm(w.halfLength()), mm(w.halfWidth()),
                     mm(std::atan2(u.y(), u.x()))});
  }
  for (const auto& o : s.obstacles)
    if (o.shape == world::ObstacleSpec::Shape::Box)
      walls.push_back({mm(o.pose.position.x()), mm(o.pose.position.y()), mm(0.5 * o.size.x()),
                       mm(0.5 * o.size.y()), mm(o.pose.yaw)});
  for (const auto& d : s.doors)
    doors.push_back({{"name", d.name},
                     {"center", point(d.center)},
                     {"yaw", mm(d.yaw)},
                     {"width", mm(d.width)},
                     {"thickness", mm(d.thickness)}});
  for (const auto& r : s.regions) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& p : r.polygon) poly.push_back(point(p));
    regions.push_back({{"name", r.name}, {"polygon", poly}});
  }
  const world::LidarSpec& lidar = s.robot.lidar;
  const world::LidarScan& scan = world.scan();
  return {{"format", kRecordingFormat},
          {"version", kRecordingVersion},
          {"title", title},
          {"world", s.name},
          {"start_of_day", world.timeOfDay()},
          {"robot", {{"radius", s.robot.footprint_radius}}},
          {"lidar",
           {{"rays", lidar.rays},
            {"angle_min", scan.angle_min},
            {"angle_increment", scan.angle_increment},
            {"range_max", lidar.range_max}}},
          {"walls", walls},
          {"doors", doors},
          {"regions", regions}};
}

}  // namespace

RecordingWriter::RecordingWriter(const fs::path& file, const sim::World& world, const std::string& title)
    : file_(file), part_(file.string() + ".part"), t0_(world.time()), last_scan_(world.scanCount()) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  out_.open(part_, std::ios::binary);
  if (!out_) throw ExitError(1, "cannot write " + part_.string());
  line(describe(world, title));
}

void RecordingWriter::line(const nlohmann::json& j) {
  out_ << j.dump() << '\n';
}

void RecordingWriter::tick(const sim::World& world, double t, const std::string& action) {
  if (t <= last_t_) return;
  last_t_ = t;
  const world::Pose2 p = world.robotPose();
  std::vector<int> doors(world.spec().doors.size());
  for (std::size_t d = 0; d < doors.size(); ++d) doors[d] = world.doorOpen(static_cast<int>(d)) ? 1 : 0;
  line({{"t", mm(t)},
        {"pose", {mm(p.position.x()), mm(p.position.y()), mm(p.yaw)}},
        {"doors", doors},
        {"action", action}});
  if (static_cast<std::uint64_t>(world.scanCount()) != last_scan_ && !world.scan().ranges.empty()) {
    last_scan_ = world.scanCount();
    const world::LidarScan& s = world.scan();
    std::vector<double> ranges(s.ranges.size());
    for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = std::round(s.ranges[i] * 1e3) / 1e3;
    line({{"t", mm(s.time - t0_)},
          {"scan", ranges},
          {"from", {mm(s.pose.position.x()), mm(s.pose.position.y()), mm(s.pose.yaw)}}});
  }
}

void RecordingWriter::path(double t, const std::vector<world::Vec2>& points) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) pts.push_back(point(p));
  line({{"t", mm(t)}, {"path", pts}});
}

void RecordingWriter::finish(const std::string& outcome, double sim_time) {
  line({{"end", true}, {"outcome", outcome}, {"sim_time", mm(sim_time)}});
  out_.close();
  if (!out_) throw ExitError(1, "cannot write " + part_.string());
  fs::rename(part_, file_);
}

Recording readRecording(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ExitError(2, file.string() + ": error: cannot read the recording (missing or unreadable)");
  Recording r;
  std::string text;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    throw ExitError(2, file.string() + ":" + std::to_string(line_no) + ":1: error: " + why);
  };
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty()) continue;
    if (!r.end.is_null()) fail("text after the recording's end line");
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      fail("not a JSON object: not a tmprl recording, or a damaged one");
    if (line_no == 1) {
      if (j.value("format", "") != kRecordingFormat)
        fail("not a tmprl recording (no \"format\": \"tmprl-recording\")");
      if (j.value("version", 0) != kRecordingVersion)
        fail("recording version " + j.value("version", nlohmann::json()).dump() +
             ", this tmprl reads version " + std::to_string(kRecordingVersion));
      r.header = std::move(j);
      continue;
    }
    if (j.contains("end")) {
      r.end = std::move(j);
    } else if (!j.contains("t") || !j["t"].is_number()) {
      fail("a line without its time \"t\"");
    } else if (j.contains("pose")) {
      if (!j["pose"].is_array() || j["pose"].size() != 3) fail("a frame's pose is not [x, y, yaw]");
      r.frames.push_back(std::move(j));
    } else if (j.contains("scan")) {
      r.scans.push_back(std::move(j));
    } else if (j.contains("path")) {
      r.paths.push_back(std::move(j));
    } else {
      fail("a line that is no frame, scan, path or end");
    }
  }
  if (r.header.is_null()) {
    line_no = 1;
    fail("an empty file, not a tmprl recording");
  }
  if (r.end.is_null()) fail("the recording is truncated: it has no end line (was the run cut off?)");
  if (r.frames.empty()) fail("the recording has no frames");
  return r;
}

}  // namespace tmprl::cli
