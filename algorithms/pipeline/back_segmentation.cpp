#include "algorithms/pipeline/back_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "algorithms/pipeline/regions.hpp"

namespace bathbench {

namespace {

struct SliceTorso {
  bool found = false;
  double x_min = 0.0, x_max = 0.0;
  int i_min = -1, i_max = -1;  // point indices at the extremes
  double x_median = 0.0;
  double width() const { return found ? x_max - x_min : 0.0; }
};

int find_root(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

// Connected components of the slice's occupied (x, z) cells (8-connected); returns the
// component id per point of `members`.
std::vector<int> components_xz(const std::vector<Eigen::Vector3f>& pts,
                               const std::vector<int>& members, double cell, int& n_comp) {
  std::unordered_map<int64_t, int> cell_id;
  std::vector<int> point_cell(members.size());
  std::vector<std::pair<int, int>> cells;
  auto key = [](int ix, int iz) { return (static_cast<int64_t>(ix) << 32) ^ (iz & 0xffffffffLL); };
  for (std::size_t m = 0; m < members.size(); ++m) {
    const Eigen::Vector3f& p = pts[members[m]];
    const int ix = static_cast<int>(std::floor(p.x() / cell));
    const int iz = static_cast<int>(std::floor(p.z() / cell));
    auto [it, inserted] = cell_id.emplace(key(ix, iz), static_cast<int>(cells.size()));
    if (inserted) cells.emplace_back(ix, iz);
    point_cell[m] = it->second;
  }
  std::vector<int> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cell_id.find(key(cells[c].first + dx, cells[c].second + dz));
        if (it == cell_id.end()) continue;
        const int a = find_root(parent, static_cast<int>(c)), b = find_root(parent, it->second);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
  std::unordered_map<int, int> root_id;
  std::vector<int> comp(members.size());
  for (std::size_t m = 0; m < members.size(); ++m) {
    const int root = find_root(parent, point_cell[m]);
    auto [it, inserted] = root_id.emplace(root, static_cast<int>(root_id.size()));
    comp[m] = it->second;
  }
  n_comp = static_cast<int>(root_id.size());
  return comp;
}

// The torso in one slice: the biggest component spanning x_ref, else the one nearest to it.
SliceTorso torso_in_slice(const std::vector<Eigen::Vector3f>& pts, const std::vector<int>& members,
                          double cell, double bin, double rise, double drop, double reach,
                          double x_ref, std::vector<uint8_t>& torso, std::vector<float>& facing) {
  SliceTorso out;
  if (members.empty()) return out;
  int n_comp = 0;
  const std::vector<int> comp = components_xz(pts, members, cell, n_comp);
  std::vector<int> count(n_comp, 0);
  std::vector<double> lo(n_comp, std::numeric_limits<double>::infinity());
  std::vector<double> hi(n_comp, -std::numeric_limits<double>::infinity());
  for (std::size_t m = 0; m < members.size(); ++m) {
    const double x = pts[members[m]].x();
    ++count[comp[m]];
    lo[comp[m]] = std::min(lo[comp[m]], x);
    hi[comp[m]] = std::max(hi[comp[m]], x);
  }
  // The largest component centred near x_ref (an arm, even one swung across, is smaller).
  std::vector<double> sum_x(n_comp, 0.0);
  for (std::size_t m = 0; m < members.size(); ++m) sum_x[comp[m]] += pts[members[m]].x();
  int best = -1;
  for (int c = 0; c < n_comp; ++c)
    if (std::abs(sum_x[c] / count[c] - x_ref) <= reach && (best < 0 || count[c] > count[best]))
      best = c;
  if (best < 0) return out;
  // The component's depth profile (upper envelope of z in x bins); walking out from x_ref, the
  // torso ends at a valley on its flank (flank_drop below the highest point passed so far) after
  // which the profile rises again by valley_rise: an arm beside it (or swung behind it).
  const double x0 = lo[best];
  const int n_bins = static_cast<int>((hi[best] - x0) / bin) + 1;
  std::vector<double> env(n_bins, -std::numeric_limits<double>::infinity());
  for (std::size_t m = 0; m < members.size(); ++m)
    if (comp[m] == best) {
      const int b = std::min(n_bins - 1, static_cast<int>((pts[members[m]].x() - x0) / bin));
      env[b] = std::max(env[b], static_cast<double>(pts[members[m]].z()));
    }
  const int b_ref = std::clamp(static_cast<int>((x_ref - x0) / bin), 0, n_bins - 1);
  auto walk = [&](int dir) {
    int b_min = b_ref;
    double z_min = std::numeric_limits<double>::infinity();
    double z_peak = -std::numeric_limits<double>::infinity();  // highest so far on this walk
    for (int b = b_ref; b >= 0 && b < n_bins; b += dir) {
      if (!std::isfinite(env[b])) continue;
      if (env[b] > z_peak && !(z_min < z_peak - drop)) z_peak = env[b], z_min = env[b], b_min = b;
      if (env[b] < z_min) z_min = env[b], b_min = b;
      if (env[b] > z_min + rise && z_min < z_peak - drop) return b_min;
    }
    return dir > 0 ? n_bins - 1 : 0;
  };
  const double cut_lo = x0 + walk(-1) * bin, cut_hi = x0 + (walk(+1) + 1) * bin;
  out.found = true;
  out.x_min = std::numeric_limits<double>::infinity();
  out.x_max = -std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < members.size(); ++m) {
    if (comp[m] != best) continue;
    const int i = members[m];
    if (pts[i].x() < cut_lo || pts[i].x() >= cut_hi) continue;
    if (pts[i].x() < out.x_min) out.x_min = pts[i].x(), out.i_min = i;
    if (pts[i].x() > out.x_max) out.x_max = pts[i].x(), out.i_max = i;
  }
  std::vector<double> xs;
  for (std::size_t m = 0; m < members.size(); ++m) {
    if (comp[m] != best) continue;
    const int i = members[m];
    if (pts[i].x() < cut_lo || pts[i].x() >= cut_hi) continue;
    torso[i] = 1;
    xs.push_back(pts[i].x());
    // n_z of the profile z(x) at the point: 1 / sqrt(1 + (dz/dx)^2).
    const int b = std::min(n_bins - 1, static_cast<int>((pts[i].x() - x0) / bin));
    const int b0 = b > 0 && std::isfinite(env[b - 1]) ? b - 1 : b;
    const int b1 = b + 1 < n_bins && std::isfinite(env[b + 1]) ? b + 1 : b;
    const double slope = b1 > b0 ? (env[b1] - env[b0]) / ((b1 - b0) * bin) : 0.0;
    facing[i] = static_cast<float>(1.0 / std::sqrt(1.0 + slope * slope));
  }
  std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
  out.x_median = xs[xs.size() / 2];
  return out;
}

// x of the hull side through a (hip) and b (shoulder) at height y, held constant outside.
double side_x(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double y) {
  if (std::abs(b.y() - a.y()) < 1e-9 || y <= a.y()) return a.x();
  if (y >= b.y()) return b.x();
  return a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
}

}  // namespace

BackSegmentation segment_back(const std::vector<Eigen::Vector3f>& pts,
                              const SegmentationSettings& s) {
  if (!(s.slice_m > 0.0) || !(s.gap_m > 0.0))
    throw std::invalid_argument("segmentation: slice_m and gap_m must be > 0");
  BackSegmentation out;
  const std::size_t n = pts.size();
  out.torso.assign(n, 0);
  out.back.assign(n, 0);
  out.quadrant.assign(n, -1);
  if (n < 200) {
    out.status = "too few body points (" + std::to_string(n) + ")";
    return out;
  }
  BackLandmarks& L = out.landmarks;

  // Hip baseline y_hip: a robust minimum of the body's height.
  std::vector<float> ys;
  ys.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (pts[i].y() >= s.seat_level_m) ys.push_back(pts[i].y());
  if (ys.size() < 200) {
    out.status = "too few body points above the seat";
    return out;
  }
  const std::size_t q =
      std::min(ys.size() - 1, static_cast<std::size_t>(s.hip_percentile * ys.size()));
  std::nth_element(ys.begin(), ys.begin() + q, ys.end());
  L.y_hip = ys[q] + s.hip_offset_m;

  // Horizontal slices above y_hip.
  double y_top = -std::numeric_limits<double>::infinity();
  for (const auto& p : pts) y_top = std::max(y_top, static_cast<double>(p.y()));
  const int n_slices = static_cast<int>(std::floor((y_top - L.y_hip) / s.slice_m)) + 1;
  if (n_slices < 10) {
    out.status = "body shorter than 10 slices";
    return out;
  }
  std::vector<std::vector<int>> slices(n_slices);
  for (std::size_t i = 0; i < n; ++i) {
    const double dy = pts[i].y() - L.y_hip;
    if (dy < 0.0) continue;
    slices[std::min(n_slices - 1, static_cast<int>(dy / s.slice_m))].push_back(static_cast<int>(i));
  }
  auto slice_y = [&](int k) { return L.y_hip + (k + 0.5) * s.slice_m; };
  auto slice_of = [&](double y) {
    return std::clamp(static_cast<int>((y - L.y_hip) / s.slice_m), 0, n_slices - 1);
  };

  // The body's centre from the hip band: the median x there.
  std::vector<float> xs;
  for (int k = 0; k < n_slices && slice_y(k) < L.y_hip + s.hip_band_m; ++k)
    for (int i : slices[k]) xs.push_back(pts[i].x());
  if (xs.empty()) {
    out.status = "no points in the hip band";
    return out;
  }
  std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
  double x_ref = xs[xs.size() / 2];

  // Torso per slice, bottom-up, following the torso's centre.
  std::vector<float> facing(n, 0.0f);
  std::vector<SliceTorso> torso(n_slices);
  for (int k = 0; k < n_slices; ++k) {
    torso[k] = torso_in_slice(pts, slices[k], s.gap_m, s.profile_bin_m, s.valley_rise_m,
                              s.flank_drop_m, s.centre_reach_m, x_ref, out.torso, facing);
    if (torso[k].found) x_ref = 0.7 * x_ref + 0.3 * torso[k].x_median;
  }
  std::vector<double> width(n_slices);
  for (int k = 0; k < n_slices; ++k) {
    const double a = torso[std::max(0, k - 1)].width(), b = torso[k].width();
    const double c = torso[std::min(n_slices - 1, k + 1)].width();
    width[k] = std::max(std::min(a, b), std::min(std::max(a, b), c));  // median of three
  }

  // Waist line: the thinnest slice in [y_hip + 200 mm, y_hip + 400 mm].
  int k_waist = -1;
  for (int k = 0; k < n_slices; ++k) {
    const double dy = slice_y(k) - L.y_hip;
    if (dy < s.waist_low_m || dy > s.waist_high_m || !torso[k].found) continue;
    if (k_waist < 0 || width[k] < width[k_waist]) k_waist = k;
  }
  if (k_waist < 0) {
    out.status = "no torso in the waist band";
    return out;
  }
  L.y_waist = slice_y(k_waist);
  L.waist_width_m = width[k_waist];

  // Neck: the first slice above min_torso_height narrower than neck_ratio * waist width.
  int k_neck = n_slices;
  for (int k = 0; k < n_slices; ++k) {
    if (slice_y(k) - L.y_hip < s.min_torso_height_m) continue;
    if (width[k] < s.neck_ratio * L.waist_width_m) {
      k_neck = k;
      break;
    }
  }
  L.y_neck = L.y_hip + k_neck * s.slice_m;

  // Shoulder line: the highest slice below the neck that is nearly as wide as the upper trunk.
  double w_upper = 0.0;
  for (int k = k_waist; k < k_neck; ++k) w_upper = std::max(w_upper, width[k]);
  int k_sh = -1;
  for (int k = k_neck - 1; k > k_waist; --k)
    if (torso[k].found && width[k] >= s.shoulder_ratio * w_upper) {
      k_sh = k;
      break;
    }
  if (k_sh < 0) {
    out.status = "no shoulder line found";
    return out;
  }
  L.y_shoulder = slice_y(k_sh);
  L.shoulder_left = {torso[k_sh].x_min, pts[torso[k_sh].i_min].y()};
  L.shoulder_right = {torso[k_sh].x_max, pts[torso[k_sh].i_max].y()};

  // Hip points: extreme x of the torso in the band above y_hip.
  int i_lh = -1, i_rh = -1;
  for (int k = 0; k < n_slices && slice_y(k) < L.y_hip + s.hip_band_m; ++k) {
    if (!torso[k].found) continue;
    if (i_lh < 0 || pts[torso[k].i_min].x() < pts[i_lh].x()) i_lh = torso[k].i_min;
    if (i_rh < 0 || pts[torso[k].i_max].x() > pts[i_rh].x()) i_rh = torso[k].i_max;
  }
  L.hip_left = {pts[i_lh].x(), pts[i_lh].y()};
  L.hip_right = {pts[i_rh].x(), pts[i_rh].y()};

  // Eq. (14): the spine line between the shoulder and hip centres.
  L.x_centre_shoulder = 0.5 * (L.shoulder_right.x() + L.shoulder_left.x());
  L.x_centre_hip = 0.5 * (L.hip_right.x() + L.hip_left.x());
  L.x_centre = 0.5 * (L.x_centre_hip + L.x_centre_shoulder);

  // The back: torso points inside the hull of the four points, between y_hip and y_sh.
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.torso[i]) continue;
    const double x = pts[i].x(), y = pts[i].y();
    if (y > L.y_shoulder) out.torso[i] = y < L.y_neck ? out.torso[i] : 0;  // head is not torso
    if (y < L.y_hip + s.back_start_above_hip_m || y > L.y_shoulder) continue;
    if (facing[i] < s.min_facing) continue;
    // Posterior axillary lines: a share of the slice's torso half-width about its centre.
    const SliceTorso& st = torso[slice_of(y)];
    if (std::abs(x - 0.5 * (st.x_min + st.x_max)) > 0.5 * s.lateral_share * st.width()) continue;
    const double xl = side_x(L.hip_left, L.shoulder_left, y) + s.hull_inset_m;
    const double xr = side_x(L.hip_right, L.shoulder_right, y) - s.hull_inset_m;
    if (x < xl || x > xr) continue;
    out.back[i] = 1;
    out.quadrant[i] = static_cast<int8_t>(quadrant_of(x, y, L.x_centre, L.y_waist));
    ++out.n_back;
  }
  out.ok = out.n_back > 0;
  out.status = out.ok ? "ok" : "empty back region";
  return out;
}

}  // namespace bathbench
