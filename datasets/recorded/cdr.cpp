#include "datasets/recorded/cdr.hpp"

#include <cstring>
#include <stdexcept>

namespace bathbench {

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size, std::string what)
    : data_(data), size_(size), what_(std::move(what)) {
  // 0x0000 CDR_BE, 0x0001 CDR_LE; the parameter-list and XCDR2 kinds are not plain structs.
  if (size < 4 || data[0] != 0 || data[1] > 1) {
    throw std::runtime_error(what_ + ": not a plain CDR message (encapsulation header)");
  }
  big_ = data[1] == 0;
}

void CdrReader::need(std::size_t n, const char* field) {
  if (n > size_ - at_) {
    throw std::runtime_error(what_ + ": truncated (" + field + " needs " + std::to_string(n) +
                             " bytes at offset " + std::to_string(at_) + " of " +
                             std::to_string(size_) + ")");
  }
}

void CdrReader::align(std::size_t n) {
  const std::size_t body = at_ - 4;
  const std::size_t pad = (n - body % n) % n;
  need(pad, "alignment");
  at_ += pad;
}

std::uint8_t CdrReader::u8() {
  need(1, "uint8");
  return data_[at_++];
}

std::uint32_t CdrReader::u32() {
  align(4);
  need(4, "uint32");
  const std::uint8_t* b = data_ + at_;
  at_ += 4;
  return big_ ? (std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 |
                 b[3])
              : (std::uint32_t(b[3]) << 24 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[1]) << 8 |
                 b[0]);
}

double CdrReader::f64() {
  align(8);
  need(8, "float64");
  std::uint8_t b[8];
  for (int k = 0; k < 8; ++k) b[k] = data_[at_ + (big_ ? 7 - k : k)];
  at_ += 8;
  double v;
  std::memcpy(&v, b, 8);  // IEEE 754 binary64, little-endian byte order after the swap
  return v;
}

std::string CdrReader::string() {
  const std::uint32_t n = u32();
  need(n, "string");
  if (n == 0) return {};
  if (data_[at_ + n - 1] != 0) throw std::runtime_error(what_ + ": a string is not terminated");
  std::string s(reinterpret_cast<const char*>(data_ + at_), n - 1);
  at_ += n;
  return s;
}

std::pair<const std::uint8_t*, std::size_t> CdrReader::bytes() {
  const std::uint32_t n = u32();
  need(n, "sequence<uint8>");
  const std::uint8_t* p = data_ + at_;
  at_ += n;
  return {p, n};
}

std::vector<double> CdrReader::f64_sequence() {
  const std::uint32_t n = u32();
  if (n > (size_ - at_) / 8) need(std::size_t(n) * 8, "sequence<float64>");
  std::vector<double> out(n);
  for (double& v : out) v = f64();
  return out;
}

void CdrReader::f64_array(double* out, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) out[k] = f64();
}

}  // namespace bathbench
