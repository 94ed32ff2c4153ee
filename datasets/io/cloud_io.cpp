#include "datasets/io/cloud_io.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace bathbench {

PointTable read_cloud(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "pcd") return read_pcd(path);
  if (ext == "ply") return read_ply(path);
  throw std::runtime_error(path + ": unknown point cloud extension (expected .pcd or .ply)");
}

}  // namespace bathbench
