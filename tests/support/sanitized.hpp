// CLIMBCOVER_SANITIZED is defined in an AddressSanitizer build (GCC or
// clang): slow real-model tests take their cheap form there.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define CLIMBCOVER_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CLIMBCOVER_SANITIZED 1
#endif
#endif
