// libFuzzer target: one ROS 2 sensor_msgs/msg/Image message (CDR) as the ROS 2 bag reader
// decodes every depth frame (datasets/recorded/ros2_bag.hpp), against a 64 x 48 camera.
#include "datasets/recorded/ros2_bag.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string where = "bag.db3";
  bathbench::CameraIntrinsics camera;
  camera.width = 64;
  camera.height = 48;
  camera.fx = camera.fy = 50.0;
  camera.cx = 32.0;
  camera.cy = 24.0;
  bathbench::fuzz::expect_clear_error(where, [&] {
    const bathbench::PointTable t =
        bathbench::decode_ros2_depth_image(data, size, camera, 0.001, where);
    if (t.width != 64 || t.height != 48 || t.size() != 64u * 48u) std::abort();
  });
  return 0;
}
