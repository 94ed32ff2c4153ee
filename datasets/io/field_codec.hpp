#pragma once
// Internal to bathbench_io: what the PCD and PLY readers share: locale-independent number
// parsing, scalar loads from raw bytes, and the mapping of file fields onto PointTable columns.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/io/point_table.hpp"

namespace bathbench::io_detail {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the binary codecs assume a little-endian host");

[[noreturn]] void fail(const std::string& path, const std::string& what);

/// s quoted for an error message when it is a short header word or number ([A-Za-z0-9_.+-],
/// at most 16 characters); otherwise only its length, so file content is never echoed.
std::string quoted(std::string_view s);

std::vector<std::string_view> split_ws(std::string_view line);
bool parse_u64(std::string_view s, uint64_t* out);
bool parse_double(std::string_view s, double* out);  ///< accepts nan, inf and a leading '+'
/// a * b, false on overflow.
inline bool mul_u64(uint64_t a, uint64_t b, uint64_t* out) {
  return !__builtin_mul_overflow(a, b, out);
}

enum class ScalarKind : uint8_t { kSigned, kUnsigned, kFloat };
struct ScalarType {
  ScalarKind kind = ScalarKind::kFloat;
  uint8_t size = 4;  ///< bytes: 1, 2, 4 or 8 (floats 4 or 8)
};

template <typename T>
T load_as(const char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

/// The value at p as a double (swap: the file is big-endian).
double load_scalar(const char* p, ScalarType t, bool swap = false);

/// The PointTable column a file field fills (DESIGN.md, recorded-sequence format).
enum class Column : uint8_t { kNone, kX, kY, kZ, kLabel, kFace, kU, kV };
Column column_for(std::string_view field_name);

/// Fills a PointTable column by column from values decoded as doubles.
class TableBuilder {
 public:
  /// Throws unless the columns include x, y and z.
  TableBuilder(const std::string& path, const std::vector<Column>& columns);
  /// Allocates the points, all NaN (call after checking the file holds them).
  void resize(std::size_t points);
  void set(Column c, std::size_t i, double value) {
    switch (c) {
      case Column::kX:
        table_.xyz[i].x() = static_cast<float>(value);
        break;
      case Column::kY:
        table_.xyz[i].y() = static_cast<float>(value);
        break;
      case Column::kZ:
        table_.xyz[i].z() = static_cast<float>(value);
        break;
      case Column::kLabel:
        table_.label[i] = to_int32(value, "label", i);
        break;
      case Column::kFace:
        table_.face[i] = to_int32(value, "face", i);
        break;
      case Column::kU:
        table_.u[i] = static_cast<float>(value);
        break;
      case Column::kV:
        table_.v[i] = static_cast<float>(value);
        break;
      case Column::kNone:
        break;
    }
  }
  /// The table; ground-truth columns the file lacks get label 0, face -1, u = v = 0.
  PointTable finish(uint32_t width, uint32_t height);

 private:
  int32_t to_int32(double value, const char* field, std::size_t i) const;

  std::string path_;
  bool truth_ = false;
  PointTable table_;
};

}  // namespace bathbench::io_detail

namespace bathbench::io_detail {

/// The width and height to write for `cloud` (an unorganized cloud of height <= 1 is written
/// as size x 1); throws std::invalid_argument naming `path` when the ground-truth columns or
/// width * height do not match the number of points.
void shape_for_writing(const std::string& path, const PointTable& cloud, uint32_t* width,
                       uint32_t* height);

/// Shortest text that reads back to the same float ("nan" for NaN).
void append_float(std::string& out, float value);
void append_int(std::string& out, int64_t value);

}  // namespace bathbench::io_detail
