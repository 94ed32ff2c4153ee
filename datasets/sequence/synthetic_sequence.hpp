#pragma once
// A synthetic posture sequence generated lazily in memory from a scenario (issue 3): the body
// posed at each frame's time, the bath scene, the D455 rasterized and its noise applied. Frame i
// depends only on the scenario and i (its noise seed is stream_seed(seed, i)), so it is the same
// whether or not other frames were generated.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "datasets/sequence/bath_scene.hpp"
#include "datasets/sequence/scenario.hpp"
#include "datasets/sequence/sequence.hpp"
#include "datasets/sequence/skin_markers.hpp"

namespace bathbench {

/// The generator's version, recorded in sequence.json (generator.version).
inline constexpr const char* kSyntheticGeneratorVersion = "bathbench-synthetic/1";

class SyntheticSequence final : public SequenceSource {
 public:
  /// `body` poses the subject; scenario.body and scenario.subject are recorded as given.
  SyntheticSequence(Scenario scenario, std::unique_ptr<Body> body);

  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int index) const override;
  /// Camera frame: body triangles, then the scene's, then the occluder's (when enabled).
  Mesh mesh(int index) const override;
  std::optional<PointTable> background() const override;  ///< the empty chair, same camera
  /// The share of the back the robot hides in frame `index`: back pixels of the noise-free
  /// rendering without the occluder that show an occluder triangle once it is drawn; exactly 0
  /// without the occluder.
  std::optional<double> occluded_back_share(int index) const override;

  /// The skin markers' points in frame `index` (camera frame, m): what `generate` writes into
  /// landmarks.json. Not landmarks(): a scenario run in memory keeps its records as they were.
  LandmarkFrame skin_landmarks(int index) const {
    return marker_points(markers_, posed_mesh(index));
  }
  const std::vector<SkinMarker>& skin_markers() const { return markers_; }

  const Scenario& scenario() const { return scenario_; }
  int body_triangle_count() const { return body_triangles_; }
  /// Label per triangle of the combined mesh (the same in every frame): body, scene, occluder.
  const std::vector<int32_t>& triangle_labels() const { return labels_; }

 private:
  Mesh posed_mesh(int index) const;  // camera frame

  Scenario scenario_;
  std::unique_ptr<Body> body_;
  SceneMesh scene_;             // chair frame
  BackExtent back_extent_;      // where the occluder's brush goes (start posture)
  int occluder_triangles_ = 0;  // after the scene's in the combined mesh
  SequenceInfo info_;
  int body_triangles_ = 0;
  std::vector<int32_t> labels_;
  std::vector<SkinMarker> markers_;  // placed on the start posture
  mutable std::mutex cache_mutex_;   // the last posed mesh: frame(i) then mesh(i) poses once
  mutable int cached_index_ = -1;
  mutable Mesh cached_mesh_;
};

/// Loads the scenario (with `key=value` overrides) and makes its body (make_body).
std::unique_ptr<SyntheticSequence> make_synthetic_sequence(
    const std::string& scenario_path, const std::vector<std::string>& overrides = {});

}  // namespace bathbench
