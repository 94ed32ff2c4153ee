#include "reports/html/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "reports/html/viewer.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;

std::string text(const json& r, const char* key) {
  const auto it = r.find(key);
  return it != r.end() && it->is_string() ? it->get<std::string>() : "";
}

Points moved(const Points& p, const Eigen::Isometry3d& T) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  Points out;
  out.reserve(p.size());
  for (const auto& x : p) out.push_back(Tf * x);
  return out;
}

// The cell's record to draw: status ok, a transform, the median runtime (lower middle).
const json* representative(std::vector<const json*> runs) {
  runs.erase(std::remove_if(runs.begin(), runs.end(),
                            [](const json* r) {
                              return text(*r, "status") != "ok" ||
                                     !r->contains("T_target_source") ||
                                     !r->at("T_target_source").is_array();
                            }),
             runs.end());
  if (runs.empty()) return nullptr;
  std::stable_sort(runs.begin(), runs.end(), [](const json* a, const json* b) {
    return a->value("runtime_s", 0.0) < b->value("runtime_s", 0.0);
  });
  return runs[(runs.size() - 1) / 2];
}

struct PairToDraw {
  FigureLabel label;
  Points source, target;
  Eigen::Isometry3d T;
};

// The 3D view of one posture and subject: the target and each variant's aligned source.
void write_pair_viewer(const std::string& out_dir, const std::vector<PairToDraw>& pairs,
                       render::DataFrame frame) {
  // Okabe–Ito colours after the figures' blue, distinct from the target's red.
  static const render::Rgb kColors[] = {{30, 60, 230},   {230, 159, 0},  {0, 158, 115},
                                        {204, 121, 167}, {86, 180, 233}, {0, 0, 0}};
  ViewerScene v;
  const FigureLabel& l = pairs.front().label;
  v.title = "Alignment: " + l.posture + " · " + l.subject;
  v.caption =
      "Red: the target back (after motion). Other colours: the source back moved by each "
      "backend's estimate (the repeat with the median running time). Points thinned to "
      "at most " +
      std::to_string(kViewerMaxPoints) + " per layer.";
  v.frame = frame;
  v.clouds.push_back({"target", {220, 30, 30}, pairs.front().target});
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    v.clouds.push_back({"aligned source: " + pairs[k].label.backend, kColors[k % 6],
                        moved(pairs[k].source, pairs[k].T)});
  }
  write_viewer_scene(viewer_path(out_dir, "pair", {l.posture, l.subject, "", ""}), v);
}

}  // namespace

Eigen::Isometry3d transform_from_json(const json& m) {
  if (!m.is_array() || m.size() != 16) {
    throw std::invalid_argument("T_target_source: expected 16 numbers (row-major 4x4)");
  }
  Eigen::Matrix4d M;
  for (int k = 0; k < 16; ++k) {
    if (!m[k].is_number()) throw std::invalid_argument("T_target_source: not a number");
    M(k / 4, k % 4) = m[k].get<double>();
  }
  Eigen::Isometry3d T;
  T.matrix() = M;
  return T;
}

std::vector<FigureInfo> write_run_report(const std::string& out_dir, const json& results,
                                         const PairFramesFn& frames, const ReportOptions& options) {
  std::vector<FigureInfo> written;
  // Cells in the order of the runs: (posture, subject) -> variant -> records.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> variants;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const json*>> cells;
  if (results.contains("runs")) {
    for (const json& r : results.at("runs")) {
      if (text(r, "protocol") != "pair") continue;
      const std::pair<std::string, std::string> ps{text(r, "posture"), text(r, "subject")};
      std::string v = text(r, "variant");
      if (v.empty()) v = text(r, "backend");
      if (!variants.count(ps)) order.push_back(ps);
      auto& vs = variants[ps];
      if (std::find(vs.begin(), vs.end(), v) == vs.end()) vs.push_back(v);
      cells[{ps.first, ps.second, v}].push_back(&r);
    }
  }

  std::map<std::string, std::optional<PairFrames>> cache;  // by sequence and frame pair
  std::vector<std::string> notes;
  for (const auto& ps : order) {
    struct Drawn {
      FigureLabel label;
      Points at;  // error-map positions: s*_k
      std::vector<float> err_mm;
    };
    std::vector<Drawn> maps;
    std::vector<PairToDraw> pairs;
    FigureStyle style;
    bool body_drawn = false;
    for (const auto& v : variants[ps]) {
      const json* r = representative(cells[{ps.first, ps.second, v}]);
      if (!r) continue;
      const std::string key = r->value("sequence", json()).dump() + "#" +
                              r->value("source_frame", json()).dump() + ">" +
                              r->value("target_frame", json()).dump();
      if (!cache.count(key)) {
        // A sequence that cannot be had again (a folder gone since the run) costs its figures,
        // not the report: the page says which.
        try {
          cache[key] = frames(*r);
        } catch (const std::exception& e) {
          cache[key] = std::nullopt;
          notes.push_back("No figures for " + ps.first + " · " + ps.second + ": " + e.what());
        }
      }
      const std::optional<PairFrames>& f = cache[key];
      if (!f) continue;
      // Everything drawn in the chair frame when the caller gives it: T' = C T C⁻¹.
      const Eigen::Isometry3d C = f->T_chair_camera.value_or(Eigen::Isometry3d::Identity());
      style.frame = f->T_chair_camera ? render::DataFrame::chair : render::DataFrame::camera;
      const Eigen::Isometry3d T = C * transform_from_json(r->at("T_target_source")) * C.inverse();
      if (!body_drawn && !f->body.empty()) {
        const FigureLabel who{ps.first, ps.second, "",
                              "Source frame " + r->value("source_frame", json(0)).dump() + "."};
        written.push_back(write_back_figure(figure_path(out_dir, "back", who), moved(f->body, C),
                                            moved(f->source, C), render::View::back, who, style,
                                            true));
        body_drawn = true;
      }
      const FigureLabel label{
          ps.first, ps.second, v,
          "Repeat " + r->value("repeat", json(0)).dump() + " (median running time of the cell)."};
      pairs.push_back({label, moved(f->source, C), moved(f->target, C), T});
      if (!f->truth_source.empty() && f->truth_source.size() == f->truth_target.size()) {
        Drawn d{label, moved(f->truth_target, C), {}};
        const Points s = moved(f->truth_source, C);
        const Eigen::Isometry3f Tf = T.cast<float>();
        for (std::size_t k = 0; k < s.size(); ++k) {
          d.err_mm.push_back(1000.0f * (Tf * s[k] - d.at[k]).norm());
        }
        maps.push_back(std::move(d));
      }
    }
    // One colour range for every variant of this posture and subject, so colours compare: 0 to
    // the largest of the backends' 95th percentiles, rounded up to a nice step (a robust top: a
    // few far points do not wash out the rest; larger values show as the top colour).
    constexpr const char* kShared =
        " The colour range is shared by the backends of this posture and subject: 0 to the "
        "largest of their 95th percentiles, rounded up.";
    float residual_hi = 0.0f;
    for (const auto& p : pairs) {
      residual_hi = std::max(residual_hi,
                             error_scale_top_mm(alignment_residuals_mm(p.source, p.target, p.T)));
    }
    if (!pairs.empty()) write_pair_viewer(out_dir, pairs, style.frame);
    for (auto& p : pairs) {
      p.label.note += kShared;
      written.push_back(write_pair_figure(figure_path(out_dir, "pair", p.label), p.source, p.target,
                                          p.T, render::View::back_and_side, p.label, style,
                                          ErrorRange{0.0f, residual_hi}));
    }
    float hi = 0.0f;
    for (const auto& d : maps) hi = std::max(hi, error_scale_top_mm(d.err_mm));
    for (auto& d : maps) {
      d.label.note += kShared;
      written.push_back(write_error_figure(figure_path(out_dir, "error", d.label), d.at, d.err_mm,
                                           render::View::back, d.label, style,
                                           ErrorRange{0.0f, hi}));
    }
  }
  ReportOptions o = options;
  o.notes.insert(o.notes.end(), notes.begin(), notes.end());
  write_report_html(out_dir, results, o);
  return written;
}

}  // namespace bathbench::report
