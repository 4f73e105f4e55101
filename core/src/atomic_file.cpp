#include "tmprl/atomic_file.hpp"

#include <stdexcept>
#include <system_error>

namespace tmprl {

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void AtomicFile::commit() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  std::filesystem::rename(tmp_, path_);
  committed_ = true;
}

void writeAtomically(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace tmprl
