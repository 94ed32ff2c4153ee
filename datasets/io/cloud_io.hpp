#pragma once
// PCD (ascii, binary, binary_compressed) and PLY (ascii, binary little-endian) files, read and
// written without PCL so that datasets/ stays Eigen-only. Readers accept what PCL's and Open3D's
// tools write, extra fields included (they are skipped). Every error is a std::runtime_error
// whose message starts with the file's path and says what is wrong.
#include <string>

#include "datasets/io/point_table.hpp"

namespace bathbench {

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };
enum class PlyEncoding { kAscii, kBinaryLittleEndian };

PointTable read_pcd(const std::string& path);
PointTable read_ply(const std::string& path);
/// By extension (.pcd or .ply, case-insensitive).
PointTable read_cloud(const std::string& path);

/// Writes x y z, and label face u v when present. Atomic: a temporary file, then rename.
void write_pcd(const std::string& path, const PointTable& cloud,
               PcdEncoding encoding = PcdEncoding::kBinaryCompressed);
void write_ply(const std::string& path, const PointTable& cloud,
               PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

/// Triangle meshes as PLY (vertex x y z float, face vertex_indices uchar/int list).
Mesh read_ply_mesh(const std::string& path);
void write_ply_mesh(const std::string& path, const Mesh& mesh,
                    PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

}  // namespace bathbench
