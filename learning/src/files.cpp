#include "files.hpp"

#include <sstream>
#include <stdexcept>

namespace tmprl::learning {

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
}

void AtomicFile::commit() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  std::filesystem::rename(tmp_, path_);
}

void writeAtomically(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tmprl::learning
