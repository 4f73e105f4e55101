#pragma once
// This program run again as a child process, for work whose memory should end with it: a
// replay's video encoder, or the perspective renderer, which brings LLVM along (docs/
// performance.md, "Memory"). The child's standard output goes to /dev/null; its errors show.

#include <sys/types.h>

#include <string>
#include <vector>

namespace tmprl::cli {

/// Starts `tmprl ARGS...` (this very executable); returns its pid. Throws ExitError.
pid_t startSelf(const std::vector<std::string>& args);
/// Waits for a child of startSelf; true when it exited 0.
bool exitedWell(pid_t pid);

}  // namespace tmprl::cli
