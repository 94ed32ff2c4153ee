#pragma once
// Segmentation against ground truth (DESIGN.md metrics): the pixels the pipeline calls back
// against the pixels labelled back skin (label 2).
#include <cstdint>
#include <vector>

namespace bathbench {

struct SegmentationScore {
  int true_positive = 0, false_positive = 0, false_negative = 0;
  double precision = 0.0, recall = 0.0, iou = 0.0;  ///< 0..1 (0 when undefined)
};

/// `labels`: the frame's per-pixel labels; `predicted_back`: indices the pipeline calls back.
SegmentationScore score_segmentation(const std::vector<int32_t>& labels,
                                     const std::vector<int>& predicted_back);
/// Sums the counts of several frames and recomputes the ratios (micro average).
SegmentationScore pool_segmentation(const std::vector<SegmentationScore>& scores);

}  // namespace bathbench
