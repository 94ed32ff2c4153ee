#include "datasets/synthetic/spine_motion.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace bathbench {
namespace {

struct LevelRom {
  const char* name;
  double flexion_extension;  ///< combined flexion + extension [deg]
  double lateral_bend;       ///< to one side [deg]
  double axial_rotation;     ///< to one side [deg]
};

// Representative ranges of motion per level, White & Panjabi, "Clinical Biomechanics of the
// Spine", 2nd ed. (1990), Tables 2-7 (thoracic) and 2-9 (lumbar). The lumbar levels carry the
// most flexion per level (12-17 deg against 4-6 in the upper thorax), the thoracic levels nearly
// all the axial rotation (8-9 deg against 1-2 in the lumbar spine).
constexpr std::array<LevelRom, kSpineLevels> kRom{{
    {"T1-T2", 4, 6, 9},
    {"T2-T3", 4, 5, 8},
    {"T3-T4", 4, 5, 8},
    {"T4-T5", 4, 6, 8},
    {"T5-T6", 4, 6, 8},
    {"T6-T7", 5, 6, 8},
    {"T7-T8", 6, 6, 8},
    {"T8-T9", 6, 6, 7},
    {"T9-T10", 6, 6, 4},
    {"T10-T11", 9, 7, 2},
    {"T11-T12", 12, 9, 2},
    {"T12-L1", 12, 8, 2},
    {"L1-L2", 12, 6, 2},
    {"L2-L3", 14, 6, 2},
    {"L3-L4", 15, 8, 2},
    {"L4-L5", 16, 6, 2},
    {"L5-S1", 17, 3, 1},
}};

Eigen::Vector3d rom_sum(int first, int last) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int i = first; i <= last; ++i)
    s += Eigen::Vector3d(kRom[i].flexion_extension, kRom[i].lateral_bend, kRom[i].axial_rotation);
  return s;
}

constexpr double kDeg = M_PI / 180.0;

}  // namespace

int spine_level(const std::string& name) {
  for (int i = 0; i < kSpineLevels; ++i)
    if (name == kRom[i].name) return i;
  throw std::invalid_argument("unknown spine level '" + name + "'");
}

Eigen::Vector3d spine_share(int first, int last) {
  if (first < 0 || last >= kSpineLevels || first > last)
    throw std::invalid_argument("spine_share: bad level range");
  return rom_sum(first, last).cwiseQuotient(rom_sum(0, kSpineLevels - 1));
}

Eigen::Matrix3d spine_rotation(const Posture& p, const Eigen::Vector3d& share) {
  const Eigen::AngleAxisd flex(-p.flexion_deg * share.x() * kDeg, Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd bend(-p.lateral_bend_deg * share.y() * kDeg, Eigen::Vector3d::UnitZ());
  const Eigen::AngleAxisd twist(p.axial_twist_deg * share.z() * kDeg, Eigen::Vector3d::UnitY());
  return (flex * bend * twist).toRotationMatrix();
}

}  // namespace bathbench
