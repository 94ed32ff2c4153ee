// The report step of `run` and `merge` (issue 6), called by write_run_outputs() after
// results.json and the tables are written: figures under out_dir/images/ and out_dir/report.html.
// The frames of a record are regenerated from its `sequence` (results.json holds no clouds).
#include "bench/harness/metrics.hpp"
#include "bench/harness/outputs.hpp"
#include "bench/harness/protocols.hpp"
#include "bench/harness/sequences.hpp"
#include "reports/html/run_report.hpp"

namespace bathbench::harness {
namespace {

SequenceSpec spec_of(const nlohmann::json& sequence) {
  SequenceSpec spec;
  if (sequence.contains("folder")) {
    spec.folder = sequence.at("folder").get<std::string>();
    return spec;
  }
  spec.scenario = sequence.at("scenario").get<std::string>();
  for (const auto& [key, value] : sequence.at("set").items()) {
    spec.set[key] = value.is_string() ? value.get<std::string>() : value.dump();
  }
  return spec;
}

std::optional<report::PairFrames> pair_frames(const nlohmann::json& record) {
  const auto sequence = open_sequence(spec_of(record.at("sequence")));
  const int i = record.at("source_frame").get<int>();
  const int j = record.at("target_frame").get<int>();
  const PointTable source = sequence->frame(i);
  const PointTable target = sequence->frame(j);
  report::PairFrames frames;
  frames.source = input_cloud(source).points;
  frames.target = input_cloud(target).points;
  const auto& info = sequence->info();
  frames.T_chair_camera = info.T_chair_camera;
  if (info.has_meshes && source.has_ground_truth()) {
    const auto truth = ground_truth_correspondences(source, sequence->mesh(i), sequence->mesh(j));
    for (std::size_t k = 0; k < truth.size(); ++k) {
      frames.truth_source.push_back(truth.source[k].cast<float>());
      frames.truth_target.push_back(truth.target[k].cast<float>());
    }
    // The body above the seat, for the Figure 9 analogue of the ground-truth labels.
    for (std::size_t k = 0; k < source.size(); ++k) {
      const auto& p = source.xyz[k];
      if (!p.allFinite() || (source.label[k] != kLabelBack && source.label[k] != kLabelBody)) {
        continue;
      }
      if ((info.T_chair_camera * p.cast<double>()).y() > 0.0) frames.body.push_back(p);
    }
  }
  return frames;
}

}  // namespace

void write_reports(const std::string& out_dir, const nlohmann::json& results) {
  report::write_run_report(out_dir, results, pair_frames);
}

}  // namespace bathbench::harness
