// libFuzzer target: the PLY reader, as a point cloud and as a mesh, on arbitrary bytes.
#include "datasets/io/cloud_io.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = bathbench::fuzz::scratch_dir() + "/input.ply";
  bathbench::fuzz::write_input(path, data, size);
  bathbench::fuzz::expect_clear_error(path, [&] {
    const bathbench::PointTable t = bathbench::read_ply(path);
    if (uint64_t{t.width} * t.height != t.size()) std::abort();
  });
  bathbench::fuzz::expect_clear_error(path, [&] {
    const bathbench::Mesh mesh = bathbench::read_ply_mesh(path);
    for (const Eigen::Vector3i& tri : mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        if (tri[k] < 0 || static_cast<std::size_t>(tri[k]) >= mesh.vertices.size()) std::abort();
      }
    }
  });
  return 0;
}
