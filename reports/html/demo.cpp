#include "reports/html/demo.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <random>

#include "datasets/io/atomic_file.hpp"
#include "reports/html/figures.hpp"
#include "reports/html/report_html.hpp"
#include "reports/html/run_report.hpp"

namespace bathbench::report {
namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

// Camera frame (x right, y down, z forward); the back faces the camera 1 m away. The sheet bends
// away from the camera at the sides and has a shallow spine groove.
Eigen::Vector3f back_point(float x, float y) {
  const float z = 1.0f + 1.2f * x * x + 0.15f * y * y - 0.006f * std::exp(-x * x / 0.0008f);
  return {x, y, z};
}

struct Body {
  Points back, body;
};

Body make_body(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> ux(-0.19f, 0.19f), uy(-0.28f, 0.26f), u01(0.0f, 1.0f);
  Body b;
  for (int i = 0; i < n; ++i) b.back.push_back(back_point(ux(rng), uy(rng)));
  b.body = b.back;
  // Arms: vertical strips beside the back, a little nearer the camera; head: a disc above.
  for (int i = 0; i < n / 4; ++i) {
    const float side = i % 2 ? 1.0f : -1.0f;
    const float y = -0.25f + 0.5f * u01(rng), a = u01(rng) * static_cast<float>(kPi);
    b.body.emplace_back(side * (0.23f + 0.04f * std::sin(a)), y, 0.98f + 0.04f * std::cos(a));
  }
  for (int i = 0; i < n / 6; ++i) {
    const float r = 0.08f * std::sqrt(u01(rng)), a = 2.0f * static_cast<float>(kPi) * u01(rng);
    b.body.emplace_back(r * std::cos(a), -0.42f + 1.2f * r * std::sin(a), 1.02f);
  }
  return b;
}

// The true motion of a posture: a rotation about a point near the hips plus a bend for arch.
Eigen::Isometry3d posture_motion(const std::string& posture) {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double deg = 8.0;
  if (posture == "twist") axis = Eigen::Vector3d::UnitY(), deg = 10.0;
  if (posture == "arch") axis = Eigen::Vector3d::UnitX(), deg = 7.0;
  if (posture == "arm_swing") axis = Eigen::Vector3d(0.2, 1.0, 0.1).normalized(), deg = 3.0;
  const Eigen::Vector3d pivot(0.0, 0.3, 1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(pivot).rotate(Eigen::AngleAxisd(deg * kPi / 180.0, axis)).translate(-pivot);
  T.pretranslate(Eigen::Vector3d(0.01, 0.0, 0.02));
  return T;
}

// Where a back point goes: the rigid motion plus, for arch, a bend that grows toward the top.
Eigen::Vector3f moved(const Eigen::Vector3f& p, const std::string& posture) {
  Eigen::Vector3f q = (posture_motion(posture).cast<float>() * p);
  if (posture == "arch") q.z() -= 0.08f * (0.3f - p.y()) * (0.3f - p.y()) * 0.3f;
  return q;
}

Points moved_all(const Points& p, const std::string& posture) {
  Points out;
  for (const auto& x : p) out.push_back(moved(x, posture));
  return out;
}

// A bow-shaped path (Figure 7c): rows right to left and back, stepping down the back.
Points bow_path() {
  Points path;
  for (int row = 0; row < 6; ++row) {
    const float y = -0.22f + 0.085f * static_cast<float>(row);
    for (int k = 0; k <= 30; ++k) {
      const float t = static_cast<float>(k) / 30.0f;
      const float x = (row % 2 ? -0.15f + 0.3f * t : 0.15f - 0.3f * t);
      path.push_back(back_point(x, y));
    }
  }
  return path;
}

Eigen::Isometry3d disturbed(const Eigen::Isometry3d& T, double mm, double deg,
                            std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
  D.rotate(Eigen::AngleAxisd(deg * kPi / 180.0, axis));
  D.pretranslate(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * mm / 1000.0);
  return D * T;
}

}  // namespace

json write_demo_report(const std::string& out_dir, const DemoOptions& o) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(out_dir) / "images");
  std::mt19937_64 rng(o.seed);
  const std::vector<std::string> postures = {"tilt", "twist", "arch", "arm_swing"};
  struct Backend {
    std::string name, label;
    double mm, deg, runtime_s;
  };
  const std::vector<Backend> backends = {{"paper", "This paper's algorithm", 3.0, 0.4, 0.5},
                                         {"3dcs_icp", "3Dcs-ICP", 6.0, 0.8, 1.5},
                                         {"standard_cf", "Standard coarse–fine", 9.0, 1.2, 3.1}};
  const Body body = make_body(o.points_per_back, rng);
  json runs = json::array();
  for (const std::string subject : {"s1", "s2"}) {
    for (const auto& posture : postures) {
      const Points target = moved_all(body.back, posture);
      for (const auto& b : backends) {
        const Eigen::Isometry3d T = disturbed(posture_motion(posture), b.mm, b.deg, rng);
        // The metrics the charts read, from the same correspondences the error map shows.
        Eigen::Vector3d sq = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < body.back.size(); ++k) {
          const Eigen::Vector3d d =
              (T * body.back[k].cast<double>() - target[k].cast<double>()) * 1000.0;
          sq += d.cwiseAbs2();
        }
        sq /= static_cast<double>(body.back.size());
        json T_json = json::array();
        for (int k = 0; k < 16; ++k) T_json.push_back(T.matrix()(k / 4, k % 4));
        std::uniform_real_distribution<double> jitter(0.9, 1.15);
        for (int r = 0; r < o.repeats; ++r) {
          runs.push_back(
              {{"backend", b.name},
               {"variant", b.name},
               {"label", b.label},
               {"scenario", "demo"},
               {"sequence", {{"scenario", "demo/" + posture}, {"set", {{"subject", subject}}}}},
               {"subject", subject},
               {"posture", posture},
               {"protocol", "pair"},
               {"source_frame", 0},
               {"target_frame", 29},
               {"repeat", r},
               {"status", "ok"},
               {"converged", true},
               {"T_target_source", T_json},
               {"runtime_s", b.runtime_s * jitter(rng)},
               {"rmse_mm", std::sqrt(sq.sum())},
               {"rmse_x_mm", std::sqrt(sq.x())},
               {"rmse_y_mm", std::sqrt(sq.y())},
               {"rmse_z_mm", std::sqrt(sq.z())},
               {"floor_rmse_mm", posture == "arch" ? 2.5 : 0.1},
               {"n_points", body.back.size()}});
        }
      }
    }
  }
  runs.push_back({{"backend", "icp"},
                  {"variant", "icp"},
                  {"label", "ICP"},
                  {"subject", "s1"},
                  {"posture", "tilt"},
                  {"protocol", "pair"},
                  {"repeat", 0},
                  {"status", "error: demo of a failed run"},
                  {"converged", false},
                  {"runtime_s", nullptr},
                  {"rmse_mm", nullptr}});

  // Figure 5 analogue as the pipeline would give it: chair frame (Y up), a quadrant per point.
  Eigen::Isometry3f T_chair_camera = Eigen::Isometry3f::Identity();
  T_chair_camera.linear() = Eigen::Vector3f(1.f, -1.f, -1.f).asDiagonal();
  T_chair_camera.translation() = Eigen::Vector3f(0.0f, 0.3f, 1.25f);
  Points chair;
  std::vector<std::int8_t> quadrant;
  const float waist_chair = 0.3f - 0.05f;  // camera y = 0.05
  for (std::size_t k = 0; k < body.body.size(); ++k) {
    const Eigen::Vector3f p = T_chair_camera * body.body[k];
    chair.push_back(p);
    const bool is_back = k < body.back.size();
    quadrant.push_back(
        is_back ? static_cast<std::int8_t>((p.x() >= 0.0f ? 1 : 0) | (p.y() < waist_chair ? 2 : 0))
                : std::int8_t{-1});
  }
  RegionFigureInput regions =
      regions_from_quadrants(chair, quadrant, 0.0, waist_chair, 0.3 - 0.26, 0.3 + 0.28);
  for (const auto& [x, y] : std::vector<std::pair<float, float>>{
           {-0.18f, 0.24f}, {0.18f, 0.24f}, {-0.17f, -0.26f}, {0.17f, -0.26f}}) {
    regions.key_points.push_back(T_chair_camera * back_point(x, y));
  }
  FigureStyle chair_style;
  chair_style.frame = render::DataFrame::chair;
  write_regions_figure(figure_path(out_dir, "regions", {"sit_up", "s1", "", ""}), regions,
                       render::View::back, {"sit_up", "s1", "", "Synthetic demo data."},
                       chair_style);
  const Points preset = bow_path();
  write_path_figure(figure_path(out_dir, "path", {"twist", "s1", "paper", ""}),
                    moved_all(body.back, "twist"), preset, moved_all(preset, "twist"),
                    render::View::back_and_side, {"twist", "s1", "paper", "Synthetic demo data."});

  json results = {{"format", "bathbench.results/1"},
                  {"meta",
                   {{"suite", "demo (synthetic, made-up numbers)"},
                    {"date", "1970-01-01T00:00:00Z"},
                    {"git_revision", "demo"},
                    {"threads", 1},
                    {"command_line", "report_demo " + out_dir},
                    {"note",
                     "Made by write_demo_report: the figures are real renderings of "
                     "synthetic clouds; the estimates and times are invented."}}},
                  {"runs", runs}};
  write_file_atomically((fs::path(out_dir) / "results.json").string(), results.dump(1) + "\n");
  // The pair figures and error maps go through the report step, as a harness run would; the
  // demo's frames: the body's back and where each of its points went.
  ReportOptions ro;
  ro.title = "bathbench report (demo)";
  write_run_report(
      out_dir, results,
      [&](const json& record) -> std::optional<PairFrames> {
        if (record.value("subject", "") != "s1") return std::nullopt;  // figures for s1 only
        PairFrames f;
        f.source = body.back;
        f.target = moved_all(body.back, record.at("posture").get<std::string>());
        f.truth_source = f.source;
        f.truth_target = f.target;
        f.body = body.body;
        return f;
      },
      ro);
  return results;
}

}  // namespace bathbench::report
