#pragma once
// Files that a reader, or a kill, never sees half of: each is written under a temporary name
// (PATH.tmp) and renamed into place once whole. Results, reports, replay pages.

#include <filesystem>
#include <fstream>
#include <string>

namespace tmprl {

/// A file written under `path`.tmp and renamed to `path` on commit(); streamed, so the whole
/// text is never held in memory. Destroyed without commit(), it leaves `path` untouched and
/// removes what it wrote.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  /// Closes and renames into place; throws std::runtime_error when the file could not be written.
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` whole or not at all (its folder made when missing); throws
/// std::runtime_error when it cannot.
void writeAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace tmprl
