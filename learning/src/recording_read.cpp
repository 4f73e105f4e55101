// Reading a recording back (recording.hpp): gzip or plain text, line by line, every line checked
// and turned into its typed record; a damaged or foreign file is a world::LoadError at its line.
#include <zlib.h>

#include <algorithm>
#include <memory>
#include <sstream>

#include "tmprl/learning/recording.hpp"

namespace tmprl::learning {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

world::Vec2 vec(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}
world::Pose2 poseOf(const json& j) {
  return {vec(j), j.at(2).get<double>()};
}

RecordingHeader headerFrom(const json& j, int version) {
  RecordingHeader h;
  h.title = j.value("title", std::string());
  h.world = j.value("world", std::string("recording"));
  h.time_of_day = j.value(version >= 2 ? "time_of_day" : "start_of_day", 0.0);
  h.robot_radius = j.at("robot").value("radius", 0.25);
  const json& l = j.at("lidar");
  h.lidar = {l.value("rays", 0), l.value("angle_min", 0.0), l.value("angle_increment", 0.0),
             l.value("range_max", 20.0)};
  for (const auto& b : j.at("walls"))
    h.walls.push_back({b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>(),
                       b.at(3).get<double>(), b.at(4).get<double>()});
  if (j.contains("cylinders"))
    for (const auto& c : j.at("cylinders"))
      h.cylinders.push_back({c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>()});
  for (const auto& d : j.at("doors")) {
    RecordingHeader::Door door{
        d.value("name", std::string()), vec(d.at("center")),        d.value("yaw", 0.0),
        d.value("width", 1.0),          d.value("thickness", 0.05), std::nullopt};
    if (d.contains("leaf")) {
      const json& leaf = d.at("leaf");
      door.leaf = RecordingHeader::Leaf{leaf.value("hinge_end", 0), leaf.value("toward", 1.0),
                                        leaf.value("open_angle", 0.0)};
    }
    h.doors.push_back(door);
  }
  for (const auto& g : j.at("regions")) {
    RecordingHeader::Region region{g.value("name", std::string()), {}};
    for (const auto& p : g.at("polygon")) region.polygon.push_back(vec(p));
    h.regions.push_back(region);
  }
  h.people = j.value("people", false);
  h.person_radius = j.value("person_radius", 0.25);
  if (j.contains("fleet"))
    for (const auto& r : j.at("fleet"))
      h.fleet.push_back({r.value("name", std::string()), r.value("radius", 0.25)});
  return h;
}

RecordedFrame frameFrom(const json& j) {
  RecordedFrame f;
  f.t = j.at("t").get<double>();
  f.pose = poseOf(j.at("pose"));
  if (j.contains("doors"))
    for (const auto& d : j.at("doors")) f.doors.push_back(static_cast<std::uint8_t>(d.get<int>()));
  f.action = j.value("action", std::string());
  if (j.contains("leaves"))
    for (const auto& a : j.at("leaves")) f.leaves.push_back(a.get<double>());
  if (j.contains("people"))
    for (const auto& p : j.at("people")) f.people.push_back(vec(p));
  if (j.contains("others"))
    for (const auto& p : j.at("others")) f.others.push_back(poseOf(p));
  return f;
}

std::string readAll(const fs::path& file) {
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
  return all;
}

}  // namespace

Recording readRecording(const fs::path& file) {
  std::istringstream in(readAll(file));
  Recording r;
  std::string text;
  int line_no = 0, version = 0;
  bool header = false, ended = false;
  auto fail = [&](const std::string& why) {
    throw world::LoadError({world::Diagnostic{{file.string(), line_no, 1}, why, ""}});
  };
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty()) continue;
    if (ended) fail("text after the recording's end line");
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      fail("not a JSON object: not a tmprl recording, or a damaged one");
    try {
      if (line_no == 1) {
        if (j.value("format", "") != kRecordingFormat)
          fail("not a tmprl recording (no \"format\": \"tmprl-recording\")");
        version = j.value("version", 0);
        if (version < 1 || version > kRecordingVersion)
          fail("recording version " + j.value("version", json()).dump() +
               ", this tmprl reads versions 1 to " + std::to_string(kRecordingVersion));
        r.header = headerFrom(j, version);
        header = true;
      } else if (j.contains("end")) {
        r.outcome = j.value("outcome", std::string());
        r.sim_time = j.value("sim_time", 0.0);
        ended = true;
      } else if (!j.contains("t") || !j["t"].is_number()) {
        fail("a line without its time \"t\"");
      } else if (j.contains("pose")) {
        if (!j["pose"].is_array() || j["pose"].size() != 3) fail("a frame's pose is not [x, y, yaw]");
        r.frames.push_back(frameFrom(j));
      } else if (j.contains("scan")) {
        r.scans.push_back(
            {j.at("t").get<double>(), poseOf(j.at("from")), j.at("scan").get<std::vector<double>>()});
      } else if (j.contains("path")) {
        RecordedPath p{j.at("t").get<double>(), {}};
        for (const auto& q : j.at("path")) p.points.push_back(vec(q));
        r.paths.push_back(std::move(p));
      } else {
        fail("a line that is no frame, scan, path or end");
      }
    } catch (const json::exception& e) {
      fail(std::string("a damaged line: ") + e.what());
    }
  }
  if (!header) {
    line_no = 1;
    fail("an empty file, not a tmprl recording");
  }
  if (!ended) fail("the recording is truncated: it has no end line (was the run cut off?)");
  if (r.frames.empty()) fail("the recording has no frames");
  return r;
}

}  // namespace tmprl::learning
