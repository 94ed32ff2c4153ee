// LZF against itself: every kind of input survives a round trip; corrupt streams are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "datasets/io/lzf.hpp"

namespace bathbench {
namespace {

void expect_round_trip(const std::string& in) {
  const std::string packed = lzf_compress(in.data(), in.size());
  std::string out(in.size(), '\0');
  ASSERT_TRUE(lzf_decompress(packed.data(), packed.size(), out.data(), out.size()));
  EXPECT_EQ(out, in);
  EXPECT_LE(in.size(), lzf_max_expansion(packed.size()));
}

TEST(Lzf, RoundTrips) {
  std::mt19937_64 rng(7);
  expect_round_trip("");
  expect_round_trip("a");
  expect_round_trip("ab");
  expect_round_trip(std::string(100000, '\0'));  // long runs: references of maximal length
  std::string random(70000, '\0');
  for (char& c : random) c = static_cast<char>(rng());
  expect_round_trip(random);  // incompressible: literal runs only
  std::string mixed;
  for (int i = 0; i < 20000; ++i) mixed += (rng() % 3 == 0) ? "back" : std::to_string(rng() % 50);
  expect_round_trip(mixed);  // references at every distance up to the 8 kB window
}

TEST(Lzf, CompressesRepetition) {
  const std::string in(50000, 'x');
  EXPECT_LT(lzf_compress(in.data(), in.size()).size(), 1000u);
}

TEST(Lzf, RefusesCorruptStreams) {
  std::string out(16, '\0');
  const std::string ref_before_start("\xe0\x05\x01", 3);
  EXPECT_FALSE(lzf_decompress(ref_before_start.data(), 3, out.data(), out.size()));
  const std::string literal_past_end(
      "\x0f"
      "abc",
      4);  // promises 16 literals, has 3
  EXPECT_FALSE(lzf_decompress(literal_past_end.data(), 4, out.data(), out.size()));
  const std::string in(64, 'q');
  const std::string packed = lzf_compress(in.data(), in.size());
  std::string big(64, '\0');
  EXPECT_FALSE(lzf_decompress(packed.data(), packed.size() - 1, big.data(), big.size()));
  std::string small(63, '\0');  // output longer than promised
  EXPECT_FALSE(lzf_decompress(packed.data(), packed.size(), small.data(), small.size()));
}

/// The stream lzf_max_expansion describes: a literal, then 3-byte references of 264 bytes,
/// the 0-2 bytes left over spent on a longer literal or a 2-byte reference of 8.
std::string longest_stream(std::size_t size) {
  const std::size_t rest = (size - 2) % 3;
  std::string s;
  s.push_back(static_cast<char>(rest == 1 ? 1 : 0));  // literal of 1 or 2 bytes
  s.append(rest == 1 ? 2 : 1, 'b');
  for (std::size_t k = 0; k < (size - 2) / 3; ++k) s += std::string("\xe0\xff\x00", 3);
  if (rest == 2) s += std::string("\xc0\x00", 2);  // length 6 + 2, offset 1
  return s;
}

TEST(Lzf, MaxExpansionIsReachedByTheLongestStream) {
  EXPECT_EQ(lzf_max_expansion(0), 0u);
  EXPECT_EQ(lzf_max_expansion(1), 0u);
  for (std::size_t size = 2; size < 400; ++size) {
    const std::string s = longest_stream(size);
    ASSERT_EQ(s.size(), size);
    std::size_t decoded = 0;
    ASSERT_TRUE(lzf_decoded_size(s.data(), s.size(), &decoded)) << size;
    EXPECT_EQ(decoded, lzf_max_expansion(size)) << size;
    std::string out(decoded, '\0');
    EXPECT_TRUE(lzf_decompress(s.data(), s.size(), out.data(), out.size())) << size;
    EXPECT_EQ(out, std::string(decoded, 'b'));
  }
  EXPECT_EQ(lzf_max_expansion(1000000), 87999657u);  // the 88 bytes per byte of long references
}

TEST(Lzf, NoStreamOfUpToThreeBytesExceedsTheBound) {
  // Every stream of 0-3 bytes (2^24 + 2^16 + 2^8 + 1 of them), decoded by counting.
  for (std::size_t size = 0; size <= 3; ++size) {
    std::size_t longest = 0;
    for (uint32_t bits = 0; bits < (1u << (8 * size)); ++bits) {
      char s[3];
      for (std::size_t k = 0; k < size; ++k) s[k] = static_cast<char>(bits >> (8 * k));
      std::size_t decoded = 0;
      if (lzf_decoded_size(s, size, &decoded)) longest = std::max(longest, decoded);
    }
    EXPECT_EQ(longest, lzf_max_expansion(size)) << size;
  }
}

TEST(Lzf, DecodedSizeAgreesWithDecompress) {
  std::mt19937_64 rng(11);
  std::string mixed;
  for (int i = 0; i < 5000; ++i) mixed += (rng() % 4 == 0) ? "seat" : std::to_string(rng() % 9);
  const std::string packed = lzf_compress(mixed.data(), mixed.size());
  std::size_t decoded = 0;
  ASSERT_TRUE(lzf_decoded_size(packed.data(), packed.size(), &decoded));
  EXPECT_EQ(decoded, mixed.size());
  // Cut anywhere, a stream is either corrupt or shorter, never longer.
  for (std::size_t cut = 0; cut < packed.size(); cut += 7) {
    if (lzf_decoded_size(packed.data(), cut, &decoded)) {
      EXPECT_LT(decoded, mixed.size());
    }
  }
  const std::string ref_before_start("\xe0\x05\x01", 3);
  EXPECT_FALSE(lzf_decoded_size(ref_before_start.data(), 3, &decoded));
}

}  // namespace
}  // namespace bathbench
