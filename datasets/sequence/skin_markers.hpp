#pragma once
// Skin markers on the synthetic back (issue 18): fixed points of the body surface, as the
// markers of the paper's reference [5] were stuck on the skin, so that a generated folder has a
// landmarks.json and its landmark error can be checked against the ground truth.
#include <string>
#include <vector>

#include "datasets/sequence/landmarks.hpp"
#include "datasets/synthetic/body.hpp"

namespace bathbench {

/// A point on triangle `face` of the body mesh: p = (1 - u - v) A + u B + v C.
struct SkinMarker {
  std::string name;
  int face = -1;
  double u = 0.0, v = 0.0;
};

/// Three markers on the spine (upper, middle, lower) and one on each scapula, placed on the back
/// skin (label 2) of `start` (chair frame) at fixed fractions of the back's X-Y extent, where a
/// ray along -Z (from the camera's side) first meets it. A spot the ray misses has no marker.
std::vector<SkinMarker> place_skin_markers(const BodySurface& start);

/// Each marker's point on `mesh` (same triangles as the body's, first; any frame, metres).
LandmarkFrame marker_points(const std::vector<SkinMarker>& markers, const Mesh& mesh);

}  // namespace bathbench
