// The exact Euclidean distance transform (segmentation.hpp): Felzenszwalb and Huttenlocher's
// lower envelope of parabolas, once down the columns and once along the rows.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "tmprl/world/segmentation.hpp"

namespace tmprl::world {
namespace {

constexpr std::int32_t kFar = std::numeric_limits<std::int32_t>::max() / 4;

// The lower envelope of the parabolas (x - q)^2 + f[q] over the q with f[q] < kFar, evaluated at
// every x (Felzenszwalb and Huttenlocher, section 3).
void envelope(const std::int32_t* f, int n, std::int32_t* d, std::int32_t* arg, std::vector<int>& v,
              std::vector<double>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d, d + n, kFar);
    std::fill(arg, arg + n, -1);
    return;
  }
  k = 0;
  for (int x = 0; x < n; ++x) {
    while (z[k + 1] < x) ++k;
    const std::int64_t dx = x - v[k];
    d[x] = static_cast<std::int32_t>(std::min<std::int64_t>(kFar, dx * dx + f[v[k]]));
    arg[x] = v[k];
  }
}

}  // namespace

void distanceTransform(const std::vector<std::uint8_t>& blocked, int width, int height,
                       std::vector<std::int32_t>& squared, std::vector<std::int32_t>& nearest) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  // Columns: the squared distance to the nearest blocked cell in the same column, and its row.
  std::vector<std::int32_t> g(n, kFar), grow(n, -1);
  for (int x = 0; x < width; ++x) {
    int last = -1;
    for (int y = 0; y < height; ++y) {
      if (blocked[static_cast<std::size_t>(y) * width + x]) last = y;
      if (last >= 0) {
        const std::int64_t dy = y - last;
        g[static_cast<std::size_t>(y) * width + x] =
            static_cast<std::int32_t>(std::min<std::int64_t>(kFar, dy * dy));
        grow[static_cast<std::size_t>(y) * width + x] = last;
      }
    }
    last = -1;
    for (int y = height - 1; y >= 0; --y) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      if (blocked[i]) last = y;
      if (last >= 0) {
        const std::int64_t dy = last - y;
        if (dy * dy < g[i]) {
          g[i] = static_cast<std::int32_t>(dy * dy);
          grow[i] = last;
        }
      }
    }
  }
  // Rows: the lower envelope over the columns.
  squared.assign(n, kFar);
  nearest.assign(n, -1);
  std::vector<int> v(width + 1);
  std::vector<double> z(width + 2);
  std::vector<std::int32_t> arg(width);
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    envelope(&g[row], width, &squared[row], arg.data(), v, z);
    for (int x = 0; x < width; ++x)
      if (arg[x] >= 0) nearest[row + x] = grow[row + arg[x]] * width + arg[x];
  }
}

}  // namespace tmprl::world
