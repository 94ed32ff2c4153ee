#include "datasets/recorded/depth_image.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace bathbench {

PointTable deproject_depth(const DepthImageView& image, const CameraIntrinsics& c, double units_m,
                           const std::string& where) {
  const bool u16 = image.encoding == "mono16" || image.encoding == "16UC1";
  const bool f32 = image.encoding == "32FC1";
  if (!u16 && !f32) {
    throw std::runtime_error(where + ": encoding '" + image.encoding.substr(0, 32) +
                             "', expected 16UC1, mono16 (16-bit depth) or 32FC1 (metres)");
  }
  if (image.width != static_cast<std::uint32_t>(c.width) ||
      image.height != static_cast<std::uint32_t>(c.height)) {
    throw std::runtime_error(where + ": " + std::to_string(image.width) + " x " +
                             std::to_string(image.height) + ", camera_info says " +
                             std::to_string(c.width) + " x " + std::to_string(c.height));
  }
  const std::size_t w = image.width, h = image.height, step = image.step;
  const std::size_t pixel = u16 ? 2 : 4;
  if (step < pixel * w || image.bytes != step * h) {
    throw std::runtime_error(where + ": " + std::to_string(image.bytes) + " bytes do not fill " +
                             std::to_string(h) + " rows of step " + std::to_string(step));
  }
  PointTable t;
  t.width = static_cast<std::uint32_t>(w);
  t.height = static_cast<std::uint32_t>(h);
  t.xyz.resize(w * h);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* row = image.data + y * step;
    for (std::size_t x = 0; x < w; ++x) {
      std::uint8_t b[4];
      for (std::size_t k = 0; k < pixel; ++k) {  // to little-endian byte order
        b[k] = row[pixel * x + (image.big_endian ? pixel - 1 - k : k)];
      }
      double z = 0.0;
      if (u16) {
        z = static_cast<std::uint16_t>(b[0] | (b[1] << 8)) * units_m;  // 0: no depth
      } else {
        float f;
        std::memcpy(&f, b, 4);  // IEEE 754 binary32, as every platform bathbench builds on
        z = std::isfinite(f) ? f : 0.0;
      }
      Eigen::Vector3f& p = t.xyz[y * w + x];
      if (!(z > 0.0)) {
        p.setConstant(nan);
        continue;
      }
      p = Eigen::Vector3d((static_cast<double>(x) - c.cx) * z / c.fx,
                          (static_cast<double>(y) - c.cy) * z / c.fy, z)
              .cast<float>();
    }
  }
  return t;
}

void set_recorded_frames(SequenceInfo& info, const std::vector<double>& times,
                         const std::string& where) {
  if (times.empty()) throw std::runtime_error(where + ": no frames");
  info.frame_times_s.clear();
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i] - times.front();
    if (i > 0 && !(t > info.frame_times_s.back())) {
      throw std::runtime_error(where + ": frame " + std::to_string(i) +
                               "'s time does not increase");
    }
    info.frame_times_s.push_back(t);
  }
  info.frame_count = static_cast<int>(times.size());
  const double span = info.frame_times_s.back();
  info.fps = times.size() > 1 ? static_cast<double>(times.size() - 1) / span : 30.0;
  info.posture = "";
  info.has_meshes = false;
  info.has_background = false;
}

}  // namespace bathbench
