// PCD v0.7 (PCL's point cloud format): a text header, then ascii lines, row-major binary records,
// or binary_compressed: uint32 compressed size, uint32 uncompressed size, and an LZF stream of
// the fields stored column by column (each field's values for all points, padding fields "_"
// left out).
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"
#include "datasets/io/field_codec.hpp"
#include "datasets/io/lzf.hpp"

namespace bathbench {
namespace {

using io_detail::Column;
using io_detail::fail;
using io_detail::quoted;
using io_detail::ScalarKind;
using io_detail::ScalarType;

struct PcdField {
  std::string name;
  ScalarType type;
  uint64_t count = 1;
  uint64_t offset = 0;  ///< bytes into a binary record
  Column column = Column::kNone;
  bool padding() const { return name == "_"; }
  uint64_t bytes() const { return count * type.size; }
};

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

struct PcdHeader {
  std::vector<PcdField> fields;
  uint64_t width = 0;
  uint64_t height = 1;
  uint64_t points = 0;
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  PcdData data = PcdData::kBinary;
  std::size_t data_offset = 0;
  uint64_t record_bytes = 0;  ///< one binary record, padding included
  uint64_t values_per_line = 0;
};

uint64_t header_u64(const std::string& path, int line, std::string_view key, std::string_view s) {
  uint64_t v = 0;
  if (!io_detail::parse_u64(s, &v)) {
    fail(path, "bad header line " + std::to_string(line) + ": " + std::string(key) + " value " +
                   quoted(s) + " is not a non-negative integer");
  }
  return v;
}

PcdHeader parse_header(const std::string& path, const std::string& bytes) {
  PcdHeader h;
  std::vector<std::string_view> names, sizes, types, counts;
  bool have_fields = false, have_size = false, have_type = false, have_width = false,
       have_points = false, have_data = false;
  std::size_t pos = 0;
  int line_no = 0;
  while (!have_data) {
    if (pos >= bytes.size()) fail(path, "bad header: no DATA line");
    const std::size_t nl = bytes.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? bytes.size() : nl;
    const std::string_view line(bytes.data() + pos, end - pos);
    pos = nl == std::string::npos ? bytes.size() : nl + 1;
    ++line_no;
    std::vector<std::string_view> tok = io_detail::split_ws(line);
    if (tok.empty() || tok[0].front() == '#') continue;
    const std::string_view key = tok[0];
    tok.erase(tok.begin());
    const auto need = [&](std::size_t n) {
      if (tok.size() != n) {
        fail(path, "bad header line " + std::to_string(line_no) + ": " + std::string(key) +
                       " needs " + std::to_string(n) + " value(s), has " +
                       std::to_string(tok.size()));
      }
    };
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      names = tok;
      have_fields = true;
    } else if (key == "SIZE") {
      sizes = tok;
      have_size = true;
    } else if (key == "TYPE") {
      types = tok;
      have_type = true;
    } else if (key == "COUNT") {
      counts = tok;
    } else if (key == "WIDTH") {
      need(1);
      h.width = header_u64(path, line_no, key, tok[0]);
      have_width = true;
    } else if (key == "HEIGHT") {
      need(1);
      h.height = header_u64(path, line_no, key, tok[0]);
    } else if (key == "POINTS") {
      need(1);
      h.points = header_u64(path, line_no, key, tok[0]);
      have_points = true;
    } else if (key == "VIEWPOINT") {
      need(7);
      double v[7];
      for (int i = 0; i < 7; ++i) {
        if (!io_detail::parse_double(tok[i], &v[i]) || !std::isfinite(v[i])) {
          fail(path, "bad header line " + std::to_string(line_no) + ": VIEWPOINT value " +
                         quoted(tok[i]) + " is not a number");
        }
      }
      h.origin = Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
      h.orientation = Eigen::Quaternionf(static_cast<float>(v[3]), static_cast<float>(v[4]),
                                         static_cast<float>(v[5]), static_cast<float>(v[6]));
    } else if (key == "DATA") {
      need(1);
      if (tok[0] == "ascii") {
        h.data = PcdData::kAscii;
      } else if (tok[0] == "binary") {
        h.data = PcdData::kBinary;
      } else if (tok[0] == "binary_compressed") {
        h.data = PcdData::kBinaryCompressed;
      } else {
        fail(path, "unsupported DATA " + quoted(tok[0]) +
                       " (expected ascii, binary or binary_compressed)");
      }
      h.data_offset = pos;
      have_data = true;
    } else {
      fail(path, "bad header line " + std::to_string(line_no) + ": unknown keyword " + quoted(key) +
                     " (not a PCD file?)");
    }
  }
  if (!have_fields) fail(path, "bad header: no FIELDS line");
  if (!have_size) fail(path, "bad header: no SIZE line");
  if (!have_type) fail(path, "bad header: no TYPE line");
  if (!have_width) fail(path, "bad header: no WIDTH line");
  const auto same_length = [&](const std::vector<std::string_view>& v, const char* what) {
    if (v.size() != names.size()) {
      fail(path, std::string("bad header: ") + what + " has " + std::to_string(v.size()) +
                     " entries but FIELDS has " + std::to_string(names.size()));
    }
  };
  same_length(sizes, "SIZE");
  same_length(types, "TYPE");
  if (!counts.empty()) same_length(counts, "COUNT");
  if (names.empty()) fail(path, "bad header: FIELDS is empty");

  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField f;
    f.name = std::string(names[i]);
    const uint64_t size = header_u64(path, 0, "SIZE", sizes[i]);
    const std::string_view type = types[i];
    if (type == "F" && (size == 4 || size == 8)) {
      f.type.kind = ScalarKind::kFloat;
    } else if ((type == "I" || type == "U") && (size == 1 || size == 2 || size == 4 || size == 8)) {
      f.type.kind = type == "I" ? ScalarKind::kSigned : ScalarKind::kUnsigned;
    } else {
      fail(path, "bad header: field " + quoted(f.name) + " has TYPE " + quoted(type) + " SIZE " +
                     std::to_string(size) + " (expected F 4/8, I or U 1/2/4/8)");
    }
    f.type.size = static_cast<uint8_t>(size);
    if (!counts.empty()) f.count = header_u64(path, 0, "COUNT", counts[i]);
    if (f.count == 0 || f.count > (1u << 20)) {
      fail(path, "bad header: field " + quoted(f.name) + " has COUNT " + std::to_string(f.count));
    }
    if (!f.padding()) {
      f.column = io_detail::column_for(f.name);
      for (const PcdField& g : h.fields) {
        if (g.name == f.name) fail(path, "bad header: field " + quoted(f.name) + " appears twice");
      }
      if (f.column != Column::kNone && f.count != 1) {
        fail(path, "bad header: field " + quoted(f.name) + " has COUNT " + std::to_string(f.count) +
                       ", expected 1");
      }
    }
    f.offset = h.record_bytes;
    h.record_bytes += f.bytes();
    h.values_per_line += f.count;
    h.fields.push_back(f);
  }

  uint64_t wh = 0;
  if (!io_detail::mul_u64(h.width, h.height, &wh))
    fail(path, "bad header: WIDTH * HEIGHT overflows");
  if (!have_points) h.points = wh;
  if (h.points != wh) {
    fail(path, "bad header: POINTS " + std::to_string(h.points) + " != WIDTH * HEIGHT (" +
                   std::to_string(h.width) + " * " + std::to_string(h.height) + ")");
  }
  if (h.points == 0) {
    h.width = 0;
    h.height = 1;
  }
  if (h.width > std::numeric_limits<uint32_t>::max() ||
      h.height > std::numeric_limits<uint32_t>::max()) {
    fail(path, "bad header: WIDTH or HEIGHT above 2^32 - 1");
  }
  return h;
}

std::vector<Column> columns_of(const PcdHeader& h) {
  std::vector<Column> c;
  for (const PcdField& f : h.fields) c.push_back(f.column);
  return c;
}

void decode_binary(const std::string& path, const std::string& bytes, const PcdHeader& h,
                   io_detail::TableBuilder& out) {
  uint64_t need = 0;
  if (!io_detail::mul_u64(h.points, h.record_bytes, &need) || need > bytes.size() - h.data_offset) {
    fail(path, "truncated: the header promises " + std::to_string(h.points) + " points of " +
                   std::to_string(h.record_bytes) + " bytes, the file has " +
                   std::to_string(bytes.size() - h.data_offset) + " data bytes");
  }
  out.resize(h.points);
  const char* data = bytes.data() + h.data_offset;
  for (const PcdField& f : h.fields) {
    if (f.column == Column::kNone) continue;
    for (uint64_t i = 0; i < h.points; ++i) {
      out.set(f.column, i, io_detail::load_scalar(data + i * h.record_bytes + f.offset, f.type));
    }
  }
}

void decode_compressed(const std::string& path, const std::string& bytes, const PcdHeader& h,
                       io_detail::TableBuilder& out) {
  const std::size_t available = bytes.size() - h.data_offset;
  if (available < 8) fail(path, "truncated: binary_compressed data lacks its 8-byte size header");
  const char* p = bytes.data() + h.data_offset;
  const uint64_t compressed = io_detail::load_as<uint32_t>(p, false);
  const uint64_t uncompressed = io_detail::load_as<uint32_t>(p + 4, false);
  uint64_t unpadded = 0;
  for (const PcdField& f : h.fields) {
    if (!f.padding()) unpadded += f.bytes();
  }
  uint64_t expected = 0;
  if (!io_detail::mul_u64(h.points, unpadded, &expected) || expected != uncompressed) {
    fail(path,
         "binary_compressed: the stream holds " + std::to_string(uncompressed) + " bytes but " +
             std::to_string(h.points) + " points of " + std::to_string(unpadded) + " bytes need " +
             (expected == 0 && h.points != 0 ? std::string("more") : std::to_string(expected)));
  }
  if (compressed > available - 8) {
    fail(path, "truncated: binary_compressed stream of " + std::to_string(compressed) +
                   " bytes, the file has " + std::to_string(available - 8));
  }
  if (uncompressed > lzf_max_expansion(compressed)) {
    fail(path, "corrupt LZF stream: " + std::to_string(compressed) + " bytes cannot expand to " +
                   std::to_string(uncompressed));
  }
  // The declared size is checked against what the stream really holds before the points and the
  // buffer are allocated, so a header that lies costs one pass over the file, not its claim.
  std::size_t decoded = 0;
  if (!lzf_decoded_size(p + 8, compressed, &decoded)) {
    fail(path, "corrupt LZF stream in binary_compressed data");
  }
  if (decoded != uncompressed) {
    fail(path, "corrupt LZF stream: it expands to " + std::to_string(decoded) +
                   " bytes, the binary_compressed header declares " + std::to_string(uncompressed));
  }
  out.resize(h.points);
  std::string raw(uncompressed, '\0');
  if (!lzf_decompress(p + 8, compressed, raw.data(), raw.size())) {
    fail(path, "corrupt LZF stream in binary_compressed data");
  }
  uint64_t base = 0;
  for (const PcdField& f : h.fields) {
    if (f.padding()) continue;
    if (f.column != Column::kNone) {
      for (uint64_t i = 0; i < h.points; ++i) {
        out.set(f.column, i, io_detail::load_scalar(raw.data() + base + i * f.bytes(), f.type));
      }
    }
    base += h.points * f.bytes();
  }
}

void decode_ascii(const std::string& path, const std::string& bytes, const PcdHeader& h,
                  io_detail::TableBuilder& out) {
  // Every value takes at least one character and one separator.
  uint64_t min_bytes = 0;
  if (!io_detail::mul_u64(h.points, 2 * h.values_per_line, &min_bytes) ||
      min_bytes > bytes.size() - h.data_offset + 1) {
    fail(path, "truncated: the header promises " + std::to_string(h.points) +
                   " points, the file has only " + std::to_string(bytes.size() - h.data_offset) +
                   " data bytes");
  }
  out.resize(h.points);
  std::vector<std::pair<std::size_t, Column>> wanted;  // token index, column
  std::size_t token = 0;
  for (const PcdField& f : h.fields) {
    if (f.column != Column::kNone) wanted.emplace_back(token, f.column);
    token += f.count;
  }
  std::size_t pos = h.data_offset;
  uint64_t i = 0;
  while (i < h.points && pos < bytes.size()) {
    std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string::npos) nl = bytes.size();
    const std::string_view line(bytes.data() + pos, nl - pos);
    pos = nl + 1;
    const std::vector<std::string_view> tok = io_detail::split_ws(line);
    if (tok.empty()) continue;
    if (tok.size() != h.values_per_line) {
      if (pos > bytes.size()) {
        fail(path, "truncated: the last line (point " + std::to_string(i) + ") has " +
                       std::to_string(tok.size()) + " of " + std::to_string(h.values_per_line) +
                       " values");
      }
      fail(path, "point " + std::to_string(i) + ": " + std::to_string(tok.size()) +
                     " values on its line, the header declares " +
                     std::to_string(h.values_per_line));
    }
    for (const auto& [t, column] : wanted) {
      double value = 0.0;
      if (!io_detail::parse_double(tok[t], &value)) {
        fail(path, "point " + std::to_string(i) + ": " + quoted(tok[t]) + " is not a number");
      }
      out.set(column, i, value);
    }
    ++i;
  }
  if (i < h.points) {
    fail(path, "truncated: the header promises " + std::to_string(h.points) +
                   " points, the file has " + std::to_string(i));
  }
}

struct OutField {
  const char* name;
  char type;
};

/// Our columns in file order: x y z, then label face u v with ground truth. label is U4 as in
/// PCL's PointXYZL (PCL maps a field only when its type matches exactly); face is I4 (-1 = none).
std::vector<OutField> out_fields(const PointTable& cloud) {
  std::vector<OutField> f = {{"x", 'F'}, {"y", 'F'}, {"z", 'F'}};
  if (cloud.has_ground_truth()) {
    f.insert(f.end(), {{"label", 'U'}, {"face", 'I'}, {"u", 'F'}, {"v", 'F'}});
  }
  return f;
}

std::string make_header(const PointTable& cloud, uint32_t width, uint32_t height,
                        PcdEncoding encoding) {
  const std::vector<OutField> fields = out_fields(cloud);
  std::string h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
  for (const OutField& f : fields) h += std::string(" ") + f.name;
  h += "\nSIZE";
  for (std::size_t i = 0; i < fields.size(); ++i) h += " 4";
  h += "\nTYPE";
  for (const OutField& f : fields) h += std::string(" ") + f.type;
  h += "\nCOUNT";
  for (std::size_t i = 0; i < fields.size(); ++i) h += " 1";
  h += "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT";
  const Eigen::Vector3f& o = cloud.sensor_origin;
  const Eigen::Quaternionf& q = cloud.sensor_orientation;
  for (const float v : {o.x(), o.y(), o.z(), q.w(), q.x(), q.y(), q.z()}) {
    h += ' ';
    io_detail::append_float(h, v);
  }
  h += "\nPOINTS " + std::to_string(cloud.size()) + "\nDATA ";
  h += encoding == PcdEncoding::kAscii    ? "ascii\n"
       : encoding == PcdEncoding::kBinary ? "binary\n"
                                          : "binary_compressed\n";
  return h;
}

template <typename T>
void put(char* p, T value) {
  std::memcpy(p, &value, sizeof(T));
}

/// Column c (0 x, 1 y, 2 z, 3 label, 4 face, 5 u, 6 v) of point i as 4 raw bytes.
void put_value(char* p, const PointTable& cloud, std::size_t c, std::size_t i) {
  switch (c) {
    case 0:
      put(p, cloud.xyz[i].x());
      break;
    case 1:
      put(p, cloud.xyz[i].y());
      break;
    case 2:
      put(p, cloud.xyz[i].z());
      break;
    case 3:
      put(p, static_cast<uint32_t>(cloud.label[i]));
      break;
    case 4:
      put(p, cloud.face[i]);
      break;
    case 5:
      put(p, cloud.u[i]);
      break;
    default:
      put(p, cloud.v[i]);
      break;
  }
}

}  // namespace

void write_pcd(const std::string& path, const PointTable& cloud, PcdEncoding encoding) {
  uint32_t width = 0, height = 0;
  io_detail::shape_for_writing(path, cloud, &width, &height);
  if (cloud.has_ground_truth()) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.label[i] < 0) {
        throw std::invalid_argument(path + ": point " + std::to_string(i) + " has label " +
                                    std::to_string(cloud.label[i]) + " (labels are >= 0)");
      }
    }
  }
  const std::size_t n = cloud.size();
  const std::size_t columns = out_fields(cloud).size();
  std::string bytes = make_header(cloud, width, height, encoding);
  if (encoding == PcdEncoding::kAscii) {
    bytes.reserve(bytes.size() + n * columns * 10);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f& p = cloud.xyz[i];
      io_detail::append_float(bytes, p.x());
      bytes += ' ';
      io_detail::append_float(bytes, p.y());
      bytes += ' ';
      io_detail::append_float(bytes, p.z());
      if (cloud.has_ground_truth()) {
        bytes += ' ';
        io_detail::append_int(bytes, cloud.label[i]);
        bytes += ' ';
        io_detail::append_int(bytes, cloud.face[i]);
        bytes += ' ';
        io_detail::append_float(bytes, cloud.u[i]);
        bytes += ' ';
        io_detail::append_float(bytes, cloud.v[i]);
      }
      bytes += '\n';
    }
  } else {
    if (encoding == PcdEncoding::kBinaryCompressed && n * columns * 4 > UINT32_MAX) {
      throw std::invalid_argument(path + ": " + std::to_string(n) +
                                  " points exceed binary_compressed's 4 GB size field");
    }
    std::string raw(n * columns * 4, '\0');
    for (std::size_t c = 0; c < columns; ++c) {
      for (std::size_t i = 0; i < n; ++i) {
        // binary: one record per point; binary_compressed: one column after another.
        const std::size_t at =
            encoding == PcdEncoding::kBinary ? (i * columns + c) * 4 : (c * n + i) * 4;
        put_value(&raw[at], cloud, c, i);
      }
    }
    if (encoding == PcdEncoding::kBinary) {
      bytes += raw;
    } else {
      const std::string packed = lzf_compress(raw.data(), raw.size());
      char sizes[8];
      put(sizes, static_cast<uint32_t>(packed.size()));
      put(sizes + 4, static_cast<uint32_t>(raw.size()));
      bytes.append(sizes, 8);
      bytes += packed;
    }
  }
  write_file_atomically(path, bytes);
}

PointTable read_pcd(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) fail(path, "empty file");
  const PcdHeader h = parse_header(path, bytes);
  io_detail::TableBuilder out(path, columns_of(h));  // checks x y z before any allocation
  switch (h.data) {
    case PcdData::kBinary:
      decode_binary(path, bytes, h, out);
      break;
    case PcdData::kAscii:
      decode_ascii(path, bytes, h, out);
      break;
    case PcdData::kBinaryCompressed:
      decode_compressed(path, bytes, h, out);
      break;
  }
  PointTable t = out.finish(static_cast<uint32_t>(h.width), static_cast<uint32_t>(h.height));
  t.sensor_origin = h.origin;
  t.sensor_orientation = h.orientation;
  return t;
}

}  // namespace bathbench
