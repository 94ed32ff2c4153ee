#include "datasets/io/lzf.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace bathbench {
namespace {

constexpr std::size_t kMaxLiteral = 32;         // control bytes 0..31
constexpr std::size_t kMaxOffset = 1u << 13;    // 13 bits of offset - 1
constexpr std::size_t kMaxMatch = 7 + 255 + 2;  // length field 7 + extra byte, plus 2
constexpr int kHashBits = 16;

uint32_t hash3(const unsigned char* p) {
  const uint32_t v = (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}

void flush_literals(const unsigned char* begin, std::size_t count, std::string& out) {
  while (count > 0) {
    const std::size_t run = count < kMaxLiteral ? count : kMaxLiteral;
    out.push_back(static_cast<char>(run - 1));
    out.append(reinterpret_cast<const char*>(begin), run);
    begin += run;
    count -= run;
  }
}

}  // namespace

std::string lzf_compress(const char* data, std::size_t size) {
  const auto* in = reinterpret_cast<const unsigned char*>(data);
  std::string out;
  out.reserve(size / 2 + 64);
  // Positions + 1 (0 = empty), so the table starts all zero and the output is deterministic.
  std::vector<uint32_t> table(std::size_t{1} << kHashBits, 0);
  std::size_t literal_start = 0;
  std::size_t i = 0;
  while (i + 2 < size) {
    const uint32_t h = hash3(in + i);
    const std::size_t ref = table[h];
    table[h] = static_cast<uint32_t>(i + 1);
    if (ref != 0 && i - (ref - 1) <= kMaxOffset && std::memcmp(in + ref - 1, in + i, 3) == 0) {
      const std::size_t from = ref - 1;
      std::size_t len = 3;
      const std::size_t limit = size - i < kMaxMatch ? size - i : kMaxMatch;
      while (len < limit && in[from + len] == in[i + len]) ++len;
      flush_literals(in + literal_start, i - literal_start, out);
      const std::size_t offset = i - from - 1;
      const std::size_t code = len - 2;
      if (code < 7) {
        out.push_back(static_cast<char>((code << 5) | (offset >> 8)));
      } else {
        out.push_back(static_cast<char>((7u << 5) | (offset >> 8)));
        out.push_back(static_cast<char>(code - 7));
      }
      out.push_back(static_cast<char>(offset & 0xff));
      // Index the positions inside the match too: long runs of equal bytes compress well.
      for (std::size_t k = i + 1; k < i + len && k + 2 < size; ++k) {
        table[hash3(in + k)] = static_cast<uint32_t>(k + 1);
      }
      i += len;
      literal_start = i;
    } else {
      ++i;
    }
  }
  flush_literals(in + literal_start, size - literal_start, out);
  return out;
}

namespace {

/// Decodes into out[0, out_size), or only counts when out is null; the bytes produced, or
/// kCorrupt. A reference may reach back only over what was already produced.
constexpr std::size_t kCorrupt = static_cast<std::size_t>(-1);

std::size_t decode(const char* data, std::size_t size, char* out, std::size_t out_size) {
  const auto* ip = reinterpret_cast<const unsigned char*>(data);
  const auto* const in_end = ip + size;
  auto* const op = reinterpret_cast<unsigned char*>(out);
  std::size_t produced = 0;
  while (ip < in_end) {
    const std::size_t ctrl = *ip++;
    if (ctrl < kMaxLiteral) {
      const std::size_t run = ctrl + 1;
      if (static_cast<std::size_t>(in_end - ip) < run) return kCorrupt;
      if (op != nullptr) {
        if (out_size - produced < run) return kCorrupt;
        std::memcpy(op + produced, ip, run);
      }
      produced += run;
      ip += run;
    } else {
      std::size_t len = ctrl >> 5;
      if (ip >= in_end) return kCorrupt;
      if (len == 7) {
        len += *ip++;
        if (ip >= in_end) return kCorrupt;
      }
      const std::size_t offset = ((ctrl & 0x1f) << 8) + *ip++ + 1;
      len += 2;
      if (produced < offset) return kCorrupt;
      if (op != nullptr) {
        if (out_size - produced < len) return kCorrupt;
        for (std::size_t k = 0; k < len; ++k) {  // may overlap: byte by byte
          op[produced + k] = op[produced + k - offset];
        }
      }
      produced += len;
    }
  }
  return produced;
}

}  // namespace

bool lzf_decompress(const char* data, std::size_t size, char* out, std::size_t out_size) {
  return decode(data, size, out, out_size) == out_size;
}

bool lzf_decoded_size(const char* data, std::size_t size, std::size_t* decoded) {
  *decoded = decode(data, size, nullptr, 0);
  return *decoded != kCorrupt;
}

}  // namespace bathbench
