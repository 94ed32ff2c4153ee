#pragma once
// PCD v0.7 (ascii, binary, binary_compressed) and PLY (ascii, binary little-endian; big-endian
// read too) point clouds and PLY meshes, read and written without PCL so that datasets/ stays
// Eigen-only. Readers accept what PCL's and Open3D's tools write: any F/I/U field of 1-8 bytes,
// COUNT > 1, padding "_", extra fields (rgb, normals, intensity, ... are skipped). NaN points
// are kept as NaN; dropping and counting them is the caller's job. A file with any of label,
// face, u, v gets all four (missing ones: label 0, face -1, u = v = 0). Every error is a
// std::runtime_error whose message starts with the file's path and says what is wrong; sizes
// promised by a header are checked against the file before anything is allocated.
//
// Written fields: x y z (F4), and with ground truth label (U4, as PCL's PointXYZL, so that PCL
// maps it), face (I4), u v (F4). PLY keeps an organized shape in PCL's "obj_info num_cols W /
// num_rows H" lines and the PCD VIEWPOINT in "obj_info viewpoint tx ty tz qw qx qy qz".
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
/// Throws std::invalid_argument when the ground-truth columns differ in size from xyz, an
/// organized cloud's width * height is not its size, or a label is negative.
void write_pcd(const std::string& path, const PointTable& cloud,
               PcdEncoding encoding = PcdEncoding::kBinaryCompressed);
void write_ply(const std::string& path, const PointTable& cloud,
               PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

/// Triangle meshes as PLY (vertex x y z float, face vertex_indices uchar/int list). The reader
/// takes any vertex types and a vertex_indices or vertex_index list, and fans polygons.
Mesh read_ply_mesh(const std::string& path);
void write_ply_mesh(const std::string& path, const Mesh& mesh,
                    PlyEncoding encoding = PlyEncoding::kBinaryLittleEndian);

}  // namespace bathbench
