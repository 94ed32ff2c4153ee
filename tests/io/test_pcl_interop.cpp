// Interoperability with PCL 1.13: files PCL writes are read by bathbench, and the reverse.
#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <random>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/cloud_io.hpp"
#include "tests/io/test_support.hpp"

namespace bathbench {
namespace {

using test::make_cloud;
using test::scratch_dir;

/// A 7-point PointXYZRGBNormal cloud with colour, normals and curvature, one point NaN.
pcl::PointCloud<pcl::PointXYZRGBNormal> pcl_rich_cloud() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> c(-1.0f, 1.0f);
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
  for (int i = 0; i < 7; ++i) {
    pcl::PointXYZRGBNormal p;
    p.x = c(rng);
    p.y = c(rng);
    p.z = 1.0f + c(rng);
    p.r = static_cast<uint8_t>(i * 30);
    p.g = 200;
    p.b = 7;
    p.normal_x = 0.0f;
    p.normal_y = 0.6f;
    p.normal_z = -0.8f;
    p.curvature = 0.01f * static_cast<float>(i);
    if (i == 4) p.x = p.y = p.z = std::nanf("");
    cloud.push_back(p);
  }
  cloud.is_dense = false;
  cloud.sensor_origin_ = Eigen::Vector4f(0.5f, -0.5f, 2.0f, 0.0f);
  cloud.sensor_orientation_ = Eigen::Quaternionf(0.0f, 1.0f, 0.0f, 0.0f);
  return cloud;
}

template <typename P>
void expect_points(const pcl::PointCloud<P>& in, const PointTable& out, float tol) {
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3f a = in[i].getVector3fMap();
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(a[k])) {
        EXPECT_TRUE(std::isnan(out.xyz[i][k])) << i;
      } else {
        EXPECT_NEAR(out.xyz[i][k], a[k], tol) << i;
      }
    }
  }
}

TEST(PclInterop, ReadsPcdWrittenByPclInEveryEncoding) {
  const auto dir = scratch_dir();
  const auto cloud = pcl_rich_cloud();
  const std::string ascii = (dir / "a.pcd").string(), binary = (dir / "b.pcd").string(),
                    compressed = (dir / "c.pcd").string();
  ASSERT_EQ(pcl::io::savePCDFileASCII(ascii, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(binary, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(compressed, cloud), 0);
  // PCL's ascii writer keeps 8 significant digits: within 1e-7 relative of values below 2.
  expect_points(cloud, read_pcd(ascii), 2e-7f);
  for (const std::string& path : {binary, compressed}) {
    const PointTable t = read_pcd(path);
    expect_points(cloud, t, 0.0f);
    EXPECT_FALSE(t.has_ground_truth());
    EXPECT_EQ(t.sensor_origin, Eigen::Vector3f(0.5f, -0.5f, 2.0f));
    EXPECT_EQ(t.sensor_orientation.coeffs(), cloud.sensor_orientation_.coeffs());
  }
}

TEST(PclInterop, ReadsOrganizedPcdWithNaNWrittenByPcl) {
  const auto dir = scratch_dir();
  pcl::PointCloud<pcl::PointXYZ> cloud(12, 5);
  for (uint32_t r = 0; r < 5; ++r) {
    for (uint32_t c = 0; c < 12; ++c) {
      auto& p = cloud.at(c, r);
      p.x = 0.01f * static_cast<float>(c);
      p.y = 0.02f * static_cast<float>(r);
      p.z = (c + r) % 4 == 0 ? std::nanf("") : 0.9f;
    }
  }
  cloud.is_dense = false;
  for (const int encoding : {0, 1, 2}) {
    const std::string path = (dir / ("o" + std::to_string(encoding) + ".pcd")).string();
    const int rc = encoding == 0   ? pcl::io::savePCDFileASCII(path, cloud)
                   : encoding == 1 ? pcl::io::savePCDFileBinary(path, cloud)
                                   : pcl::io::savePCDFileBinaryCompressed(path, cloud);
    ASSERT_EQ(rc, 0);
    const PointTable t = read_pcd(path);
    EXPECT_EQ(t.width, 12u);
    EXPECT_EQ(t.height, 5u);
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_EQ(std::isnan(t.xyz[i].z()), std::isnan(cloud[i].z)) << i;
    }
    expect_points(cloud, t, encoding == 0 ? 1e-7f : 0.0f);
  }
}

TEST(PclInterop, ReadsPaddedBlobsWrittenByPcl) {
  // PCLPointCloud2 of PointXYZ has a 16-byte record: PCL's blob writers describe the 4 padding
  // bytes as a "_" field (binary: present in each record; compressed: left out).
  const auto dir = scratch_dir();
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 9; ++i) {
    cloud.push_back(
        pcl::PointXYZ(0.1f * static_cast<float>(i), -0.2f, 1.0f + static_cast<float>(i)));
  }
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(cloud, blob);
  ASSERT_EQ(blob.point_step, 16u);
  pcl::PCDWriter writer;
  const std::string binary = (dir / "blob_b.pcd").string(), packed = (dir / "blob_c.pcd").string();
  ASSERT_EQ(writer.writeBinary(binary, blob), 0);
  ASSERT_EQ(writer.writeBinaryCompressed(packed, blob), 0);
  const std::string header = read_file(binary).substr(0, 200);
  EXPECT_NE(header.find("FIELDS x y z _"), std::string::npos) << header;
  expect_points(cloud, read_pcd(binary), 0.0f);
  expect_points(cloud, read_pcd(packed), 0.0f);
}

TEST(PclInterop, PclReadsOursInEveryEncoding) {
  const auto dir = scratch_dir();
  const PointTable ours = make_cloud(20, 6, true);
  for (const auto enc :
       {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    const std::string path = (dir / "ours.pcd").string();
    write_pcd(path, ours, enc);
    pcl::PCLPointCloud2 blob;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    ASSERT_EQ(pcl::io::loadPCDFile(path, blob, origin, orientation), 0);
    EXPECT_EQ(blob.width, 20u);
    EXPECT_EQ(blob.height, 6u);
    ASSERT_EQ(blob.fields.size(), 7u);
    const char* names[] = {"x", "y", "z", "label", "face", "u", "v"};
    for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(blob.fields[k].name, names[k]);
    EXPECT_EQ(blob.fields[4].datatype, pcl::PCLPointField::INT32);
    EXPECT_TRUE(origin.head<3>().isApprox(ours.sensor_origin));
    EXPECT_TRUE(orientation.coeffs().isApprox(ours.sensor_orientation.coeffs()));

    // label is U4 as in pcl::PointXYZL, so PCL maps it (it maps only exactly matching types).
    pcl::PointCloud<pcl::PointXYZL> labelled;
    pcl::fromPCLPointCloud2(blob, labelled);
    ASSERT_EQ(labelled.size(), ours.size());
    for (std::size_t i = 0; i < ours.size(); ++i) {
      EXPECT_EQ(labelled[i].label, static_cast<uint32_t>(ours.label[i])) << i;
      for (int k = 0; k < 3; ++k) {
        const float a = ours.xyz[i][k], b = labelled[i].getVector3fMap()[k];
        if (std::isnan(a)) {
          EXPECT_TRUE(std::isnan(b)) << i;
        } else {
          EXPECT_EQ(a, b) << i;  // shortest round-trip text in ascii: exact
        }
      }
      int32_t face = 0;
      std::memcpy(&face, &blob.data[i * blob.point_step + blob.fields[4].offset], 4);
      EXPECT_EQ(face, ours.face[i]) << i;
    }
  }
}

TEST(PclInterop, PlyBothWays) {
  const auto dir = scratch_dir();
  const auto cloud = pcl_rich_cloud();
  const std::string ascii = (dir / "a.ply").string(), binary = (dir / "b.ply").string();
  ASSERT_EQ(pcl::io::savePLYFileASCII(ascii, cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary(binary, cloud), 0);
  expect_points(cloud, read_ply(ascii), 2e-7f);
  expect_points(cloud, read_ply(binary), 0.0f);

  const PointTable ours = make_cloud(9, 4, false);
  for (const auto enc : {PlyEncoding::kAscii, PlyEncoding::kBinaryLittleEndian}) {
    const std::string path = (dir / "ours.ply").string();
    write_ply(path, ours, enc);
    pcl::PointCloud<pcl::PointXYZ> back;
    ASSERT_EQ(pcl::io::loadPLYFile(path, back), 0);
    ASSERT_EQ(back.size(), ours.size());
    EXPECT_EQ(back.width, 9u);  // PCL reads our obj_info num_cols / num_rows
    EXPECT_EQ(back.height, 4u);
    for (std::size_t i = 0; i < ours.size(); ++i) {
      if (!std::isnan(ours.xyz[i].x())) {
        EXPECT_EQ(back[i].getVector3fMap(), ours.xyz[i]) << i;
      }
    }
  }
}

TEST(PclInterop, MeshBothWays) {
  const auto dir = scratch_dir();
  pcl::PolygonMesh mesh;
  pcl::PointCloud<pcl::PointXYZ> vertices;
  for (int i = 0; i < 6; ++i) {
    vertices.push_back(
        pcl::PointXYZ(0.1f * static_cast<float>(i), static_cast<float>(i % 2), 1.0f));
  }
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  for (const auto& idx : {pcl::Indices{0, 1, 2}, pcl::Indices{1, 3, 4, 2}}) {
    pcl::Vertices v;
    v.vertices = idx;
    mesh.polygons.push_back(v);
  }
  const std::string path = (dir / "pcl_mesh.ply").string();
  ASSERT_EQ(pcl::io::savePLYFileBinary(path, mesh), 0);
  const Mesh m = read_ply_mesh(path);
  ASSERT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(m.vertices[5], vertices[5].getVector3fMap());
  ASSERT_EQ(m.triangles.size(), 3u);  // the quad fans into two triangles
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(1, 4, 2));

  const std::string ours = (dir / "ours_mesh.ply").string();
  write_ply_mesh(ours, m);
  pcl::PolygonMesh back;
  ASSERT_GT(pcl::io::loadPLYFile(ours, back), -1);
  ASSERT_EQ(back.polygons.size(), 3u);
  EXPECT_EQ(back.polygons[1].vertices, (pcl::Indices{1, 3, 4}));
  EXPECT_EQ(back.cloud.width * back.cloud.height, 6u);
}

}  // namespace
}  // namespace bathbench
