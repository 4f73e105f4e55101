#pragma once
// Diagnostics for bad input: every problem found in a world, robot or config file is
// reported as `file:line:col: error: message (where)`, and loading throws LoadError
// carrying all of them. Bad input never reaches the simulator.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace tmprl::world {

/// A place in a text file. Line and column are 1-based; 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  SourceLocation where;
  std::string message;  ///< what is wrong
  std::string path;     ///< where in the document, e.g. "doors[2].width"; may be empty

  /// `file:line:col: error: message (path)`.
  std::string format() const;
};

/// Thrown at the input boundary when a file cannot be loaded. what() holds every
/// diagnostic, one per line, in the order they were found.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A number for a message, to `significant` digits ("0.1", "2.5e+03").
std::string shortNumber(double v, int significant = 3);

/// Input files larger than this are refused rather than read (a world, config or map is far
/// smaller; a path to /dev/zero or a wrong file should not hang or exhaust memory).
constexpr std::uintmax_t kMaxInputFileBytes = 256u << 20;

/// Reads a whole input file into `text`. Returns an empty string on success, else why not:
/// it does not exist, is not a regular file (a folder, a device, a pipe), is larger than
/// kMaxInputFileBytes, or cannot be read. `what` names the file in the message ("world file").
std::string readInputFile(const std::filesystem::path& file, const std::string& what, std::string& text);

}  // namespace tmprl::world
