#pragma once
// Reading result files back (private to tmprl::learning); writing them whole is
// tmprl/atomic_file.hpp's.

#include <filesystem>
#include <fstream>
#include <string>

#include "tmprl/atomic_file.hpp"

namespace tmprl::learning {

/// The whole file as bytes (empty when it cannot be read).
std::string readFile(const std::filesystem::path& path);

/// Copies the data lines (all but the header) of `from` to `to`, handing each to `each`.
template <class F>
void streamDataLines(const std::filesystem::path& from, std::ostream& to, F&& each) {
  std::ifstream in(from);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line))
    if (!line.empty()) {
      to << line << '\n';
      each(line);
    }
}

}  // namespace tmprl::learning
