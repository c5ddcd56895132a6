// Test support: the sanitized scale. A test that repeats the same work on more data (whole
// tables, many rows or seeds, a million random boxes) runs at full scale in the Release build
// and on less data in the sanitized build (CERTIMESH_SANITIZE), where the same work costs
// 3-10x its Release CPU. Every check still runs on what is computed; only the amount of data
// shrinks, so the sanitizers see the same code paths. Each use says what the sanitized run
// still covers. The switch is the compiler's own (-fsanitize=address defines
// __SANITIZE_ADDRESS__ in GCC; clang has __has_feature(address_sanitizer)): no build flag can
// drift from it, and the objects that do not use it are not rebuilt.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define CERTIMESH_SANITIZED_SCALE 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CERTIMESH_SANITIZED_SCALE 1
#endif
#endif

namespace certimesh::test_support {

#ifdef CERTIMESH_SANITIZED_SCALE
inline constexpr bool kSanitizedScale = true;
#else
inline constexpr bool kSanitizedScale = false;
#endif

// `full` in the Release build, `sanitized` in the sanitized one.
template <class T>
constexpr T full_or_sanitized(T full, T sanitized) {
  return kSanitizedScale ? sanitized : full;
}

}  // namespace certimesh::test_support
