// Fnv1a: FNV's published 64-bit FNV-1a vectors with FNV's basis, the project's basis, the
// word step, and that the whole hash runs at compile time.
#include <gtest/gtest.h>

#include <array>

#include "geometry/fnv1a.hpp"

using namespace certimesh;

// FNV-1a test vectors (Fowler, Noll, Vo): "", "a", "foobar" with the standard basis.
static_assert(Fnv1a(Fnv1a::kFnvBasis).value() == 0xcbf29ce484222325ull);
static_assert(Fnv1a(Fnv1a::kFnvBasis).bytes("a").value() == 0xaf63dc4c8601ec8cull);
static_assert(Fnv1a(Fnv1a::kFnvBasis).bytes("foobar").value() == 0x85944171f73967e8ull);

TEST(Fnv1a, ProjectBasisAndHex) {
  EXPECT_EQ(Fnv1a().bytes("a").hex(), "44bd8ad473cd9906");
  EXPECT_EQ(Fnv1a().hex(), "14650fb0739d0383");  // the basis itself, as 16 digits
  EXPECT_EQ(Fnv1a::hex16(0xab), "00000000000000ab");
}

TEST(Fnv1a, WordStepIsOneStepPerValue) {
  // The stencil table feeds whole values: 1 << 40 is one step, not five bytes.
  EXPECT_EQ(Fnv1a().word(0).word(3).word(uint64_t(1) << 40).value(), 0xa9495e4f3a9535aaull);
  // A byte through bytes() is the word of its unsigned value (so int8_t -1 is 255).
  const std::array<int8_t, 2> k{-1, 7};
  EXPECT_EQ(Fnv1a().bytes(k).value(), Fnv1a().word(255).word(7).value());
  EXPECT_EQ(Fnv1a().bytes(std::string_view("\xff\x07", 2)).value(), Fnv1a().bytes(k).value());
}
