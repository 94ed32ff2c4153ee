#pragma once
// A bounds-checked reader of OMG CDR (XCDR1), the serialization ROS 2 bags store messages in: a
// 4-byte encapsulation header (byte 1: 0 big-endian, 1 little-endian), then each primitive
// aligned to its own size counted from the end of the header, strings as a uint32 length that
// counts the terminating NUL, sequences as a uint32 count then the elements.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bathbench {

class CdrReader {
 public:
  /// Throws std::runtime_error naming `what` (the message) when the header is not plain CDR.
  CdrReader(const std::uint8_t* data, std::size_t size, std::string what);

  std::uint8_t u8();
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64();
  std::string string();
  /// A sequence<uint8>'s elements, in place: a pointer into the buffer and their count.
  std::pair<const std::uint8_t*, std::size_t> bytes();
  std::vector<double> f64_sequence();
  void f64_array(double* out, std::size_t n);

 private:
  void need(std::size_t n, const char* field);
  void align(std::size_t n);
  const std::uint8_t* data_;
  std::size_t size_, at_ = 4;
  bool big_ = false;
  std::string what_;
};

}  // namespace bathbench
