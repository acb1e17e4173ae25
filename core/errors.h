// Error types shared by every wedgebake tool. Each carries the process exit code that
// docs/architecture.md's CLI conventions assign to it, so the CLIs map failures uniformly.
#pragma once

#include <stdexcept>
#include <string>

namespace wedge {

/// Process exit codes (docs/architecture.md, "CLI behaviour").
enum class ExitCode : int {
  ok = 0,
  usage = 1,
  bad_input = 2,
  verification_failed = 3,
  output_error = 4,
  graphics_unavailable = 5,
  internal_error = 6,  ///< a fault of wedgebake itself: any exception no error type names
};

/// Base of all wedgebake errors: a message that names the file and the problem.
class WedgeError : public std::runtime_error {
 public:
  /// Creates an error with its exit code and a complete, user-facing message.
  WedgeError(ExitCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  /// The exit code a CLI should return for this error.
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

/// Wrong flags or arguments (exit 1).
class UsageError : public WedgeError {
 public:
  /// `message` says which argument is wrong and what was expected.
  explicit UsageError(const std::string& message) : WedgeError(ExitCode::usage, message) {}
};

/// An input file that is missing, truncated, corrupt or not understood (exit 2).
class InputError : public WedgeError {
 public:
  /// `message` names the file, the position where known, what was expected and found.
  explicit InputError(const std::string& message) : WedgeError(ExitCode::bad_input, message) {}
};

/// An output that could not be written (exit 4). No partial file is left behind.
class OutputError : public WedgeError {
 public:
  /// `message` names the output file and the reason.
  explicit OutputError(const std::string& message) : WedgeError(ExitCode::output_error, message) {}
};

/// A check that ran and found its subject short of the mark: a table over its error
/// limit, a tampered asset, a missed bench target (exit 3). The run's reports are
/// still written.
class VerificationError : public WedgeError {
 public:
  /// `message` says what was checked, what was required and what was measured.
  explicit VerificationError(const std::string& message)
      : WedgeError(ExitCode::verification_failed, message) {}
};

/// The GPU side could not be set up: no EGL display or GL 4.5 context, no GLFW window,
/// a shader that does not compile or link (exit 5).
class GraphicsError : public WedgeError {
 public:
  /// `message` says which step failed (EGL, GLFW, which shader) and the driver's words.
  explicit GraphicsError(const std::string& message)
      : WedgeError(ExitCode::graphics_unavailable, message) {}
};

}  // namespace wedge
