#pragma once
// Typed errors. The CLI turns InputError into a message and exit code 2
// (SPEC §3); anything else escaping a command is an internal failure (exit 1).
#include <stdexcept>
#include <string>

namespace vdt {

// Bad input from the user: a file that cannot be read or parsed, a point set
// that cannot be triangulated, an option value out of range.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  // "FILE:LINE: message", the form compilers use, so editors can jump to it.
  InputError(const std::string& file, long line, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + message) {}
};

// A feature that the command line names but this build does not have yet.
class NotImplementedError : public InputError {
public:
  using InputError::InputError;
};

} // namespace vdt
