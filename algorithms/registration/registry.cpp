#include "algorithms/registration/registry.hpp"

#include <stdexcept>

namespace bathbench {

// One factory per backend file.
std::unique_ptr<Backend> make_paper_backend();
std::unique_ptr<Backend> make_3dcs_icp_backend();
std::unique_ptr<Backend> make_standard_cf_backend();
std::unique_ptr<Backend> make_icp_backend();
std::unique_ptr<Backend> make_fast_track_backend();
std::unique_ptr<Backend> make_pcl_p2plane_backend();
std::unique_ptr<Backend> make_pcl_gicp_backend();
std::unique_ptr<Backend> make_pcl_ndt_backend();
std::unique_ptr<Backend> make_o3d_ransac_icp_backend();
std::unique_ptr<Backend> make_o3d_fgr_icp_backend();
std::unique_ptr<Backend> make_o3d_p2plane_backend();
std::unique_ptr<Backend> make_regional_backend();
std::unique_ptr<Backend> make_nonrigid_graph_backend();
std::unique_ptr<Backend> make_exec_backend();

namespace {

std::vector<BackendEntry>& entries() {
  static std::vector<BackendEntry> all = {
      {"paper", make_paper_backend},
      {"3dcs_icp", make_3dcs_icp_backend},
      {"standard_cf", make_standard_cf_backend},
      {"icp", make_icp_backend},
      {"fast_track", make_fast_track_backend},
      {"pcl_p2plane", make_pcl_p2plane_backend},
      {"pcl_gicp", make_pcl_gicp_backend},
      {"pcl_ndt", make_pcl_ndt_backend},
      {"o3d_ransac_icp", make_o3d_ransac_icp_backend},
      {"o3d_fgr_icp", make_o3d_fgr_icp_backend},
      {"o3d_p2plane", make_o3d_p2plane_backend},
      {"regional", make_regional_backend},
      {"nonrigid_graph", make_nonrigid_graph_backend},
      {"exec", make_exec_backend},
  };
  return all;
}

}  // namespace

const std::vector<BackendEntry>& register_all() {
  return entries();
}

void register_backend(BackendEntry entry) {
  for (const auto& e : entries()) {
    if (e.name == entry.name) {
      throw std::invalid_argument("register_backend: '" + entry.name + "' is taken");
    }
  }
  entries().push_back(std::move(entry));
}

std::unique_ptr<Backend> make_backend(const std::string& name) {
  for (const auto& entry : register_all()) {
    if (entry.name == name) return entry.make();
  }
  std::string known;
  for (const auto& entry : register_all()) known += (known.empty() ? "" : ", ") + entry.name;
  throw std::invalid_argument("unknown backend '" + name + "' (known: " + known + ")");
}

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const auto& entry : register_all()) names.push_back(entry.name);
  return names;
}

}  // namespace bathbench
