#include "tmprl/check.hpp"

#include <filesystem>

namespace tmprl {

void failCheck(const char* file, int line, const char* condition, const std::string& message) {
  throw InternalError("internal error at " + std::filesystem::path(file).filename().string() + ":" +
                      std::to_string(line) + ": " + condition + " failed: " + message);
}

}  // namespace tmprl
