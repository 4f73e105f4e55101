#pragma once
// Diagnostics for bad input: every problem found in a world, robot or config file is
// reported as `file:line:col: error: message (where)`, and loading throws LoadError
// carrying all of them. Bad input never reaches the simulator.

#include <stdexcept>
#include <string>
#include <vector>

namespace tmprl::sim {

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

}  // namespace tmprl::sim
