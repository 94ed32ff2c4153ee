// PLY (Turk's polygon file format): a text header of elements and their properties, then the
// elements in order as ascii tokens or packed binary (little- or big-endian). Point clouds read
// the vertex element; meshes also the face element's index list. An organized cloud's shape is
// in obj_info num_cols / num_rows lines as PCL writes them; the sensor pose in an obj_info
// viewpoint line of bathbench's own, which other tools ignore.
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"
#include "datasets/io/field_codec.hpp"

namespace bathbench {
namespace {

using io_detail::Column;
using io_detail::fail;
using io_detail::quoted;
using io_detail::ScalarKind;
using io_detail::ScalarType;

enum class PlyFormat { kAscii, kLittleEndian, kBigEndian };

struct PlyProperty {
  std::string name;
  bool list = false;
  ScalarType count_type;  ///< lists only
  ScalarType type;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> props;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;
  uint64_t org_width = 0, org_height = 0;  ///< obj_info num_cols W, num_rows H
  bool has_viewpoint = false;
  float viewpoint[7] = {0, 0, 0, 1, 0, 0, 0};
};

bool scalar_type(std::string_view s, ScalarType* t) {
  struct Entry {
    const char* name;
    ScalarKind kind;
    uint8_t size;
  };
  static const Entry table[] = {
      {"char", ScalarKind::kSigned, 1},     {"int8", ScalarKind::kSigned, 1},
      {"uchar", ScalarKind::kUnsigned, 1},  {"uint8", ScalarKind::kUnsigned, 1},
      {"short", ScalarKind::kSigned, 2},    {"int16", ScalarKind::kSigned, 2},
      {"ushort", ScalarKind::kUnsigned, 2}, {"uint16", ScalarKind::kUnsigned, 2},
      {"int", ScalarKind::kSigned, 4},      {"int32", ScalarKind::kSigned, 4},
      {"uint", ScalarKind::kUnsigned, 4},   {"uint32", ScalarKind::kUnsigned, 4},
      {"float", ScalarKind::kFloat, 4},     {"float32", ScalarKind::kFloat, 4},
      {"double", ScalarKind::kFloat, 8},    {"float64", ScalarKind::kFloat, 8},
      {"int64", ScalarKind::kSigned, 8},    {"uint64", ScalarKind::kUnsigned, 8},
  };
  for (const Entry& e : table) {
    if (s == e.name) {
      *t = {e.kind, e.size};
      return true;
    }
  }
  return false;
}

PlyHeader parse_header(const std::string& path, const std::string& bytes) {
  PlyHeader h;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_format = false;
  const auto bad = [&](const std::string& what) {
    fail(path, "bad header line " + std::to_string(line_no) + ": " + what);
  };
  while (true) {
    if (pos >= bytes.size()) fail(path, "bad header: no end_header line");
    const std::size_t nl = bytes.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? bytes.size() : nl;
    const std::string_view line(bytes.data() + pos, end - pos);
    pos = nl == std::string::npos ? bytes.size() : nl + 1;
    ++line_no;
    std::vector<std::string_view> tok = io_detail::split_ws(line);
    if (line_no == 1) {
      if (tok.size() != 1 || tok[0] != "ply")
        fail(path, "bad header: not a PLY file (no 'ply' line)");
      continue;
    }
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "comment") continue;
    if (key == "obj_info") {
      uint64_t w = 0, hh = 0;
      // PCL's convention for an organized cloud: obj_info num_cols W / obj_info num_rows H.
      if (tok.size() == 3 && tok[1] == "num_cols" && io_detail::parse_u64(tok[2], &w)) {
        h.org_width = w;
      } else if (tok.size() == 3 && tok[1] == "num_rows" && io_detail::parse_u64(tok[2], &hh)) {
        h.org_height = hh;
      } else if (tok.size() == 9 && tok[1] == "viewpoint") {
        for (int i = 0; i < 7; ++i) {
          double v = 0;
          if (!io_detail::parse_double(tok[2 + i], &v) || !std::isfinite(v)) bad("bad viewpoint");
          h.viewpoint[i] = static_cast<float>(v);
        }
        h.has_viewpoint = true;
      }
      continue;
    }
    if (key == "format") {
      if (tok.size() != 3) bad("format needs a name and a version");
      if (tok[1] == "ascii") {
        h.format = PlyFormat::kAscii;
      } else if (tok[1] == "binary_little_endian") {
        h.format = PlyFormat::kLittleEndian;
      } else if (tok[1] == "binary_big_endian") {
        h.format = PlyFormat::kBigEndian;
      } else {
        bad("unsupported format " + quoted(tok[1]));
      }
      have_format = true;
    } else if (key == "element") {
      if (tok.size() != 3) bad("element needs a name and a count");
      PlyElement e;
      e.name = std::string(tok[1]);
      if (!io_detail::parse_u64(tok[2], &e.count)) bad("element count " + quoted(tok[2]));
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) bad("property before any element");
      PlyProperty p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.list = true;
        if (!scalar_type(tok[2], &p.count_type) || p.count_type.kind == ScalarKind::kFloat) {
          bad("list count type " + quoted(tok[2]));
        }
        if (!scalar_type(tok[3], &p.type)) bad("list value type " + quoted(tok[3]));
        p.name = std::string(tok[4]);
      } else if (tok.size() == 3) {
        if (!scalar_type(tok[1], &p.type)) bad("property type " + quoted(tok[1]));
        p.name = std::string(tok[2]);
      } else {
        bad("malformed property " + quoted(line));
      }
      h.elements.back().props.push_back(p);
    } else if (key == "end_header") {
      h.data_offset = pos;
      break;
    } else {
      bad("unknown keyword " + quoted(key));
    }
  }
  if (!have_format) fail(path, "bad header: no format line");
  // Each element must fit in the rest of the file before anything is allocated.
  const uint64_t data_bytes = bytes.size() - h.data_offset;
  uint64_t total = 0;
  for (const PlyElement& e : h.elements) {
    uint64_t item = 0;
    for (const PlyProperty& p : e.props) {
      item += h.format == PlyFormat::kAscii ? 2 : (p.list ? p.count_type.size : p.type.size);
    }
    uint64_t need = 0;
    if (!io_detail::mul_u64(item, e.count, &need) || need > data_bytes + 1 ||
        total + need > data_bytes + 1) {
      fail(path, "truncated: the header promises " + std::to_string(e.count) + " " + e.name +
                     " elements, the file has only " + std::to_string(data_bytes) + " data bytes");
    }
    total += need;
  }
  return h;
}

/// Reads the scalars of the body in order, from ascii tokens or packed bytes.
class BodyReader {
 public:
  BodyReader(const std::string& path, const std::string& bytes, const PlyHeader& h)
      : path_(path), bytes_(bytes), pos_(h.data_offset), format_(h.format) {}

  double next(ScalarType t) {
    if (format_ == PlyFormat::kAscii) {
      while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
      const std::size_t start = pos_;
      while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
        ++pos_;
      if (pos_ == start) fail(path_, "truncated: the body ends before the header's last element");
      double v = 0;
      const std::string_view tok(bytes_.data() + start, pos_ - start);
      if (!io_detail::parse_double(tok, &v)) fail(path_, quoted(tok) + " is not a number");
      return v;
    }
    if (bytes_.size() - pos_ < t.size) {
      fail(path_, "truncated: the body ends before the header's last element");
    }
    const double v =
        io_detail::load_scalar(bytes_.data() + pos_, t, format_ == PlyFormat::kBigEndian);
    pos_ += t.size;
    return v;
  }

  /// A list's length: a non-negative integer.
  uint64_t next_count(ScalarType t) {
    const double v = next(t);
    if (!(v >= 0 && v < 1e9) || v != std::floor(v)) {
      fail(path_, "list length " + std::to_string(v) + " is not a count");
    }
    return static_cast<uint64_t>(v);
  }

  void skip_element(const PlyElement& e) {
    for (const PlyProperty& p : e.props) {
      const uint64_t n = p.list ? next_count(p.count_type) : 1;
      for (uint64_t k = 0; k < n; ++k) next(p.type);
    }
  }

 private:
  const std::string& path_;
  const std::string& bytes_;
  std::size_t pos_;
  PlyFormat format_;
};

/// Skips all of e's items. An element without properties takes no bytes, so the header's size
/// check cannot bound its count: looping over it could take forever.
void skip_elements(BodyReader& body, const PlyElement& e) {
  if (e.props.empty()) return;
  for (uint64_t i = 0; i < e.count; ++i) body.skip_element(e);
}

const PlyElement& vertex_element(const std::string& path, const PlyHeader& h) {
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") return e;
  }
  fail(path, "no vertex element");
}

/// Reads the vertices into `out` (resized here); other elements before it are skipped.
void read_vertices(const std::string& path, const PlyHeader& h, BodyReader& body,
                   io_detail::TableBuilder& out) {
  const PlyElement& vertex = vertex_element(path, h);
  for (const PlyElement& e : h.elements) {
    if (&e == &vertex) break;
    skip_elements(body, e);
  }
  out.resize(vertex.count);
  std::vector<Column> columns;
  for (const PlyProperty& p : vertex.props) columns.push_back(io_detail::column_for(p.name));
  for (uint64_t i = 0; i < vertex.count; ++i) {
    for (std::size_t k = 0; k < vertex.props.size(); ++k) {
      const PlyProperty& p = vertex.props[k];
      if (p.list) {
        const uint64_t n = body.next_count(p.count_type);
        for (uint64_t j = 0; j < n; ++j) body.next(p.type);
      } else {
        out.set(columns[k], i, body.next(p.type));
      }
    }
  }
}

std::vector<Column> vertex_columns(const std::string& path, const PlyHeader& h) {
  std::vector<Column> columns;
  for (const PlyProperty& p : vertex_element(path, h).props) {
    const Column c = io_detail::column_for(p.name);
    if (c != Column::kNone && p.list)
      fail(path, "vertex property " + quoted(p.name) + " is a list");
    columns.push_back(c);
  }
  return columns;
}

// ---- writing ----

void append_scalar_f(std::string& out, PlyEncoding enc, float v) {
  if (enc == PlyEncoding::kAscii) {
    io_detail::append_float(out, v);
    out += ' ';
  } else {
    out.append(reinterpret_cast<const char*>(&v), 4);
  }
}

template <typename T>
void append_scalar_i(std::string& out, PlyEncoding enc, T v) {
  if (enc == PlyEncoding::kAscii) {
    io_detail::append_int(out, v);
    out += ' ';
  } else {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
}

void end_record(std::string& out, PlyEncoding enc) {
  if (enc == PlyEncoding::kAscii) out.back() = '\n';
}

std::string header_start(PlyEncoding enc) {
  return std::string("ply\nformat ") +
         (enc == PlyEncoding::kAscii ? "ascii" : "binary_little_endian") +
         " 1.0\ncomment written by bathbench\n";
}

}  // namespace

PointTable read_ply(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) fail(path, "empty file");
  const PlyHeader h = parse_header(path, bytes);
  io_detail::TableBuilder out(path, vertex_columns(path, h));
  BodyReader body(path, bytes, h);
  read_vertices(path, h, body, out);
  const uint64_t n = vertex_element(path, h).count;
  if (n > std::numeric_limits<uint32_t>::max()) fail(path, "more than 2^32 - 1 vertices");
  uint32_t width = static_cast<uint32_t>(n), height = 1;
  if (h.org_height > 1) {
    uint64_t wh = 0;
    if (!io_detail::mul_u64(h.org_width, h.org_height, &wh) || wh != n) {
      fail(path, "obj_info num_cols * num_rows (" + std::to_string(h.org_width) + " * " +
                     std::to_string(h.org_height) + ") != vertex count " + std::to_string(n));
    }
    width = static_cast<uint32_t>(h.org_width);
    height = static_cast<uint32_t>(h.org_height);
  }
  PointTable t = out.finish(width, height);
  if (h.has_viewpoint) {
    const float* v = h.viewpoint;
    t.sensor_origin = Eigen::Vector3f(v[0], v[1], v[2]);
    t.sensor_orientation = Eigen::Quaternionf(v[3], v[4], v[5], v[6]);
  }
  return t;
}

Mesh read_ply_mesh(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) fail(path, "empty file");
  const PlyHeader h = parse_header(path, bytes);
  io_detail::TableBuilder vertices(path, vertex_columns(path, h));
  BodyReader body(path, bytes, h);
  read_vertices(path, h, body, vertices);
  Mesh mesh;
  mesh.vertices = vertices.finish(0, 1).xyz;
  const std::size_t nv = mesh.vertices.size();
  bool after_vertex = false;
  for (const PlyElement& e : h.elements) {
    if (!after_vertex) {
      after_vertex = e.name == "vertex";
      continue;
    }
    if (e.name != "face") {
      skip_elements(body, e);
      continue;
    }
    int index_prop = -1;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      if (e.props[k].list &&
          (e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index")) {
        index_prop = static_cast<int>(k);
      }
    }
    if (index_prop < 0) fail(path, "face element has no vertex_indices list");
    std::vector<int> poly;
    for (uint64_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& p = e.props[k];
        const uint64_t n = p.list ? body.next_count(p.count_type) : 1;
        if (static_cast<int>(k) != index_prop) {
          for (uint64_t j = 0; j < n; ++j) body.next(p.type);
          continue;
        }
        if (n < 3)
          fail(path, "face " + std::to_string(i) + " has " + std::to_string(n) + " vertices");
        poly.clear();
        for (uint64_t j = 0; j < n; ++j) {
          const double idx = body.next(p.type);
          if (!(idx >= 0 && idx < static_cast<double>(nv))) {
            fail(path, "face " + std::to_string(i) + " refers to vertex " + std::to_string(idx) +
                           " of " + std::to_string(nv));
          }
          poly.push_back(static_cast<int>(idx));
        }
        for (std::size_t j = 1; j + 1 < poly.size(); ++j) {  // fan: (0, j, j+1)
          mesh.triangles.emplace_back(poly[0], poly[j], poly[j + 1]);
        }
      }
    }
  }
  return mesh;
}

void write_ply(const std::string& path, const PointTable& cloud, PlyEncoding encoding) {
  uint32_t width = 0, height = 0;
  io_detail::shape_for_writing(path, cloud, &width, &height);
  const bool truth = cloud.has_ground_truth();
  std::string out = header_start(encoding);
  if (height > 1) {
    out += "obj_info num_cols " + std::to_string(width) + "\nobj_info num_rows " +
           std::to_string(height) + "\n";
  }
  out += "obj_info viewpoint";
  const Eigen::Vector3f& o = cloud.sensor_origin;
  const Eigen::Quaternionf& q = cloud.sensor_orientation;
  for (const float v : {o.x(), o.y(), o.z(), q.w(), q.x(), q.y(), q.z()}) {
    out += ' ';
    io_detail::append_float(out, v);
  }
  out += "\nelement vertex " + std::to_string(cloud.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (truth) out += "property uint label\nproperty int face\nproperty float u\nproperty float v\n";
  out += "end_header\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) append_scalar_f(out, encoding, cloud.xyz[i][k]);
    if (truth) {
      if (cloud.label[i] < 0) {
        throw std::invalid_argument(path + ": point " + std::to_string(i) + " has label " +
                                    std::to_string(cloud.label[i]) + " (labels are >= 0)");
      }
      append_scalar_i(out, encoding, static_cast<uint32_t>(cloud.label[i]));
      append_scalar_i(out, encoding, cloud.face[i]);
      append_scalar_f(out, encoding, cloud.u[i]);
      append_scalar_f(out, encoding, cloud.v[i]);
    }
    end_record(out, encoding);
  }
  write_file_atomically(path, out);
}

void write_ply_mesh(const std::string& path, const Mesh& mesh, PlyEncoding encoding) {
  const std::size_t nv = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int idx = mesh.triangles[t][k];
      if (idx < 0 || static_cast<std::size_t>(idx) >= nv) {
        throw std::invalid_argument(path + ": triangle " + std::to_string(t) +
                                    " refers to vertex " + std::to_string(idx) + " of " +
                                    std::to_string(nv));
      }
    }
  }
  std::string out = header_start(encoding);
  out += "element vertex " + std::to_string(nv) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(mesh.triangles.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Eigen::Vector3f& p : mesh.vertices) {
    for (int k = 0; k < 3; ++k) append_scalar_f(out, encoding, p[k]);
    end_record(out, encoding);
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    append_scalar_i(out, encoding, uint8_t{3});
    for (int k = 0; k < 3; ++k) append_scalar_i(out, encoding, int32_t{t[k]});
    end_record(out, encoding);
  }
  write_file_atomically(path, out);
}

}  // namespace bathbench
