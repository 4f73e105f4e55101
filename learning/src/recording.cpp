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
using nlohmann::json;

// A tenth of a millimetre (and of a milliradian) is finer than anything drawn; rounding keeps
// files small. Ranges are kept to the millimetre. Both are idempotent, so a recording read back
// writes the same text.
double fine(double v) {
  return std::round(v * 1e4) / 1e4;
}
json point(const world::Vec2& p) {
  return {fine(p.x()), fine(p.y())};
}
json pose(const world::Pose2& p) {
  return {fine(p.position.x()), fine(p.position.y()), fine(p.yaw)};
}

// --- the lines of the file ---------------------------------------------------------------------

json headerJson(const RecordingHeader& h) {
  json walls = json::array(), doors = json::array(), regions = json::array();
  for (const auto& b : h.walls)
    walls.push_back({fine(b.x), fine(b.y), fine(b.half_length), fine(b.half_width), fine(b.yaw)});
  for (const auto& d : h.doors) {
    doors.push_back({{"name", d.name},
                     {"center", point(d.center)},
                     {"yaw", fine(d.yaw)},
                     {"width", fine(d.width)},
                     {"thickness", fine(d.thickness)}});
    if (d.leaf)
      doors.back()["leaf"] = {{"hinge_end", d.leaf->hinge_end},
                              {"toward", d.leaf->toward},
                              {"open_angle", fine(d.leaf->open_angle)}};
  }
  for (const auto& r : h.regions) {
    json poly = json::array();
    for (const auto& p : r.polygon) poly.push_back(point(p));
    regions.push_back({{"name", r.name}, {"polygon", poly}});
  }
  json out{{"format", kRecordingFormat},
           {"version", kRecordingVersion},
           {"title", h.title},
           {"world", h.world},
           {"time_of_day", h.time_of_day},
           {"robot", {{"radius", h.robot_radius}}},
           {"lidar",
            {{"rays", h.lidar.rays},
             {"angle_min", h.lidar.angle_min},
             {"angle_increment", h.lidar.angle_increment},
             {"range_max", h.lidar.range_max}}},
           {"walls", walls},
           {"doors", doors},
           {"regions", regions},
           {"people", h.people},
           {"person_radius", h.person_radius}};
  if (!h.fleet.empty()) {
    json fleet = json::array();
    for (const auto& r : h.fleet) fleet.push_back({{"name", r.name}, {"radius", r.radius}});
    out["fleet"] = fleet;
  }
  if (!h.cylinders.empty()) {
    json cylinders = json::array();
    for (const auto& c : h.cylinders) cylinders.push_back({fine(c.x), fine(c.y), fine(c.radius)});
    out["cylinders"] = cylinders;
  }
  return out;
}

json frameJson(const RecordedFrame& f, bool people) {
  json j{{"t", fine(f.t)}, {"pose", pose(f.pose)}, {"doors", f.doors}, {"action", f.action}};
  if (!f.leaves.empty()) {
    json leaves = json::array();
    for (double a : f.leaves) leaves.push_back(fine(a));
    j["leaves"] = leaves;
  }
  if (people) {
    json ps = json::array();
    for (const auto& p : f.people) ps.push_back(point(p));
    j["people"] = ps;
  }
  if (!f.others.empty()) {
    json others = json::array();
    for (const auto& p : f.others) others.push_back(pose(p));
    j["others"] = others;
  }
  return j;
}

json scanJson(const RecordedScan& s) {
  std::vector<double> ranges(s.ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = std::round(s.ranges[i] * 1e3) / 1e3;
  return {{"t", fine(s.t)}, {"scan", ranges}, {"from", pose(s.from)}};
}

// A range rounded to the millimetre, as json(std::round(r * 1e3) / 1e3).dump() writes it: the
// shortest decimal that reads back as that double, which for a whole number of millimetres m is
// m / 1000 itself, written without trailing zeros but with at least one decimal ("10.0",
// "3.25", "-0.0"). A scan's 360 ranges are most of a recording; formatted here, not through
// a json array of doubles, writeRecording takes half the time (Recording.ScanLinesAreJsonDumps
// checks the two agree).
void appendMillimetres(std::string& out, double r) {
  const double v = std::round(r * 1e3);
  if (!std::isfinite(v) || std::abs(v) >= 1e12) {
    out += json(v / 1e3).dump();
    return;
  }
  const auto m = static_cast<long long>(std::abs(v));
  if (std::signbit(v)) out += '-';
  out += std::to_string(m / 1000);
  out += '.';
  const int frac = static_cast<int>(m % 1000);
  const char digits[3] = {static_cast<char>('0' + frac / 100), static_cast<char>('0' + frac / 10 % 10),
                          static_cast<char>('0' + frac % 10)};
  int n = 3;
  while (n > 1 && digits[n - 1] == '0') --n;
  out.append(digits, static_cast<std::size_t>(n));
}

// scanJson(s).dump(), written directly (the keys in json's order: from, scan, t).
std::string scanLine(const RecordedScan& s) {
  std::string line = "{\"from\":" + pose(s.from).dump() + ",\"scan\":[";
  line.reserve(line.size() + 6 * s.ranges.size() + 32);
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (i > 0) line += ',';
    appendMillimetres(line, s.ranges[i]);
  }
  line += "],\"t\":" + json(fine(s.t)).dump() + "}";
  return line;
}

json pathJson(const RecordedPath& p) {
  json pts = json::array();
  for (const auto& q : p.points) pts.push_back(point(q));
  return {{"t", fine(p.t)}, {"path", pts}};
}

json endJson(const Recording& r) {
  return {{"end", true}, {"outcome", r.outcome}, {"sim_time", fine(r.sim_time)}};
}

// The world as it is drawn, rounded as it is written.
RecordingHeader describe(const sim::World& world, const std::string& title, int robot) {
  const world::WorldSpec& s = world.spec();
  RecordingHeader h;
  h.title = title;
  h.world = s.name;
  h.time_of_day = world.timeOfDay();
  h.robot_radius = s.robotModel(robot).footprint_radius;
  for (const auto& w : s.walls) {
    const world::Vec2 u = w.axis();
    h.walls.push_back(
        {w.center().x(), w.center().y(), w.halfLength(), w.halfWidth(), std::atan2(u.y(), u.x())});
  }
  for (const auto& o : s.obstacles) {
    if (o.shape == world::ObstacleSpec::Shape::Box)
      h.walls.push_back(
          {o.pose.position.x(), o.pose.position.y(), 0.5 * o.size.x(), 0.5 * o.size.y(), o.pose.yaw});
    else
      h.cylinders.push_back({o.pose.position.x(), o.pose.position.y(), o.radius});
  }
  for (const auto& d : s.doors) {
    RecordingHeader::Door door{d.name, d.center, d.yaw, d.width, d.thickness, std::nullopt};
    if (d.model == world::DoorModel::Hinge)
      door.leaf = RecordingHeader::Leaf{d.swing.hinge_end, d.swing.toward, d.swing.open_angle};
    h.doors.push_back(door);
  }
  for (const auto& r : s.regions) h.regions.push_back({r.name, r.polygon});
  const world::LidarSpec& lidar = s.robotModel(robot).lidar;
  h.lidar.rays = lidar.rays;
  h.lidar.range_max = lidar.range_max;
  sim::lidarAngles(lidar, h.lidar.angle_min, h.lidar.angle_increment);
  h.people = s.hasPeople();
  if (!s.robots.empty()) {  // the recorded robot first, then the others in fleet order
    h.fleet.push_back({s.robotName(robot), s.robotModel(robot).footprint_radius});
    for (int r = 0; r < s.robotCount(); ++r)
      if (r != robot) h.fleet.push_back({s.robotName(r), s.robotModel(r).footprint_radius});
  }
  return h;
}

}  // namespace

// --- Recording ----------------------------------------------------------------------------------

double Recording::duration() const {
  return std::max(frames.empty() ? 0.0 : frames.back().t, sim_time);
}

namespace {
template <class List>
int lastAt(const List& list, double t) {
  const auto it =
      std::upper_bound(list.begin(), list.end(), t, [](double v, const auto& r) { return v < r.t; });
  return static_cast<int>(it - list.begin()) - 1;
}
}  // namespace

int Recording::frameAt(double t) const {
  return lastAt(frames, t);
}
int Recording::scanAt(double t) const {
  return lastAt(scans, t);
}
int Recording::pathAt(double t) const {
  return lastAt(paths, t);
}

world::Pose2 Recording::poseAt(double t) const {
  const int i = std::max(0, frameAt(t));
  const world::Pose2 a = frames[i].pose;
  if (i + 1 >= static_cast<int>(frames.size())) return a;
  const double t0 = frames[i].t, t1 = frames[i + 1].t;
  if (t <= t0 || t1 <= t0) return a;
  const world::Pose2& g = frames[i + 1].pose;
  const double s = (t - t0) / (t1 - t0);
  const double dyaw = std::remainder(g.yaw - a.yaw, 2.0 * M_PI);
  return world::Pose2{a.position + s * (g.position - a.position), a.yaw + s * dyaw};
}

// --- Recorder -----------------------------------------------------------------------------------

void Recorder::begin(const sim::World& world, const std::string& title, int robot) {
  *this = Recorder();
  active_ = true;
  robot_ = robot;
  header_ = describe(world, title, robot);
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
          world.robotPose(robot_),
          std::vector<std::uint8_t>(world.spec().doors.size()),
          static_cast<int>(actions_.size()) - 1,
          {},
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
      header_.person_radius = p.radius;
    }
  }
  for (int r = 0; r < world.robotCount(); ++r)
    if (r != robot_) f.others.push_back(world.robotPose(r));
  frames_.push_back(std::move(f));
  if (world.scanCount() != last_scan_ && !world.scan(robot_).ranges.empty()) {
    last_scan_ = world.scanCount();
    const world::LidarScan& s = world.scan(robot_);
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

Recording Recorder::recording() const {
  Recording r;
  r.header = header_;
  for (const auto& f : frames_)
    r.frames.push_back({f.t, f.pose, f.doors, actions_[f.action], f.leaves, f.people, f.others});
  for (const auto& s : scans_)
    r.scans.push_back({s.t, s.from, std::vector<double>(s.ranges.begin(), s.ranges.end())});
  r.paths = paths_;
  r.outcome = outcome_;
  r.sim_time = sim_time_;
  return r;
}

void Recorder::write(const fs::path& file) const {
  writeRecording(recording(), file);
}

// --- the file -----------------------------------------------------------------------------------

json recordingJson(const Recording& r) {
  json frames = json::array(), scans = json::array(), paths = json::array();
  for (const auto& f : r.frames) frames.push_back(frameJson(f, r.header.people));
  for (const auto& s : r.scans) scans.push_back(scanJson(s));
  for (const auto& p : r.paths) paths.push_back(pathJson(p));
  return {{"header", headerJson(r.header)},
          {"frames", frames},
          {"scans", scans},
          {"paths", paths},
          {"end", endJson(r)}};
}

void writeRecording(const Recording& r, const fs::path& file) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  const fs::path part = file.string() + ".part";
  std::ostringstream out;
  out << headerJson(r.header).dump() << '\n';
  // Frames, scans and paths in one time order (a path, then a scan, after the frame of its tick).
  std::size_t s = 0, p = 0;
  auto flushUpTo = [&](double t) {
    for (; p < r.paths.size() && r.paths[p].t <= t; ++p) out << pathJson(r.paths[p]).dump() << '\n';
    for (; s < r.scans.size() && r.scans[s].t <= t; ++s) out << scanLine(r.scans[s]) << '\n';
  };
  for (const auto& f : r.frames) {
    out << frameJson(f, r.header.people).dump() << '\n';
    flushUpTo(f.t);
  }
  flushUpTo(1e300);
  out << endJson(r).dump() << '\n';
  // gzip at its fastest level: about a fifth of the text, at little cost per episode.
  const std::string text = out.str();
  gzFile gz = gzopen(part.c_str(), "wb1");
  const bool ok =
      gz && gzwrite(gz, text.data(), static_cast<unsigned>(text.size())) == static_cast<int>(text.size());
  if (!gz || gzclose(gz) != Z_OK || !ok) throw std::runtime_error("cannot write " + part.string());
  fs::rename(part, file);
}

}  // namespace tmprl::learning
