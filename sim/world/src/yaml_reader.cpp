#include "tmprl/world/yaml_reader.hpp"

#include <cmath>
#include <sstream>

#include "tmprl/world/clock.hpp"

namespace tmprl::world::yaml {

SourceLocation Context::at(const YAML::Mark& mark) const {
  if (mark.is_null()) return {file_, 0, 0};
  return {file_, mark.line + 1, mark.column + 1};
}

SourceLocation Context::at(const YAML::Node& node) const {
  if (!node.IsDefined()) return {file_, 0, 0};
  return at(node.Mark());
}

void Context::error(const SourceLocation& where, const std::string& path, std::string message) {
  diagnostics_.push_back(Diagnostic{where, std::move(message), path});
}

void Context::throwIfFailed() const {
  if (!diagnostics_.empty()) throw LoadError(diagnostics_);
}

YAML::Node Context::parse(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    error(at(e.mark), "", "invalid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    error(at(e.mark), "", std::string("invalid YAML: ") + e.what());
  }
  return YAML::Node(YAML::NodeType::Null);
}

std::optional<double> toDouble(Context& ctx, const YAML::Node& n, const std::string& path) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    std::istringstream in(s);
    in.imbue(std::locale::classic());
    double v;
    if (in >> v && (in >> std::ws).eof() && std::isfinite(v)) return v;
  }
  ctx.error(n, path, "expected a finite number");
  return std::nullopt;
}

std::optional<int> toInt(Context& ctx, const YAML::Node& n, const std::string& path) {
  if (n.IsScalar()) {
    std::istringstream in(n.Scalar());
    long long v;
    if (in >> v && (in >> std::ws).eof() && v >= -2147483647LL && v <= 2147483647LL)
      return static_cast<int>(v);
  }
  ctx.error(n, path, "expected an integer");
  return std::nullopt;
}

std::optional<bool> toBool(Context& ctx, const YAML::Node& n, const std::string& path) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  ctx.error(n, path, "expected true or false");
  return std::nullopt;
}

std::optional<std::string> toString(Context& ctx, const YAML::Node& n, const std::string& path) {
  if (n.IsScalar() && !n.Scalar().empty()) return n.Scalar();
  ctx.error(n, path, "expected a non-empty string");
  return std::nullopt;
}

std::optional<double> toTimeOfDay(Context& ctx, const YAML::Node& n, const std::string& path) {
  const auto text = toString(ctx, n, path);
  if (!text) return std::nullopt;
  const auto t = parseTimeOfDay(*text);
  if (!t)
    ctx.error(n, path, "expected a time of day HH:MM or HH:MM:SS (00:00 to 24:00), not '" + *text + "'");
  return t;
}

std::optional<std::vector<double>> toNumbers(Context& ctx, const YAML::Node& n, const std::string& path,
                                             std::size_t count) {
  if (!n.IsSequence() || n.size() != count) {
    ctx.error(n, path, "expected a list of " + std::to_string(count) + " numbers");
    return std::nullopt;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    auto v = toDouble(ctx, n[i], indexPath(path, i));
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<Vec2> toVec2(Context& ctx, const YAML::Node& n, const std::string& path) {
  auto v = toNumbers(ctx, n, path, 2);
  if (!v) return std::nullopt;
  return Vec2((*v)[0], (*v)[1]);
}

std::optional<Pose2> toPose(Context& ctx, const YAML::Node& n, const std::string& path, Yaw yaw) {
  const bool yaw_optional = yaw == Yaw::Optional;
  if (n.IsSequence() && n.size() == 2 && yaw_optional) {
    auto v = toVec2(ctx, n, path);
    if (!v) return std::nullopt;
    return Pose2{*v, 0.0};
  }
  if (!n.IsSequence() || n.size() != 3) {
    ctx.error(n, path,
              yaw_optional ? "expected [x, y] or [x, y, yaw_degrees]" : "expected [x, y, yaw_degrees]");
    return std::nullopt;
  }
  auto v = toNumbers(ctx, n, path, 3);
  if (!v) return std::nullopt;
  return Pose2{Vec2((*v)[0], (*v)[1]), wrapAngle(degToRad((*v)[2]))};
}

std::optional<Polygon> toPolygon(Context& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence()) {
    ctx.error(n, path, "expected a list of [x, y] points");
    return std::nullopt;
  }
  Polygon poly;
  for (std::size_t i = 0; i < n.size(); ++i) {
    auto p = toVec2(ctx, n[i], indexPath(path, i));
    if (!p) return std::nullopt;
    poly.push_back(*p);
  }
  return poly;
}

MapReader::MapReader(Context& ctx, const YAML::Node& node, std::string path)
    : ctx_(ctx), node_(node), path_(std::move(path)) {
  valid_ = node.IsMap();
  if (!valid_) ctx_.error(node, path_, "expected a mapping of keys to values");
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node& map = node_;
  return valid_ && map[key].IsDefined();
}

namespace {
// A node for which IsDefined() is false (a default-constructed YAML::Node is a defined null).
YAML::Node absent() {
  static const YAML::Node empty(YAML::NodeType::Map);
  return empty["absent"];
}
}  // namespace

YAML::Node MapReader::get(const std::string& key) {
  known_.insert(key);
  if (!valid_) return absent();
  const YAML::Node& map = node_;  // const lookup never inserts
  return map[key];
}

YAML::Node MapReader::require(const std::string& key) {
  YAML::Node n = get(key);
  if (valid_ && !n.IsDefined()) ctx_.error(node_, path_, "missing required key '" + key + "'");
  return n;
}

namespace {
template <class T, class F>
void readWith(MapReader& r, const std::string& key, T& out, Key need, F convert) {
  const YAML::Node n = need == Key::Required ? r.require(key) : r.get(key);
  if (!n.IsDefined()) return;
  if (auto v = convert(n)) out = *v;
}
}  // namespace

void MapReader::read(const std::string& key, double& out, Key need) {
  readWith(*this, key, out, need, [&](const YAML::Node& n) { return toDouble(ctx_, n, pathOf(key)); });
}
void MapReader::read(const std::string& key, int& out, Key need) {
  readWith(*this, key, out, need, [&](const YAML::Node& n) { return toInt(ctx_, n, pathOf(key)); });
}
void MapReader::read(const std::string& key, bool& out, Key need) {
  readWith(*this, key, out, need, [&](const YAML::Node& n) { return toBool(ctx_, n, pathOf(key)); });
}
void MapReader::read(const std::string& key, std::string& out, Key need) {
  readWith(*this, key, out, need, [&](const YAML::Node& n) { return toString(ctx_, n, pathOf(key)); });
}

void MapReader::readPositive(const std::string& key, double& out, Key need) {
  readAtLeastZero(key, out, need, false);
}

void MapReader::readNonNegative(const std::string& key, double& out, Key need) {
  readAtLeastZero(key, out, need, true);
}

void MapReader::readAtLeastZero(const std::string& key, double& out, Key need, bool allow_zero) {
  const YAML::Node n = need == Key::Required ? require(key) : get(key);
  if (!n.IsDefined()) return;
  auto v = toDouble(ctx_, n, pathOf(key));
  if (!v) return;
  if (*v < 0.0 || (!allow_zero && *v == 0.0)) {
    ctx_.error(n, pathOf(key), std::string("must be ") + (allow_zero ? ">= 0" : "> 0"));
    return;
  }
  out = *v;
}

void MapReader::finish() {
  if (!valid_) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    if (!known_.count(key)) ctx_.error(kv.first, pathOf(key), "unknown key '" + key + "'");
  }
}

}  // namespace tmprl::world::yaml
