#pragma once
// LZF, the compression inside PCD's binary_compressed data (the format of Marc Lehmann's
// liblzf): a stream of literal runs (control byte < 32: that many plus one bytes follow) and
// back references (3 high bits: length - 2, with 7 meaning "plus the next byte"; 13 bits of
// offset - 1).
#include <cstddef>
#include <string>

namespace bathbench {

/// Deterministic: the same input gives the same bytes.
std::string lzf_compress(const char* data, std::size_t size);

/// Decompresses into out[0, out_size); false when the stream is corrupt or does not produce
/// exactly out_size bytes.
bool lzf_decompress(const char* data, std::size_t size, char* out, std::size_t out_size);

/// The most bytes any valid stream of `compressed` bytes can expand to (a 3-byte reference
/// yields at most 264 bytes: 88 per byte), to reject absurd headers before allocating.
inline std::size_t lzf_max_expansion(std::size_t compressed) {
  return compressed * 88 + 32;
}

}  // namespace bathbench
