// parallel/codec.hpp: every encodable kind of result comes back as it went, a type with
// its own encode/decode overloads is found by argument-dependent lookup, and damaged
// bytes (short, or with a count larger than what follows) throw instead of reading on.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "parallel/codec.hpp"

namespace certimesh::test_codec {

struct Pod {
  double x;
  int32_t k;
  bool flag;
  friend bool operator==(const Pod&, const Pod&) = default;
};

// Not trivially copyable: written field by field.
struct Named {
  std::string name;
  std::vector<Pod> values;
  friend bool operator==(const Named&, const Named&) = default;
};
void encode(parallel::ByteWriter& w, const Named& n) {
  parallel::encode(w, n.name);
  parallel::encode(w, n.values);
}
void decode(parallel::ByteReader& r, Named& n) {
  parallel::decode(r, n.name);
  parallel::decode(r, n.values);
}

template <class T>
T round_trip(const T& v) {
  std::vector<char> bytes;
  parallel::ByteWriter w(bytes);
  using parallel::encode;
  encode(w, v);
  parallel::ByteReader r(bytes.data(), bytes.size());
  T out{};
  using parallel::decode;
  decode(r, out);
  EXPECT_TRUE(r.at_end());
  return out;
}

TEST(ParallelCodec, TriviallyCopyableValuesKeepTheirBits) {
  EXPECT_EQ(round_trip(int64_t(-5)), -5);
  const double tiny = 4.9406564584124654e-324;  // a subnormal: bits, not a decimal
  EXPECT_EQ(round_trip(tiny), tiny);
  EXPECT_EQ(round_trip(Pod{0.1, -7, true}), (Pod{0.1, -7, true}));
  EXPECT_EQ(round_trip(std::array<double, 3>{1, 2, 3}), (std::array<double, 3>{1, 2, 3}));
}

TEST(ParallelCodec, StringsVectorsAndNestedContainers) {
  EXPECT_EQ(round_trip(std::string()), "");
  EXPECT_EQ(round_trip(std::string("dihedral at edge (0,2)\n")), "dihedral at edge (0,2)\n");
  const std::vector<std::vector<int>> nested{{}, {1}, {2, 3, 4}};
  EXPECT_EQ(round_trip(nested), nested);
  const std::array<std::string, 2> strings{"a", "bc"};
  EXPECT_EQ(round_trip(strings), strings);
}

TEST(ParallelCodec, OwnOverloadsAreFoundByArgumentDependentLookup) {
  const Named n{"row 5", {{1.5, 2, false}, {-0.0, 3, true}}};
  EXPECT_EQ(round_trip(n), n);
  const std::vector<Named> several{n, {"", {}}, n};
  EXPECT_EQ(round_trip(several), several);
}

TEST(ParallelCodec, Variants) {
  using Item = std::variant<Pod, Named, std::string>;
  const std::vector<Item> items{Pod{1, 2, true}, Named{"x", {{3, 4, false}}}, std::string("s"), Pod{-1, 0, false}};
  EXPECT_EQ(round_trip(items), items);
  std::vector<char> bytes;
  parallel::ByteWriter w(bytes);
  parallel::encode(w, uint32_t(7));  // no alternative 7
  parallel::ByteReader r(bytes.data(), bytes.size());
  Item v;
  EXPECT_THROW(parallel::decode(r, v), std::runtime_error);
}

TEST(ParallelCodec, Optionals) {
  EXPECT_EQ(round_trip(std::optional<Named>()), std::optional<Named>());
  const std::optional<Named> some = Named{"flat", {{0.5, 1, true}}};
  EXPECT_EQ(round_trip(some), some);
  // A present value replaces whatever the target held; an absent one clears it.
  std::vector<char> bytes;
  parallel::ByteWriter w(bytes);
  parallel::encode(w, std::optional<Named>());
  parallel::ByteReader r(bytes.data(), bytes.size());
  std::optional<Named> target = Named{"old", {}};
  parallel::decode(r, target);
  EXPECT_FALSE(target.has_value());
}

TEST(ParallelCodec, DamagedBytesThrow) {
  std::vector<char> bytes;
  parallel::ByteWriter w(bytes);
  parallel::encode(w, std::vector<double>{1, 2, 3});
  {
    parallel::ByteReader r(bytes.data(), bytes.size() - 1);  // one byte short
    std::vector<double> v;
    EXPECT_THROW(parallel::decode(r, v), std::runtime_error);
  }
  {
    std::vector<char> huge = bytes;
    const uint64_t count = uint64_t(1) << 60;  // a count no allocation could hold
    std::memcpy(huge.data(), &count, sizeof count);
    parallel::ByteReader r(huge.data(), huge.size());
    std::vector<double> v;
    EXPECT_THROW(parallel::decode(r, v), std::runtime_error);
    std::string s;
    parallel::ByteReader rs(huge.data(), huge.size());
    EXPECT_THROW(parallel::decode(rs, s), std::runtime_error);
  }
}

}  // namespace certimesh::test_codec
