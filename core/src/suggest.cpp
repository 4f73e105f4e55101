#include "tmprl/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace tmprl {

int editDistance(const std::string& a, const std::string& b) {
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: edits between a's first i and b's first j characters, three rows kept.
  std::vector<int> before(m + 1), last(m + 1), row(m + 1);
  std::iota(last.begin(), last.end(), 0);
  for (std::size_t i = 1; i <= n; ++i) {
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = same(a[i - 1], b[j - 1]) ? 0 : 1;
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + cost});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        row[j] = std::min(row[j], before[j - 2] + 1);  // two neighbours swapped
    }
    before.swap(last);
    last.swap(row);
  }
  return last[m];
}

std::vector<std::string> closestNames(const std::string& typed, const std::vector<std::string>& known) {
  const int limit = std::clamp(static_cast<int>(typed.size()) / 3, 1, 3);
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string t = lower(typed);
  std::vector<std::pair<int, std::size_t>> close;  // (distance, index)
  for (std::size_t i = 0; i < known.size(); ++i) {
    const std::string k = lower(known[i]);
    int d = editDistance(t, k);
    const bool prefix = t.size() >= 3 && (k.rfind(t, 0) == 0 || t.rfind(k, 0) == 0);
    if (d <= limit || prefix) close.push_back({prefix ? std::min(d, limit) : d, i});
  }
  std::stable_sort(close.begin(), close.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (const auto& [d, i] : close) out.push_back(known[i]);
  return out;
}

std::string unknownName(const std::string& kind, const std::string& typed,
                        const std::vector<std::string>& known, std::size_t list_up_to) {
  std::string text = "unknown " + kind + " '" + typed + "'";
  const std::vector<std::string> close = closestNames(typed, known);
  if (!close.empty()) {
    text += "; did you mean '" + close[0] + "'";
    if (close.size() > 1) text += " or '" + close[1] + "'";
    text += "?";
  }
  if (!known.empty() && known.size() <= list_up_to) {
    text += " (known: ";
    for (std::size_t i = 0; i < known.size(); ++i) text += (i ? ", " : "") + known[i];
    text += ")";
  } else if (known.empty()) {
    text += " (there are no " + kind + "s)";
  }
  return text;
}

}  // namespace tmprl
