#include "tmprl/planning/scan_points.hpp"

#include <algorithm>
#include <cmath>

namespace tmprl::planning {
namespace {
constexpr double kSlack = 1e-6;  // m: rounding in r_i and in |p_s - c| is far below this
constexpr double kBin = 0.5;     // m: returns are filed by range in bins this wide
constexpr double kBinsPerMetre = 1.0 / kBin;
constexpr int kWord = 64;
constexpr double kBehind = 1e-6;  // cos of a ray's angle below -kBehind: clearly behind the sensor
}  // namespace

// Each bin holds a bit per ray: a query ORs the bins its range window overlaps and walks the
// set bits, which come out in ray order.
void LazyScanPoints::reset(const world::LidarScan& scan) {
  scan_ = scan;
  const int n = static_cast<int>(scan_.ranges.size());
  words_ = (n + kWord - 1) / kWord;
  bins_ = static_cast<int>(std::ceil(scan_.range_max / kBin)) + 1;
  points_.resize(scan_.ranges.size());
  known_.assign(scan_.ranges.size(), 0);
  masks_.assign(static_cast<std::size_t>(bins_) * words_, 0);
  for (int i = 0; i < n; ++i) {
    const double r = scan_.ranges[i];
    if (!(r < scan_.range_max) || r < 0.0) continue;  // nothing seen (or not a range)
    const int b = std::min(bins_ - 1, static_cast<int>(r * kBinsPerMetre));
    masks_[static_cast<std::size_t>(b) * words_ + i / kWord] |= std::uint64_t{1} << (i % kWord);
  }
  // The rays ahead depend only on the scan's geometry: made again only when it changes.
  if (ahead_rays_ != scan_.ranges.size() || ahead_min_ != scan_.angle_min ||
      ahead_increment_ != scan_.angle_increment) {
    ahead_rays_ = scan_.ranges.size();
    ahead_min_ = scan_.angle_min;
    ahead_increment_ = scan_.angle_increment;
    ahead_.assign(words_, 0);
    for (int i = 0; i < n; ++i)
      if (!(std::cos(scan_.angleOf(i)) < -kBehind)) ahead_[i / kWord] |= std::uint64_t{1} << (i % kWord);
  }
}

const std::vector<Vec2>& LazyScanPoints::within(const Vec2& centre, double radius) {
  return collect(centre, radius, false);
}

const std::vector<Vec2>& LazyScanPoints::withinAhead(const Vec2& centre, double radius, double yaw) {
  return collect(centre, radius, centre == scan_.pose.position && yaw == scan_.pose.yaw);
}

const std::vector<Vec2>& LazyScanPoints::collect(const Vec2& centre, double radius, bool ahead_only) {
  out_.clear();
  if (bins_ == 0) return out_;
  const double offset = (scan_.pose.position - centre).norm();
  const double reach = radius + kSlack;
  // The bins of ranges in [offset - reach, offset + reach].
  const double lo = offset - reach, hi = offset + reach;
  const int b0 = lo <= 0.0 ? 0 : static_cast<int>(std::min<double>(bins_ - 1, std::floor(lo / kBin)));
  const int b1 =
      !std::isfinite(hi) ? bins_ - 1 : static_cast<int>(std::min<double>(bins_ - 1, std::floor(hi / kBin)));
  candidates_.assign(words_, 0);
  for (int b = b0; b <= b1; ++b)
    for (int w = 0; w < words_; ++w) candidates_[w] |= masks_[static_cast<std::size_t>(b) * words_ + w];
  if (ahead_only)
    for (int w = 0; w < words_; ++w) candidates_[w] &= ahead_[w];
  for (int w = 0; w < words_; ++w)
    for (std::uint64_t bits = candidates_[w]; bits != 0; bits &= bits - 1) {
      const int i = w * kWord + __builtin_ctzll(bits);
      if (std::abs(scan_.ranges[i] - offset) > reach) continue;
      if (!known_[i]) {
        points_[i] = scan_.point(i);
        known_[i] = 1;
      }
      if ((points_[i] - centre).norm() <= reach) out_.push_back(points_[i]);
    }
  return out_;
}

}  // namespace tmprl::planning
