#include "bench/cli/cloud_convert.hpp"

#include <stdexcept>

#include "datasets/io/cloud_io.hpp"

namespace bathbench::cli {

LoadedCloud cloud_from_table(const PointTable& table) {
  LoadedCloud out;
  out.cloud.sensor_origin = table.sensor_origin;
  out.cloud.points.reserve(table.size());
  for (const auto& p : table.xyz) {
    if (p.allFinite()) {
      out.cloud.points.push_back(p);
    } else {
      ++out.dropped;
    }
  }
  return out;
}

LoadedCloud cloud_from_file(const std::string& path) {
  auto out = cloud_from_table(read_cloud(path));
  if (out.cloud.points.empty()) {
    throw std::runtime_error(path + ": no finite point (" + std::to_string(out.dropped) +
                             " NaN points)");
  }
  return out;
}

}  // namespace bathbench::cli
