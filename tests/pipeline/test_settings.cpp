// The pipeline's settings (`bathbench plan --pipeline`, a suite's "pipeline"): every number has a
// declared range that is enforced with a message naming the key, and the defaults lie inside it.
#include <gtest/gtest.h>

#include "algorithms/pipeline/pipeline_settings.hpp"
#include "tests/registration/settings_ranges.hpp"

namespace bathbench {
namespace {

TEST(PipelineSettings, EveryNumberHasItsRangeEnforced) {
  ScenePipelineSettings settings;
  SettingsTable table = pipeline_settings_table(settings);  // throws if a default is outside
  EXPECT_GE(table.all().size(), 40u);
  test::expect_every_range_enforced(table);
}

TEST(PipelineSettings, NonsenseValuesAreRefused) {
  ScenePipelineSettings settings;
  SettingsTable table = pipeline_settings_table(settings);
  for (const char* bad : {"frame_step=0", "path.degree=0", "path.point_step_m=0",
                          "error.normal_tolerance_m=-1", "preprocess.outlier_k=0"}) {
    EXPECT_THROW(table.set_assignment(bad), std::invalid_argument) << bad;
  }
}

// Issue 12: every field a suite may want reaches its struct by name, enums included (the scene
// protocol used to be stuck on the bow path: `path.pattern` was not a key).
TEST(PipelineSettings, EnumsAndTheOnceMissingFieldsAreSettableByName) {
  ScenePipelineSettings settings;
  SettingsTable table = pipeline_settings_table(settings);
  EXPECT_EQ(table.find("path.pattern").default_value, "bow");
  EXPECT_EQ(table.find("path.region").default_value, "whole");
  table.set("path.pattern", "up-down");
  table.set("path.region", "upper-left");
  table.set("path.min_slice_points", "12");
  table.set("preprocess.outlier_min_neighbors", "5");
  table.set("segmentation.hip_percentile", "0.01");
  EXPECT_EQ(settings.path.pattern, PathPattern::kUpDown);
  EXPECT_EQ(settings.path.region, Region::kUpperLeft);
  EXPECT_EQ(settings.path.min_slice_points, 12);
  EXPECT_EQ(settings.preprocess.outlier_min_neighbors, 5);
  EXPECT_DOUBLE_EQ(settings.segmentation.hip_percentile, 0.01);
  EXPECT_EQ(table.find("path.pattern").get(), "up-down");
  try {
    table.set("path.pattern", "zigzag");
    ADD_FAILURE() << "accepted zigzag";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'path.pattern'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right-left|up-down|bow"), std::string::npos) << e.what();
  }
  EXPECT_EQ(settings.path.pattern, PathPattern::kUpDown);  // a refused value changes nothing
}

}  // namespace
}  // namespace bathbench
