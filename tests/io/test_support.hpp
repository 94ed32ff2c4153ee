#pragma once
// Helpers for the io tests: a scratch folder per test and small clouds with known contents.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include "datasets/io/point_table.hpp"

namespace bathbench::test {

/// A fresh empty folder under the system temp dir, named after the running test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("bathbench_io_") + std::to_string(::getpid()) + "_" +
                     info->test_suite_name() + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// width x height points (height 1: unorganized), every 7th NaN, with or without ground truth.
inline PointTable make_cloud(uint32_t width, uint32_t height, bool truth, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> coord(-2.0f, 2.0f);
  std::uniform_real_distribution<float> bary(0.0f, 1.0f);
  PointTable t;
  t.width = width;
  t.height = height;
  t.sensor_origin = Eigen::Vector3f(0.1f, -0.25f, 1.5f);
  t.sensor_orientation = Eigen::Quaternionf(0.5f, 0.5f, -0.5f, 0.5f);
  const std::size_t n = std::size_t{width} * height;
  const float nan = std::nanf("");
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 7 == 3) {
      t.xyz.emplace_back(nan, nan, nan);
    } else {
      t.xyz.emplace_back(coord(rng), coord(rng), coord(rng) + 3.0f);
    }
    if (truth) {
      t.label.push_back(static_cast<int32_t>(i % 4));
      t.face.push_back(i % 5 == 0 ? -1 : static_cast<int32_t>(i * 13 % 100000));
      t.u.push_back(bary(rng));
      t.v.push_back(bary(rng));
    }
  }
  return t;
}

/// Same shape, same bits (NaN where NaN), same ground truth.
inline void expect_same(const PointTable& a, const PointTable& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.has_ground_truth(), b.has_ground_truth());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(a.xyz[i][k])) {
        ASSERT_TRUE(std::isnan(b.xyz[i][k])) << "point " << i;
      } else {
        ASSERT_EQ(a.xyz[i][k], b.xyz[i][k]) << "point " << i;
      }
    }
  }
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.face, b.face);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
}

/// The message of what `f` throws, "" when it throws nothing.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace bathbench::test
