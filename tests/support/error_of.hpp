// Test helper: the message of the InputError that `f` throws, or "" when it
// throws none, so a test can check that a refusal names its file or option.
#pragma once
#include <functional>
#include <string>

#include "climbcover/core/error.hpp"

namespace climbcover::test {

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace climbcover::test
