#pragma once
// Named 3D points per frame of a sequence (issue 18: skin markers, as the paper's reference [5]
// tracked the back with markers): `landmarks.json` beside sequence.json, format
// bathbench.landmarks/1 (datasets/FORMAT.md, Landmarks). Points are in the camera frame the
// clouds are in, metres; a marker may be missing from a frame (occluded).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace bathbench {

inline constexpr const char* kLandmarksFormat = "bathbench.landmarks/1";
inline constexpr const char* kLandmarksFile = "landmarks.json";
/// [m] a coordinate beyond this is refused: a file in millimetres that says "m" lands here.
inline constexpr double kLandmarkLimitM = 20.0;

using LandmarkFrame = std::map<std::string, Eigen::Vector3d>;  ///< name -> point [m]

struct Landmarks {
  std::vector<LandmarkFrame> frames;  ///< one per frame of the sequence; empty: none seen there
};

/// Reads and checks `path` for a sequence of `frame_count` frames; every problem throws
/// std::runtime_error "PATH: KEY: what" (not JSON, another format, a unit other than "m" or
/// "mm", a frame outside 0..frame_count-1 or given twice, a point not 3 finite numbers or
/// beyond kLandmarkLimitM). Millimetres are converted to metres.
Landmarks read_landmarks(const std::string& path, int frame_count);

/// The file's text for `landmarks` (unit "m"; frames without points left out), deterministic.
std::string landmarks_json(const Landmarks& landmarks);

}  // namespace bathbench
