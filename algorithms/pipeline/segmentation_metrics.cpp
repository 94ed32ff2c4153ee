#include "algorithms/pipeline/segmentation_metrics.hpp"

#include <stdexcept>

#include "datasets/io/point_table.hpp"

namespace bathbench {

namespace {
void finish(SegmentationScore& s) {
  const int pred = s.true_positive + s.false_positive;
  const int truth = s.true_positive + s.false_negative;
  const int uni = s.true_positive + s.false_positive + s.false_negative;
  s.precision = pred > 0 ? static_cast<double>(s.true_positive) / pred : 0.0;
  s.recall = truth > 0 ? static_cast<double>(s.true_positive) / truth : 0.0;
  s.iou = uni > 0 ? static_cast<double>(s.true_positive) / uni : 0.0;
}
}  // namespace

SegmentationScore score_segmentation(const std::vector<int32_t>& labels,
                                     const std::vector<int>& predicted_back) {
  SegmentationScore s;
  std::vector<char> predicted(labels.size(), 0);
  for (int i : predicted_back) {
    if (i < 0 || i >= static_cast<int>(labels.size()))
      throw std::invalid_argument("score_segmentation: index out of range");
    predicted[i] = 1;
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const bool truth = labels[i] == kLabelBack;
    if (predicted[i] && truth)
      ++s.true_positive;
    else if (predicted[i])
      ++s.false_positive;
    else if (truth)
      ++s.false_negative;
  }
  finish(s);
  return s;
}

SegmentationScore pool_segmentation(const std::vector<SegmentationScore>& scores) {
  SegmentationScore p;
  for (const auto& s : scores) {
    p.true_positive += s.true_positive;
    p.false_positive += s.false_positive;
    p.false_negative += s.false_negative;
  }
  finish(p);
  return p;
}

}  // namespace bathbench
