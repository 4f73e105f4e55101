#pragma once
// Result files written so that a reader, or a kill, never sees half of one (private to
// tmprl::learning): each is written under a temporary name and renamed into place.

#include <filesystem>
#include <fstream>
#include <string>

namespace tmprl::learning {

/// A file written under `path`.tmp and renamed to `path` on commit(); streamed, so the whole
/// text is never held in memory. Destroyed without commit(), it leaves `path` untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  std::ofstream& stream() { return out_; }
  /// Closes and renames into place; throws std::runtime_error when the file could not be written.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
};

/// Writes `text` to `path` through an AtomicFile.
void writeAtomically(const std::filesystem::path& path, const std::string& text);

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
