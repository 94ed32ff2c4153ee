// The readers allocate no more than the file can hold: a header that lies about its size is an
// error before the big allocation. Its own executable, because it replaces the global operator
// new to record the largest single request made while a file is read.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <random>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"
#include "datasets/io/lzf.hpp"
#include "tests/io/test_support.hpp"

namespace {

std::atomic<std::size_t> g_largest{0};

void* counted_alloc(std::size_t size) {
  std::size_t seen = g_largest.load(std::memory_order_relaxed);
  while (size > seen && !g_largest.compare_exchange_weak(seen, size)) {
  }
  return std::malloc(size == 0 ? 1 : size);
}

}  // namespace

// Every non-aligned form, so that new and delete stay a matched pair under AddressSanitizer.
void* operator new(std::size_t size) {
  if (void* p = counted_alloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_alloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_alloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace bathbench {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  std::string error;        ///< "" when the file was read
  std::size_t largest = 0;  ///< the largest single allocation while reading [bytes]
  std::size_t points = 0;
};

Outcome read_counting(const std::string& path) {
  Outcome o;
  g_largest = 0;
  try {
    o.points = read_cloud(path).size();
  } catch (const std::runtime_error& e) {
    o.error = e.what();
  }
  o.largest = g_largest;
  return o;
}

/// A binary_compressed PCD of `points` xyz points whose data is the LZF stream `packed` that
/// the 8-byte size header says expands to `declared` bytes.
std::string compressed_pcd(uint64_t points, const std::string& packed, uint32_t declared) {
  std::string s = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                  std::to_string(points) + "\nHEIGHT 1\nPOINTS " + std::to_string(points) +
                  "\nDATA binary_compressed\n";
  const auto compressed = static_cast<uint32_t>(packed.size());
  s.append(reinterpret_cast<const char*>(&compressed), 4);
  s.append(reinterpret_cast<const char*>(&declared), 4);
  return s + packed;
}

TEST(ReadBounds, CompressedPcdThatLiesAboutItsSize) {
  const fs::path dir = test::scratch_dir();
  // ~1 MB of incompressible data: an honest stream of 87,381 points.
  std::mt19937_64 rng(5);
  std::string raw(87381 * 12, '\0');
  for (char& c : raw) c = static_cast<char>(rng());
  const std::string packed = lzf_compress(raw.data(), raw.size());
  // The lie: 80 bytes out per byte in (within LZF's 88, so only the stream itself can tell).
  const uint64_t claimed_points = packed.size() * 80 / 12;
  const std::string path = (dir / "liar.pcd").string();
  write_file_atomically(
      path, compressed_pcd(claimed_points, packed, static_cast<uint32_t>(claimed_points * 12)));

  const Outcome o = read_counting(path);
  EXPECT_EQ(o.error.rfind(path + ": ", 0), 0u) << o.error;
  EXPECT_NE(o.error.find("expands to " + std::to_string(raw.size()) + " bytes"), std::string::npos)
      << o.error;
  const std::size_t file_size = fs::file_size(path);
  EXPECT_LE(o.largest, 2 * file_size) << "claimed " << claimed_points * 12 << " bytes";
}

TEST(ReadBounds, HonestCompressedPcdOfTheSameClaimIsRead) {
  // The counter's control: a stream that really expands ~88 times allocates what it holds.
  const fs::path dir = test::scratch_dir();
  const uint64_t points = 3000000;  // 36 MB of zeros, ~0.4 MB compressed
  const std::string raw(points * 12, '\0');
  const std::string packed = lzf_compress(raw.data(), raw.size());
  const std::string path = (dir / "zeros.pcd").string();
  write_file_atomically(path, compressed_pcd(points, packed, static_cast<uint32_t>(raw.size())));
  ASSERT_LT(fs::file_size(path), raw.size() / 50);

  const Outcome o = read_counting(path);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.points, points);
  EXPECT_GE(o.largest, raw.size());
}

TEST(ReadBounds, BinaryAndAsciiClaimsAreBoundedByTheFile) {
  const fs::path dir = test::scratch_dir();
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  const std::pair<std::string, std::string> cases[] = {
      {"binary.pcd",
       head + "WIDTH 5000000\nPOINTS 5000000\nDATA binary\n" + std::string(1 << 20, '\0')},
      {"ascii.pcd",
       head + "WIDTH 5000000\nPOINTS 5000000\nDATA ascii\n" + std::string(1 << 20, '1')},
      {"binary.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 5000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n" +
           std::string(1 << 20, '\0')},
  };
  for (const auto& [name, bytes] : cases) {
    const std::string path = (dir / name).string();
    write_file_atomically(path, bytes);
    const Outcome o = read_counting(path);
    EXPECT_NE(o.error.find("truncated"), std::string::npos) << name << ": " << o.error;
    EXPECT_LE(o.largest, 2 * bytes.size()) << name;
  }
}

TEST(ReadBounds, PlyElementWithoutPropertiesIsNotLoopedOver) {
  // 10^18 items of nothing before the vertices: no size check can bound them, so they must
  // cost nothing. Before, an optimizing build happened to drop the empty loop; at -O0 it ran
  // for ever.
  const fs::path dir = test::scratch_dir();
  const std::string path = (dir / "empty_element.ply").string();
  write_file_atomically(path,
                        "ply\nformat ascii 1.0\nelement nothing 1000000000000000000\n"
                        "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                        "end_header\n1 2 3\n4 5 6\n");
  const PointTable t = read_cloud(path);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.xyz[1], Eigen::Vector3f(4, 5, 6));
}

TEST(ReadBounds, FifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path dir = test::scratch_dir();
  const std::string path = (dir / "frame.pcd").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const Outcome o = read_counting(path);  // opening it blocking would hang here
  EXPECT_EQ(o.error, path + ": not a regular file");
}

}  // namespace
}  // namespace bathbench
