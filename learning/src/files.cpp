#include "files.hpp"

#include <sstream>

namespace tmprl::learning {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tmprl::learning
