#include "tmprl/world/diagnostics.hpp"

#include <fstream>
#include <sstream>

namespace tmprl::world {

std::string Diagnostic::format() const {
  std::ostringstream out;
  out << (where.file.empty() ? "<input>" : where.file) << ':' << where.line << ':' << where.column
      << ": error: " << message;
  if (!path.empty()) out << " (" << path << ')';
  return out.str();
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.format();
  }
  return text;
}
}  // namespace

LoadError::LoadError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::string shortNumber(double v, int significant) {
  std::ostringstream o;
  o.precision(significant);
  o << v;
  return o.str();
}

std::string readInputFile(const std::filesystem::path& file, const std::string& what, std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) return "cannot open " + what + ": no such file";
  if (!fs::is_regular_file(st)) return "cannot open " + what + ": not a regular file";
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) return "cannot open " + what + ": " + ec.message();
  if (size > kMaxInputFileBytes)
    return "cannot open " + what + ": " + std::to_string(size) + " bytes is more than the " +
           std::to_string(kMaxInputFileBytes >> 20) + " MiB an input file may have";
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot open " + what;
  std::stringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return "";
}

}  // namespace tmprl::world
