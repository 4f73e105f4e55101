#pragma once
// Which build of tmprl this is: its version and the git revision it was built from ("unknown"
// outside a git checkout; "-dirty" when the tree had uncommitted changes). Results record both
// (summary.json, timing.json), and `tmprl --version` prints them.

namespace tmprl {

const char* version();      ///< e.g. "0.1.0"
const char* gitRevision();  ///< e.g. "9d33194ab12c", or "unknown"

}  // namespace tmprl
