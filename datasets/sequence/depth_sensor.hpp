#pragma once
// The D455's depth errors applied to a rendered image: Gaussian depth noise along each pixel's
// ray with sigma_z = z^2 sigma_d / (f B) (stereo disparity noise), depth steps, the near/far
// limits, random dropouts and flying pixels (mixed depths) at depth edges.
#include <cstdint>
#include <vector>

#include "datasets/io/point_table.hpp"
#include "datasets/sequence/rasterizer.hpp"
#include "datasets/sequence/scenario.hpp"

namespace bathbench {

/// sigma_z [m] at depth z [m], f = fx [px].
double depth_sigma_m(double z_m, const CameraIntrinsics& camera, const DepthNoiseSettings& noise);

/// An organized cloud (width x height) with ground truth: x y z in the camera frame (NaN where
/// there is no depth), label (from `triangle_label`), face, u, v of the noiseless surface point.
/// Flying pixels get label 0, face -1, u = v = 0. All draws come from one std::mt19937_64
/// seeded with `seed`, in pixel order, a fixed number of draws per pixel.
PointTable simulate_depth_sensor(const RasterImage& image,
                                 const std::vector<int32_t>& triangle_label,
                                 const CameraIntrinsics& camera, const DepthNoiseSettings& noise,
                                 uint64_t seed);

/// A well-mixed 64-bit seed for stream `stream` of a scenario seed (SplitMix64).
uint64_t stream_seed(uint64_t seed, uint64_t stream);

}  // namespace bathbench
