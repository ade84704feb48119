// The source tree, for tests that read committed data or the real models.
// One definition, so that test files sharing a unity translation unit (the
// sanitizer build, tools/test --sanitize) do not each define it.
#pragma once
#include <filesystem>

namespace climbcover::testsupport {
inline const std::filesystem::path kSrc = CLIMBCOVER_SOURCE_DIR;
}  // namespace climbcover::testsupport
