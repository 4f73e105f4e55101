#pragma once
// The "our bug" tier of errors (docs/architecture.md). Bad input is a LoadError at the boundary,
// an expected outcome is a status value, and a broken promise of our own code is a failed
// TMPRL_CHECK: it throws InternalError naming the file, the line and the condition, in every
// build type (these checks stay on in Release). The program reports it with exit code 1.
//
//   TMPRL_CHECK(open.size() == doors, "a DoorSet of " + std::to_string(open.size()) + " doors");
//
// The message is only built when the check fails.

#include <stdexcept>
#include <string>

namespace tmprl {

/// A bug in tmprl itself (or a caller breaking a documented precondition), never bad input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws InternalError: "internal error at FILE:LINE: CONDITION failed: MESSAGE".
[[noreturn]] void failCheck(const char* file, int line, const char* condition, const std::string& message);

}  // namespace tmprl

#define TMPRL_CHECK(condition, message)                                              \
  do {                                                                               \
    if (!(condition)) ::tmprl::failCheck(__FILE__, __LINE__, #condition, (message)); \
  } while (false)
