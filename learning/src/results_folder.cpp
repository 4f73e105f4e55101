#include "tmprl/learning/results_folder.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "files.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

namespace {

constexpr const char* kManifest = ".tmprl-files";   // the entries of the folder that tmprl wrote
constexpr const char* kStaging = ".tmprl-staging";  // where a replacing run writes first
constexpr std::size_t kMaxDifferencesShown = 12;

// path -> scalar text for every leaf of a YAML document, in document order.
void flatten(const YAML::Node& n, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      flatten(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) flatten(n[i], path + "[" + std::to_string(i) + "]", out);
    if (n.size() == 0) out.emplace_back(path, "[]");
  } else {
    out.emplace_back(path, n.IsNull() ? "null" : n.Scalar());
  }
}

std::vector<std::pair<std::string, std::string>> leaves(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  flatten(YAML::Load(text), "", out);
  return out;
}

std::vector<std::string> lineDifferences(const std::string& before, const std::string& after) {
  auto lines = [](const std::string& t) {
    std::vector<std::string> v;
    std::istringstream in(t);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  };
  const auto a = lines(before), b = lines(after);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "", y = i < b.size() ? b[i] : "";
    if (x != y)
      out.push_back("line " + std::to_string(i + 1) + ": '" + x + "' in the folder, '" + y + "' now");
  }
  return out;
}

std::vector<std::string> entriesOf(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name != kManifest && name != kStaging) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> readManifest(const fs::path& dir) {
  std::vector<std::string> out;
  std::ifstream in(dir / kManifest);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.find('/') == std::string::npos && line != "." && line != "..")
      out.push_back(line);
  return out;
}

std::string refusal(const fs::path& dir, const std::string& before, const std::string& after, Existing mode,
                    Resumable resumable) {
  std::ostringstream m;
  if (before == after) {
    m << dir.string() << " already holds the results of this run; ";
    if (resumable == Resumable::Yes) m << "rerun with --resume to finish them, or ";
    m << "rerun with --force to replace them (your own files in it are kept), or choose another --out";
    return m.str();
  }
  m << dir.string() << " already holds the results of a different run"
    << (mode == Existing::Resume ? ", so --resume cannot go on with it" : "") << "; the configs differ in:";
  const auto diff = configDifferences(before, after);
  for (std::size_t i = 0; i < diff.size() && i < kMaxDifferencesShown; ++i) m << "\n  " << diff[i];
  if (diff.size() > kMaxDifferencesShown)
    m << "\n  ... and " << diff.size() - kMaxDifferencesShown << " more";
  m << "\nrerun with --force to replace them (your own files in it are kept), or choose another --out";
  return m.str();
}

}  // namespace

std::vector<std::string> configDifferences(const std::string& before, const std::string& after) {
  std::vector<std::pair<std::string, std::string>> a, b;
  try {
    a = leaves(before);
    b = leaves(after);
  } catch (const YAML::Exception&) {
    return lineDifferences(before, after);
  }
  const std::map<std::string, std::string> am(a.begin(), a.end()), bm(b.begin(), b.end());
  std::vector<std::string> out;
  for (const auto& [path, value] : a) {
    const auto it = bm.find(path);
    if (it == bm.end())
      out.push_back(path + ": " + value + " in the folder, absent now");
    else if (it->second != value)
      out.push_back(path + ": " + value + " in the folder, " + it->second + " now");
  }
  for (const auto& [path, value] : b)
    if (!am.count(path)) out.push_back(path + ": absent in the folder, " + value + " now");
  if (out.empty() && before != after) out.push_back("comments or layout only");
  return out;
}

ResultsFolder::ResultsFolder(fs::path dir, std::string record_file, std::string record_text, Existing mode,
                             Resumable resumable)
    : dir_(std::move(dir)), write_to_(dir_), mode_(mode) {
  const fs::path record = dir_ / record_file;
  held_ = fs::exists(record);
  if (held_) {
    const std::string old = readFile(record);
    if (mode == Existing::Refuse || (mode == Existing::Resume && old != record_text))
      throw ResultsExist(refusal(dir_, old, record_text, mode, resumable));
  }
  before_ = entriesOf(dir_);
  if (mode == Existing::Replace && held_) {
    write_to_ = dir_ / kStaging;
    fs::remove_all(write_to_);  // what an earlier, interrupted --force left
    fs::create_directories(write_to_);
  }
}

ResultsFolder::~ResultsFolder() {
  if (committed_ || write_to_ != dir_) return;  // a failed replacement leaves the old manifest as it was
  try {
    writeManifest();
  } catch (...) {
    // the results themselves are what matters; a missing manifest only narrows what --force removes
  }
}

void ResultsFolder::writeManifest() {
  std::set<std::string> ours;
  for (const auto& e : readManifest(dir_)) ours.insert(e);
  const std::vector<std::string> now = entriesOf(dir_);
  for (const auto& e : now)
    if (!std::binary_search(before_.begin(), before_.end(), e)) ours.insert(e);
  std::string text;
  for (const auto& e : ours)
    if (fs::exists(dir_ / e)) text += e + "\n";
  writeAtomically(dir_ / kManifest, text);
}

void ResultsFolder::commit() {
  committed_ = true;
  if (write_to_ == dir_) {
    writeManifest();
    return;
  }
  // The new results are complete in the staging folder: only now are the old ones touched.
  const std::vector<std::string> fresh = entriesOf(write_to_);
  for (const auto& e : readManifest(dir_))
    if (!std::binary_search(fresh.begin(), fresh.end(), e)) fs::remove_all(dir_ / e);
  std::string text;
  for (const auto& e : fresh) {
    fs::remove_all(dir_ / e);
    fs::rename(write_to_ / e, dir_ / e);
    text += e + "\n";
  }
  fs::remove_all(write_to_);
  writeAtomically(dir_ / kManifest, text);
}

}  // namespace tmprl::learning
