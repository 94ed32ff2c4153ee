#include "datasets/io/field_codec.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace bathbench::io_detail {

void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

std::string quoted(std::string_view s) {
  // A file may be anything (a path in a sequence folder once named /etc/passwd), so a message
  // shows a token only when it looks like a header word or number: short, [A-Za-z0-9_.+-].
  constexpr std::size_t kShown = 16;
  const bool word = !s.empty() && s.size() <= kShown && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '+' ||
           c == '-';
  });
  if (word) return "'" + std::string(s) + "'";
  return "(" + std::to_string(s.size()) + " bytes, not shown)";
}

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool parse_u64(std::string_view s, uint64_t* out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_double(std::string_view s, double* out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  if (end != s.data() + s.size()) return false;
  if (ec == std::errc::result_out_of_range) {  // 1e400 -> inf, 1e-400 -> 0, as strtod does
    *out = std::strtod(std::string(s).c_str(), nullptr);
    return true;
  }
  return ec == std::errc();
}

double load_scalar(const char* p, ScalarType t, bool swap) {
  switch (t.kind) {
    case ScalarKind::kFloat:
      return t.size == 4 ? static_cast<double>(load_as<float>(p, swap)) : load_as<double>(p, swap);
    case ScalarKind::kSigned:
      switch (t.size) {
        case 1:
          return load_as<int8_t>(p, swap);
        case 2:
          return load_as<int16_t>(p, swap);
        case 4:
          return load_as<int32_t>(p, swap);
        default:
          return static_cast<double>(load_as<int64_t>(p, swap));
      }
    case ScalarKind::kUnsigned:
      switch (t.size) {
        case 1:
          return load_as<uint8_t>(p, swap);
        case 2:
          return load_as<uint16_t>(p, swap);
        case 4:
          return load_as<uint32_t>(p, swap);
        default:
          return static_cast<double>(load_as<uint64_t>(p, swap));
      }
  }
  return 0.0;
}

Column column_for(std::string_view name) {
  if (name == "x") return Column::kX;
  if (name == "y") return Column::kY;
  if (name == "z") return Column::kZ;
  if (name == "label") return Column::kLabel;
  if (name == "face") return Column::kFace;
  if (name == "u") return Column::kU;
  if (name == "v") return Column::kV;
  return Column::kNone;
}

TableBuilder::TableBuilder(const std::string& path, const std::vector<Column>& columns)
    : path_(path) {
  bool xyz[3] = {false, false, false};
  for (const Column c : columns) {
    if (c == Column::kX || c == Column::kY || c == Column::kZ) {
      xyz[static_cast<int>(c) - static_cast<int>(Column::kX)] = true;
    } else if (c != Column::kNone) {
      truth_ = true;
    }
  }
  if (!xyz[0] || !xyz[1] || !xyz[2]) fail(path, "no x, y and z fields");
}

void TableBuilder::resize(std::size_t points) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  table_.xyz.assign(points, Eigen::Vector3f(nan, nan, nan));
  if (truth_) {
    table_.label.assign(points, kLabelNone);
    table_.face.assign(points, -1);
    table_.u.assign(points, 0.0f);
    table_.v.assign(points, 0.0f);
  }
}

int32_t TableBuilder::to_int32(double value, const char* field, std::size_t i) const {
  if (!(value >= -2147483648.0 && value <= 2147483647.0) || value != std::floor(value)) {
    fail(path_, std::string("point ") + std::to_string(i) + ": " + field + " value " +
                    std::to_string(value) + " is not a 32-bit integer");
  }
  return static_cast<int32_t>(value);
}

PointTable TableBuilder::finish(uint32_t width, uint32_t height) {
  table_.width = width;
  table_.height = height;
  return std::move(table_);
}

}  // namespace bathbench::io_detail

namespace bathbench::io_detail {

void shape_for_writing(const std::string& path, const PointTable& cloud, uint32_t* width,
                       uint32_t* height) {
  const std::size_t n = cloud.size();
  if (n > std::numeric_limits<uint32_t>::max()) {
    throw std::invalid_argument(path + ": too many points (" + std::to_string(n) + ")");
  }
  if (cloud.has_ground_truth() || !cloud.face.empty() || !cloud.u.empty() || !cloud.v.empty()) {
    if (cloud.label.size() != n || cloud.face.size() != n || cloud.u.size() != n ||
        cloud.v.size() != n) {
      throw std::invalid_argument(
          path + ": ground-truth columns label/face/u/v (" + std::to_string(cloud.label.size()) +
          "/" + std::to_string(cloud.face.size()) + "/" + std::to_string(cloud.u.size()) + "/" +
          std::to_string(cloud.v.size()) + ") must all have " + std::to_string(n) + " entries");
    }
  }
  if (cloud.height <= 1) {
    *width = static_cast<uint32_t>(n);
    *height = 1;
    return;
  }
  if (uint64_t{cloud.width} * cloud.height != n) {
    throw std::invalid_argument(path + ": organized cloud of " + std::to_string(cloud.width) +
                                " x " + std::to_string(cloud.height) + " has " + std::to_string(n) +
                                " points");
  }
  *width = cloud.width;
  *height = cloud.height;
}

void append_float(std::string& out, float value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), value);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, int64_t value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), value);
  out.append(buf, r.ptr);
}

}  // namespace bathbench::io_detail
