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

/// What a stream would decompress to, found by walking it without writing anything: lets a
/// reader check a header's declared size before it allocates. False when the stream is corrupt.
bool lzf_decoded_size(const char* data, std::size_t size, std::size_t* decoded);

/// The most bytes any valid stream of `compressed` bytes expands to. A stream starts with a
/// literal (a reference needs output behind it); after that a 3-byte reference yields at most
/// 264 bytes and a 2-byte one 8, so the best stream is a 1-byte literal, then 3-byte
/// references, the remainder spent on a longer first literal or a short reference.
inline std::size_t lzf_max_expansion(std::size_t compressed) {
  if (compressed < 2) return 0;
  constexpr std::size_t kRemainder[3] = {1, 2, 9};
  return 264 * ((compressed - 2) / 3) + kRemainder[(compressed - 2) % 3];
}

}  // namespace bathbench
