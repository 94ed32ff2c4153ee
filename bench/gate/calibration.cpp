#include "bench/gate/calibration.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "reports/results/statistics.hpp"

namespace bathbench::gate {
namespace {

using Point = std::array<double, 3>;

constexpr int kPoints = 6000;
constexpr int kIterations = 3;
constexpr double kVoxel = 0.01;  // [m]

std::int64_t cell_of(double v) {
  return static_cast<std::int64_t>(std::floor(v / kVoxel));
}

std::int64_t key_of(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
}

// A 40 x 50 cm wavy sheet (a back-sized patch), and the same points moved a little.
void make_clouds(std::vector<Point>& target, std::vector<Point>& source) {
  std::mt19937_64 rng(20260613);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.001);
  for (int i = 0; i < kPoints; ++i) {
    const double x = 0.4 * u(rng), y = 0.5 * u(rng);
    const double z = 0.8 + 0.02 * std::sin(12.0 * x) * std::cos(9.0 * y);
    target.push_back({x, y, z});
    source.push_back({x + 0.004 + noise(rng), y - 0.003 + noise(rng), z + noise(rng)});
  }
}

std::uint64_t workload(const std::vector<Point>& target, const std::vector<Point>& source) {
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int i = 0; i < kPoints; ++i) {
    const Point& p = target[i];
    grid[key_of(cell_of(p[0]), cell_of(p[1]), cell_of(p[2]))].push_back(i);
  }
  std::uint64_t checksum = 0;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    std::array<double, 9> covariance{};
    const double shift = 0.001 * iteration;
    for (const Point& s : source) {
      const Point q{s[0] - shift, s[1], s[2]};
      int best = -1;
      double best_d2 = 1e300;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it =
                grid.find(key_of(cell_of(q[0]) + dx, cell_of(q[1]) + dy, cell_of(q[2]) + dz));
            if (it == grid.end()) continue;
            for (int j : it->second) {
              const Point& t = target[j];
              const double d2 = (t[0] - q[0]) * (t[0] - q[0]) + (t[1] - q[1]) * (t[1] - q[1]) +
                                (t[2] - q[2]) * (t[2] - q[2]);
              if (d2 < best_d2) best_d2 = d2, best = j;
            }
          }
        }
      }
      if (best < 0) continue;
      checksum += static_cast<std::uint64_t>(best);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) covariance[3 * r + c] += q[r] * target[best][c];
      }
    }
    checksum ^= static_cast<std::uint64_t>(std::llround(covariance[4] * 1e3));
  }
  return checksum;
}

}  // namespace

CalibrationResult run_calibration(int repeats) {
  if (repeats < 1) throw std::invalid_argument("run_calibration: repeats must be >= 1");
  std::vector<Point> target, source;
  make_clouds(target, source);
  CalibrationResult result;
  result.repeats = repeats;
  result.checksum = workload(target, source);  // warm-up
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::uint64_t checksum = workload(target, source);
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (checksum != result.checksum) throw std::runtime_error("calibration: checksum changed");
  }
  result.median_s = results::finite_median(times);
  result.min_s = *std::min_element(times.begin(), times.end());
  result.max_s = *std::max_element(times.begin(), times.end());
  return result;
}

nlohmann::json to_json(const CalibrationResult& r) {
  return {{"workload", "gate/calibration: voxel-hash NN + covariance, 6000 points x 3"},
          {"median_s", r.median_s},
          {"min_s", r.min_s},
          {"max_s", r.max_s},
          {"repeats", r.repeats},
          {"checksum", r.checksum}};
}

}  // namespace bathbench::gate
