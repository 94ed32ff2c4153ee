#pragma once
// From stored point tables to the clouds that registration takes: NaN points are dropped and
// counted.
#include <string>

#include "algorithms/cloud.hpp"
#include "datasets/io/point_table.hpp"

namespace bathbench::cli {

struct LoadedCloud {
  Cloud cloud;
  std::size_t dropped = 0;  ///< non-finite points left out
};

LoadedCloud cloud_from_table(const PointTable& table);
/// Reads a .pcd/.ply; throws naming the file when it has no finite point.
LoadedCloud cloud_from_file(const std::string& path);

}  // namespace bathbench::cli
