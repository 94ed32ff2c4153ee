// LZF against itself: every kind of input survives a round trip; corrupt streams are refused.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace bathbench
