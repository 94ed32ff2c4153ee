// Interoperability with Open3D 0.16: its PCD and PLY files read by bathbench, and the reverse.
#include <gtest/gtest.h>

#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/io/PointCloudIO.h>
#include <open3d/io/TriangleMeshIO.h>
#include <cmath>

#include "datasets/io/cloud_io.hpp"
#include "tests/io/test_support.hpp"

namespace bathbench {
namespace {

using test::make_cloud;
using test::scratch_dir;

open3d::geometry::PointCloud open3d_cloud() {
  open3d::geometry::PointCloud cloud;
  for (int i = 0; i < 25; ++i) {
    const double t = 0.1 * i;
    cloud.points_.emplace_back(std::sin(t), std::cos(t) * 0.5, 1.0 + 0.01 * i);
    cloud.normals_.emplace_back(0.0, 0.6, -0.8);
    cloud.colors_.emplace_back(0.1 * (i % 10), 0.5, 1.0);
  }
  return cloud;
}

void expect_points(const open3d::geometry::PointCloud& in, const PointTable& out, double tol) {
  ASSERT_EQ(out.size(), in.points_.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR((out.xyz[i].cast<double>() - in.points_[i]).norm(), 0.0, tol) << i;
  }
}

TEST(Open3dInterop, ReadsItsPcdAndPly) {
  const auto dir = scratch_dir();
  const auto cloud = open3d_cloud();
  using Opt = open3d::io::WritePointCloudOption;
  struct Case {
    const char* name;
    Opt option;
    double tol;  ///< [m] Open3D stores PCD coordinates as float, ascii with 10 digits
  };
  const Case cases[] = {
      {"a.pcd", Opt(Opt::IsAscii::Ascii), 1e-6},
      {"b.pcd", Opt(Opt::IsAscii::Binary), 1e-6},
      {"c.pcd", Opt(Opt::IsAscii::Binary, Opt::Compressed::Compressed), 1e-6},
      {"a.ply", Opt(Opt::IsAscii::Ascii), 1e-6},
      {"b.ply", Opt(Opt::IsAscii::Binary), 1e-6},  // doubles, read as float
  };
  for (const Case& c : cases) {
    const std::string path = (dir / c.name).string();
    ASSERT_TRUE(open3d::io::WritePointCloud(path, cloud, c.option)) << c.name;
    SCOPED_TRACE(c.name);
    expect_points(cloud, read_cloud(path), c.tol);
  }
}

TEST(Open3dInterop, ReadsOurs) {
  const auto dir = scratch_dir();
  PointTable ours = make_cloud(12, 5, true);
  for (auto& p : ours.xyz) {
    if (p.array().isNaN().any()) p = Eigen::Vector3f(0.5f, 0.25f, 2.0f);  // compare all points
  }
  const std::string names[] = {"a.pcd", "b.pcd", "c.pcd", "a.ply", "b.ply"};
  for (const std::string& name : names) {
    const std::string path = (dir / name).string();
    if (name == "a.pcd") write_pcd(path, ours, PcdEncoding::kAscii);
    if (name == "b.pcd") write_pcd(path, ours, PcdEncoding::kBinary);
    if (name == "c.pcd") write_pcd(path, ours, PcdEncoding::kBinaryCompressed);
    if (name == "a.ply") write_ply(path, ours, PlyEncoding::kAscii);
    if (name == "b.ply") write_ply(path, ours, PlyEncoding::kBinaryLittleEndian);
    open3d::geometry::PointCloud back;
    ASSERT_TRUE(open3d::io::ReadPointCloud(path, back)) << name;
    ASSERT_EQ(back.points_.size(), ours.size()) << name;
    // Open3D parses ascii text as double: the shortest float text is then within half a float
    // ulp (< 3e-7 m here) of the float; binary files give the float exactly.
    const double tol = name[0] == 'a' ? 3e-7 : 0.0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      EXPECT_LE((back.points_[i] - ours.xyz[i].cast<double>()).lpNorm<Eigen::Infinity>(), tol)
          << name << " point " << i;
    }
  }
}

TEST(Open3dInterop, MeshesBothWays) {
  const auto dir = scratch_dir();
  open3d::geometry::TriangleMesh mesh;
  mesh.vertices_ = {{0, 0, 1}, {0.1, 0, 1}, {0, 0.1, 1.2}, {0.1, 0.1, 1.4}};
  mesh.triangles_ = {{0, 1, 2}, {1, 3, 2}};
  const std::string path = (dir / "o3d.ply").string();
  ASSERT_TRUE(open3d::io::WriteTriangleMesh(path, mesh));
  const Mesh m = read_ply_mesh(path);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(1, 3, 2));
  EXPECT_NEAR((m.vertices[3].cast<double>() - mesh.vertices_[3]).norm(), 0.0, 1e-7);

  const std::string ours = (dir / "ours.ply").string();
  write_ply_mesh(ours, m);
  open3d::geometry::TriangleMesh back;
  ASSERT_TRUE(open3d::io::ReadTriangleMesh(ours, back));
  ASSERT_EQ(back.triangles_.size(), 2u);
  EXPECT_EQ(back.triangles_[1], Eigen::Vector3i(1, 3, 2));
}

}  // namespace
}  // namespace bathbench
