#include "tmprl/learning/recording.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "tmprl/sim/lidar.hpp"

namespace tmprl::learning {
namespace {

namespace fs = std::filesystem;

// A tenth of a millimetre (and of a milliradian) is finer than anything drawn; rounding keeps
// files small.
double fine(double v) {
  return std::round(v * 1e4) / 1e4;
}
nlohmann::json point(const world::Vec2& p) {
  return {fine(p.x()), fine(p.y())};
}
nlohmann::json pose(const world::Pose2& p) {
  return {fine(p.position.x()), fine(p.position.y()), fine(p.yaw)};
}

nlohmann::json describe(const sim::World& world, const std::string& title) {
  const world::WorldSpec& s = world.spec();
  nlohmann::json walls = nlohmann::json::array(), doors = nlohmann::json::array(),
                 regions = nlohmann::json::array();
  for (const auto& w : s.walls) {
    const world::Vec2 u = w.axis();
    walls.push_back({fine(w.center().x()), fine(w.center().y()), fine(w.halfLength()), fine(w.halfWidth()),
                     fine(std::atan2(u.y(), u.x()))});
  }
  for (const auto& o : s.obstacles)
    if (o.shape == world::ObstacleSpec::Shape::Box)
      walls.push_back({fine(o.pose.position.x()), fine(o.pose.position.y()), fine(0.5 * o.size.x()),
                       fine(0.5 * o.size.y()), fine(o.pose.yaw)});
  for (const auto& d : s.doors) {
    doors.push_back({{"name", d.name},
                     {"center", point(d.center)},
                     {"yaw", fine(d.yaw)},
                     {"width", fine(d.width)},
                     {"thickness", fine(d.thickness)}});
    if (d.model == world::DoorModel::Hinge)  // where the leaf hangs: frames carry its angle
      doors.back()["leaf"] = {{"hinge_end", d.swing.hinge_end},
                              {"toward", d.swing.toward},
                              {"open_angle", fine(d.swing.open_angle)}};
  }
  for (const auto& r : s.regions) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& p : r.polygon) poly.push_back(point(p));
    regions.push_back({{"name", r.name}, {"polygon", poly}});
  }
  const world::LidarSpec& lidar = s.robot.lidar;
  double angle_min = 0.0, increment = 0.0;
  sim::lidarAngles(lidar, angle_min, increment);
  return {{"format", kRecordingFormat},
          {"version", kRecordingVersion},
          {"title", title},
          {"world", s.name},
          {"start_of_day", world.timeOfDay()},
          {"robot", {{"radius", s.robot.footprint_radius}}},
          {"lidar",
           {{"rays", lidar.rays},
            {"angle_min", angle_min},
            {"angle_increment", increment},
            {"range_max", lidar.range_max}}},
          {"walls", walls},
          {"doors", doors},
          {"regions", regions}};
}

}  // namespace

void Recorder::begin(const sim::World& world, const std::string& title) {
  *this = Recorder();
  active_ = true;
  header_ = describe(world, title);
  header_["people"] = world.spec().hasPeople();
  for (const auto& d : world.spec().doors) hinged_ = hinged_ || d.model == world::DoorModel::Hinge;
  t0_ = world.time();
  last_scan_ = world.scanCount();
}

void Recorder::tick(const sim::World& world, const std::string& action) {
  if (!active_) return;
  const double t = world.time() - t0_;
  if (t <= last_t_) return;
  last_t_ = t;
  if (actions_.empty() || actions_.back() != action) actions_.push_back(action);
  Frame f{t,
          world.robotPose(),
          std::vector<std::uint8_t>(world.spec().doors.size()),
          static_cast<int>(actions_.size()) - 1,
          {},
          {}};
  for (std::size_t d = 0; d < f.doors.size(); ++d) f.doors[d] = world.doorOpen(static_cast<int>(d)) ? 1 : 0;
  if (hinged_)
    for (std::size_t d = 0; d < f.doors.size(); ++d) f.leaves.push_back(world.leafAngle(static_cast<int>(d)));
  if (world.spec().hasPeople()) {
    people_now_.clear();
    world.recordPeople(t, people_now_);
    for (const auto& p : people_now_) {
      f.people.push_back(p.position);
      person_radius_ = p.radius;
    }
  }
  frames_.push_back(std::move(f));
  if (world.scanCount() != last_scan_ && !world.scan().ranges.empty()) {
    last_scan_ = world.scanCount();
    const world::LidarScan& s = world.scan();
    scans_.push_back({s.time - t0_, s.pose, s.ranges});
  }
}

void Recorder::path(double when, const std::vector<world::Vec2>& points) {
  if (active_) paths_.push_back({when - t0_, points});
}

void Recorder::end(const sim::World& world, const std::string& outcome) {
  if (!active_) return;
  outcome_ = outcome;
  sim_time_ = world.time() - t0_;
}

void Recorder::write(const fs::path& file) const {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  const fs::path part = file.string() + ".part";
  {
    std::ostringstream out;
    nlohmann::json header = header_;
    header["person_radius"] = person_radius_;
    out << header.dump() << '\n';
    // Frames, scans and paths in one time order (a scan after the frame of its tick).
    std::size_t s = 0, p = 0;
    auto flushUpTo = [&](double t) {
      for (; p < paths_.size() && paths_[p].t <= t; ++p) {
        nlohmann::json pts = nlohmann::json::array();
        for (const auto& q : paths_[p].points) pts.push_back(point(q));
        out << nlohmann::json{{"t", fine(paths_[p].t)}, {"path", pts}}.dump() << '\n';
      }
      for (; s < scans_.size() && scans_[s].t <= t; ++s) {
        std::vector<double> ranges(scans_[s].ranges.size());
        for (std::size_t i = 0; i < ranges.size(); ++i)
          ranges[i] = std::round(scans_[s].ranges[i] * 1e3) / 1e3;
        out << nlohmann::json{{"t", fine(scans_[s].t)}, {"scan", ranges}, {"from", pose(scans_[s].from)}}
                   .dump()
            << '\n';
      }
    };
    for (const auto& f : frames_) {
      nlohmann::json j{
          {"t", fine(f.t)}, {"pose", pose(f.pose)}, {"doors", f.doors}, {"action", actions_[f.action]}};
      if (!f.leaves.empty()) {
        nlohmann::json leaves = nlohmann::json::array();
        for (double a : f.leaves) leaves.push_back(fine(a));
        j["leaves"] = leaves;
      }
      if (header_.value("people", false)) {
        nlohmann::json people = nlohmann::json::array();
        for (const auto& p : f.people) people.push_back(point(p));
        j["people"] = people;
      }
      out << j.dump() << '\n';
      flushUpTo(f.t);
    }
    flushUpTo(1e300);
    out << nlohmann::json{{"end", true}, {"outcome", outcome_}, {"sim_time", fine(sim_time_)}}.dump() << '\n';
    // gzip at its fastest level: about a fifth of the text, at little cost per episode.
    const std::string text = out.str();
    gzFile gz = gzopen(part.c_str(), "wb1");
    const bool ok =
        gz && gzwrite(gz, text.data(), static_cast<unsigned>(text.size())) == static_cast<int>(text.size());
    if (!gz || gzclose(gz) != Z_OK || !ok) throw std::runtime_error("cannot write " + part.string());
  }
  fs::rename(part, file);
}

Recording readRecording(const fs::path& file) {
  // gzip or plain text alike (zlib reads an uncompressed file as it is).
  std::unique_ptr<gzFile_s, int (*)(gzFile)> gz(
      fs::is_regular_file(file) ? gzopen(file.c_str(), "rb") : nullptr, gzclose);
  if (!gz)
    throw world::LoadError(
        {world::Diagnostic{{file.string(), 0, 0}, "cannot read the recording (missing or unreadable)", ""}});
  std::string all;
  char buf[1 << 16];
  for (int n; (n = gzread(gz.get(), buf, sizeof buf)) > 0;) all.append(buf, static_cast<std::size_t>(n));
  int zerr = Z_OK;
  const char* zmsg = gzerror(gz.get(), &zerr);
  if (zerr != Z_OK && zerr != Z_STREAM_END) {
    const int lines = static_cast<int>(std::count(all.begin(), all.end(), '\n'));
    throw world::LoadError({world::Diagnostic{
        {file.string(), lines + 1, 1},
        std::string("the recording is truncated or damaged: its compressed text ends early (") + zmsg + ")",
        ""}});
  }
  std::istringstream in(all);
  Recording r;
  std::string text;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    throw world::LoadError({world::Diagnostic{{file.string(), line_no, 1}, why, ""}});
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

}  // namespace tmprl::learning
