#include "tmprl/sim/diagnostics.hpp"

#include <sstream>

namespace tmprl::sim {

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

}  // namespace tmprl::sim
