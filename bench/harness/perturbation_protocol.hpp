#pragma once
// The `perturbation` protocol (issue 13; bench/harness/README.md, "perturbation"): how far from
// the answer a backend may start and still find it. The pair protocol's pair (first frame onto
// the last, ground-truth back points) is registered from the best rigid transform moved by a
// rotation of every grid angle about a random axis through the source's centroid, then a shift
// of every grid offset along a random direction (both uniform on the sphere, `draws` seeded
// draws per grid cell). A run succeeds when its ground-truth RMSE is within the rigid floor plus
// the margin; it has returned when it is within the margin of where the backend ends when
// started at the answer itself (`home_rmse_mm`: one extra registration per cell). One record per draw; the `identity` baseline keeps the perturbed start (doing
// nothing), the `rigid_oracle` returns the answer (the best possible).
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/harness/protocols.hpp"

namespace bathbench::harness {

/// The start of one draw: `T_best` moved by `angle_deg` about a random axis through `centre`
/// (a point of the target frame) and by `offset_mm` along a random direction. The same
/// (seed, angle index, offset index, draw) gives the same start on every machine.
Eigen::Isometry3d perturbed_start(const Eigen::Isometry3d& T_best, const Eigen::Vector3d& centre,
                                  double angle_deg, double offset_mm, int seed, int angle_index,
                                  int offset_index, int draw);

/// Records for every angle x offset x draw of the suite's perturbation options; "repeat" counts
/// them in that order (angles outermost).
std::vector<nlohmann::json> run_perturbation(const ProtocolContext& context);

}  // namespace bathbench::harness
