// Error types shared by every stage. The CLI maps them to exit codes:
// InputError -> 2 (the user's file or option is wrong), anything else -> 1.
#pragma once
#include <stdexcept>
#include <string>

namespace climbcover {

// Bad input: a file that cannot be read or parsed, an option out of range.
// The message must be one line that names the file (or option) and says what
// is wrong, because the CLI prints it as is.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  InputError(const std::string& source, const std::string& problem)
      : std::runtime_error(source + ": " + problem) {}
};

}  // namespace climbcover
