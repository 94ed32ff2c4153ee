// A written frame opens in PCL's own reader with the ground-truth fields.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "datasets/sequence/sequence_folder.hpp"
#include "sequence_test_support.hpp"

namespace bathbench {
namespace {

TEST(SequencePcl, FramesOpenInPclWithLabelFaceUv) {
  const auto seq =
      test::ellipsoid_sequence(test::source_path("tests/sequence/data/still.json"), {"frames=2"});
  const std::filesystem::path dir = test::scratch_dir("pcl") / "seq";
  write_sequence(*seq, dir.string());
  const PointTable ours = seq->frame(1);
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "frames/000001.pcd").string(), blob), 0);
  EXPECT_EQ(blob.width, ours.width);
  EXPECT_EQ(blob.height, ours.height);
  std::vector<std::string> names;
  for (const auto& f : blob.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "label", "face", "u", "v"}));
  pcl::PointCloud<pcl::PointXYZL> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "frames/000001.pcd").string(), cloud), 0);
  ASSERT_EQ(cloud.size(), ours.size());
  EXPECT_FALSE(cloud.is_dense);
  int valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!std::isfinite(ours.xyz[i].z())) {
      EXPECT_FALSE(std::isfinite(cloud[i].z));
      continue;
    }
    ++valid;
    EXPECT_EQ(cloud[i].getVector3fMap(), ours.xyz[i]);
    EXPECT_EQ(static_cast<int32_t>(cloud[i].label), ours.label[i]);
  }
  EXPECT_GT(valid, 10000);
  pcl::PointCloud<pcl::PointXYZ> background;
  EXPECT_EQ(pcl::io::loadPCDFile((dir / "background.pcd").string(), background), 0);
}

}  // namespace
}  // namespace bathbench
