// The figure functions and the HTML report: figures show what their captions say, the page holds
// every image and table and refers to nothing on the network.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "datasets/io/atomic_file.hpp"
#include "reports/html/demo.hpp"
#include "reports/html/figures.hpp"
#include "reports/html/markdown.hpp"
#include "reports/html/report_html.hpp"
#include "reports/html/run_report.hpp"
#include "reports/html/svg_chart.hpp"
#include "reports/html/viewer.hpp"
#include "reports/render/colormap.hpp"
#include "reports/render/image.hpp"

namespace bathbench::report {
namespace {

namespace fs = std::filesystem;
using render::Rgb;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bathbench_test_render_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A curved sheet in the camera frame, 1 m in front of the camera.
Points sheet() {
  Points p;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 80; ++j) {
      const float x = -0.2f + 0.4f * i / 59.0f, y = -0.25f + 0.5f * j / 79.0f;
      p.emplace_back(x, y, 1.0f + 1.2f * x * x);
    }
  }
  return p;
}

std::string base64(const std::string& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (unsigned char ch : bytes) {
    v = (v << 8) | ch;
    bits += 8;
    while (bits >= 6) {
      bits -= 6;
      out += abc[(v >> bits) & 63];
    }
  }
  if (bits > 0) out += abc[(v << (6 - bits)) & 63];
  while (out.size() % 4) out += '=';
  return out;
}

// Lit discs are shades of their colour: "reddish" and "bluish" rather than one RGB value.
bool reddish(Rgb p) {
  return p.r > p.g + 60 && p.r > p.b + 60;
}
bool bluish(Rgb p) {
  return p.b > p.r + 60 && p.b > p.g + 60;
}

struct PanelCounts {
  std::size_t red = 0, blue = 0, low = 0, high = 0;  // low/high: viridis(0) / viridis(1)
};
PanelCounts count_between(const render::Image& img, int x0, int x1) {
  PanelCounts c;
  for (int y = 0; y < img.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const Rgb p = img.at(x, y);
      c.red += reddish(p);
      c.blue += bluish(p);
      c.low += p == render::viridis(0.0f);
      c.high += p == render::viridis(1.0f);
    }
  }
  return c;
}

TEST(PairFigure, PanelsTargetAlignedAndResidualSeparateAGoodFromABadEstimate) {
  const fs::path dir = fresh_dir("pair");
  const Points source = sheet();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.15, 0.0, 0.05));
  const Eigen::Isometry3f Tf = T.cast<float>();
  Points target;
  for (const auto& p : source) target.push_back(Tf * p);  // exactly what the figure computes

  const std::string good = (dir / "good.png").string(), bad = (dir / "bad.png").string();
  const FigureInfo info = write_pair_figure(good, source, target, T, render::View::back);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translate(Eigen::Vector3d(0.0, 0.0, 0.5));  // every point 45 cm or more from the target
  write_pair_figure(bad, source, target, far, render::View::back);
  EXPECT_EQ(info.kind, "pair");
  for (const char* word : {"Left", "red", "Middle", "blue", "Right", "mm"}) {
    EXPECT_NE(info.caption.find(word), std::string::npos) << word;
  }

  // Three 360 px panels (height 480) with 1 px rules, then the colour bar's strip.
  const render::Image g = render::decode_png(read_file(good));
  EXPECT_EQ(g.height, 480);
  EXPECT_GE(g.width, 3 * 360 + 2);
  const PanelCounts left = count_between(g, 0, 360), mid = count_between(g, 361, 721),
                    right = count_between(g, 722, 1082);
  EXPECT_GT(left.red, 5000u);  // the target, lit
  EXPECT_EQ(left.blue, 0u);
  EXPECT_GT(mid.blue, 5000u);  // the aligned source, lit
  EXPECT_EQ(mid.red, 0u);
  EXPECT_GT(right.low, 5000u) << "an exact estimate has zero residuals: the low colour";
  EXPECT_EQ(right.high, 0u);
  EXPECT_EQ(g.at(0, 0), (Rgb{255, 255, 255}));

  // An estimate far off: residuals at the cap, the top colour.
  const render::Image b = render::decode_png(read_file(bad));
  const auto bad_side = nlohmann::json::parse(read_file((dir / "bad.json").string()));
  const double top = bad_side.at("data").at("residual_max_mm").get<double>();
  EXPECT_GE(top, kResidualCapMm);  // the cap rounded up to a nice step
  const Rgb capped = render::viridis(static_cast<float>(kResidualCapMm / top));
  std::size_t n_capped = 0;
  for (int y = 0; y < b.height; ++y) {
    for (int x = 722; x < 1082; ++x) n_capped += b.at(x, y) == capped;
  }
  EXPECT_GT(n_capped, 5000u);
  EXPECT_EQ(count_between(b, 722, 1082).low, 0u);

  // The sidecar names the kind, repeats the caption and holds the residual scale.
  const auto side = nlohmann::json::parse(read_file((dir / "good.json").string()));
  EXPECT_EQ(side.at("format"), "bathbench.figure/1");
  EXPECT_EQ(side.at("kind"), "pair");
  EXPECT_EQ(side.at("caption"), info.caption);
  EXPECT_LT(side.at("data").at("residual_rms_mm").get<double>(), 1e-3);
  EXPECT_NEAR(bad_side.at("data").at("residual_rms_mm").get<double>(), kResidualCapMm, 1e-3);

  // Same input, same bytes (OSMesa's software rasteriser is deterministic).
  const std::string again = (dir / "again.png").string();
  write_pair_figure(again, source, target, T, render::View::back);
  EXPECT_EQ(read_file(good), read_file(again));
}

TEST(PairFigure, TwoViewsAndTheStandardPath) {
  const fs::path dir = fresh_dir("two");
  const FigureLabel label{"arm_swing", "s1", "standard_cf", ""};
  const std::string path = figure_path(dir.string(), "pair", label);
  EXPECT_EQ(fs::path(path).filename(), "pair_arm-swing_s1_standard-cf.png");
  EXPECT_EQ(fs::path(path).parent_path().filename(), "images");
  write_pair_figure(path, sheet(), sheet(), Eigen::Isometry3d::Identity(),
                    render::View::back_and_side, label);
  const render::Image img = render::decode_png(read_file(path));
  EXPECT_EQ(img.height, 480);
  EXPECT_GE(img.width, 800);
  // The residual panel (540 px from x = 722) holds both views: the low colour in its left 60 %
  // (back) and in its right 40 % (side).
  EXPECT_GT(count_between(img, 722, 722 + 324).low, 1000u);
  EXPECT_GT(count_between(img, 722 + 324, 722 + 540).low, 100u);
}

TEST(ErrorFigure, RangeFromTheDataAndScaleBar) {
  const fs::path dir = fresh_dir("error");
  const Points p = sheet();
  std::vector<float> e;
  for (const auto& x : p) e.push_back(2.0f + 10.0f * (x.x() + 0.2f));  // 2 .. 6 mm
  const std::string png = (dir / "e.png").string();
  const FigureInfo info = write_error_figure(png, p, e);
  const auto side = nlohmann::json::parse(read_file((dir / "e.json").string()));
  // Automatic range: 0 to the 95th percentile (5.8 mm) rounded up to a nice step (1 mm) = 6.
  EXPECT_NEAR(side.at("data").at("min_mm").get<double>(), 0.0, 1e-5);
  EXPECT_NEAR(side.at("data").at("max_mm").get<double>(), 6.0, 1e-5);
  EXPECT_NE(info.caption.find("0.00 mm"), std::string::npos) << info.caption;
  EXPECT_NE(info.caption.find("6.00 mm"), std::string::npos) << info.caption;
  const render::Image img = render::decode_png(read_file(png));
  EXPECT_EQ(img.height, 640);
  EXPECT_EQ(img.width, 800 + 110);  // the bar's strip beside the content
  // A given range is kept, and errors above it take the top colour (the bar's top reads ">3").
  write_error_figure(png, p, e, render::View::back, {}, {}, ErrorRange{0.0f, 3.0f});
  const auto side3 = nlohmann::json::parse(read_file((dir / "e.json").string()));
  EXPECT_NEAR(side3.at("data").at("max_mm").get<double>(), 3.0, 1e-5);
  EXPECT_THROW(write_error_figure(png, p, {1.0f}), std::invalid_argument);
  EXPECT_THROW(write_error_figure((dir / "e.jpg").string(), p, e), std::invalid_argument);
}

// Issue 19: one column per estimate, normal errors on top and tangential below, one colour
// scale for all six panels; the caption and sidecar give each panel's RMS of the values drawn.
TEST(ErrorMapsFigure, ColumnsRowsOneScaleAndTheRmsOfEachPanel) {
  const fs::path dir = fresh_dir("error_maps");
  const Points p = sheet();
  const std::size_t n = p.size();
  // Column 0 is 0 everywhere (normal) and 8 mm (tangential); column 1 the other way round;
  // column 2 rises from 0 to 4 mm across the sheet in both rows.
  std::vector<ErrorMapColumn> cols(3);
  cols[0] = {"floor", std::vector<double>(n, 0.0), std::vector<double>(n, 8.0)};
  cols[1] = {"rigid", std::vector<double>(n, 8.0), std::vector<double>(n, 0.0)};
  cols[2].name = "local";
  double sum = 0.0;
  for (const auto& x : p) {
    const double e = 10.0 * (x.x() + 0.2);
    cols[2].normal_mm.push_back(e);
    cols[2].tangential_mm.push_back(e);
    sum += e * e;
  }
  const std::string png = (dir / "m.png").string();
  const FigureInfo info = write_error_maps_figure(png, p, cols, {"tilt", "s1", "regional", ""});
  EXPECT_EQ(info.kind, "error_maps");
  const auto side = nlohmann::json::parse(read_file((dir / "m.json").string()));
  const auto& data = side.at("data");
  EXPECT_NEAR(data.at("max_mm").get<double>(), 8.0, 1e-6);  // the largest 95th percentile
  ASSERT_EQ(data.at("columns").size(), 3u);
  EXPECT_EQ(data.at("columns")[0].at("normal_rms_mm").get<double>(), 0.0);
  EXPECT_EQ(data.at("columns")[0].at("tangential_rms_mm").get<double>(), 8.0);
  EXPECT_NEAR(data.at("columns")[2].at("normal_rms_mm").get<double>(), std::sqrt(sum / n), 1e-12);
  // By third of the sheet's height: a constant column is the same in each.
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(data.at("columns")[1].at("normal_rms_by_third_mm")[t].get<double>(), 8.0);
    EXPECT_EQ(data.at("columns")[1].at("tangential_rms_by_third_mm")[t].get<double>(), 0.0);
  }
  EXPECT_NE(info.caption.find("floor (RMS normal 0.00 mm, tangential 8.00 mm)"), std::string::npos)
      << info.caption;
  EXPECT_NE(info.caption.find("rigid (RMS normal 8.00 mm, tangential 0.00 mm)"), std::string::npos);
  const render::Image img = render::decode_png(read_file(png));
  EXPECT_GE(img.width, 800);
  EXPECT_EQ(img.height, 2 * 400 + 1);
  // Panels 300 px wide with 1 px rules: top row floor low, rigid high; bottom row the reverse.
  const auto panel = [&](int col, int row) {
    PanelCounts c;
    for (int y = row * 401; y < row * 401 + 400; ++y) {
      for (int x = col * 301; x < col * 301 + 300; ++x) {
        c.low += img.at(x, y) == render::viridis(0.0f);
        c.high += img.at(x, y) == render::viridis(1.0f);
      }
    }
    return c;
  };
  EXPECT_GT(panel(0, 0).low, 10000u);
  EXPECT_EQ(panel(0, 0).high, 0u);
  EXPECT_GT(panel(1, 0).high, 10000u);
  EXPECT_EQ(panel(1, 0).low, 0u);
  EXPECT_GT(panel(0, 1).high, 10000u);
  EXPECT_GT(panel(1, 1).low, 10000u);
  // Same input, same bytes.
  const std::string again = (dir / "m2.png").string();
  write_error_maps_figure(again, p, cols, {"tilt", "s1", "regional", ""});
  EXPECT_EQ(read_file(png), read_file(again));
  // A column whose values do not match the points is named.
  cols[1].tangential_mm.pop_back();
  try {
    write_error_maps_figure(png, p, cols);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'rigid'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_error_maps_figure(png, p, {}), std::invalid_argument);
}

TEST(RunReport, OneFigurePerCellFromTheMedianRepeatAndFramesFetchedOnce) {
  const fs::path dir = fresh_dir("run_report");
  const Points source = sheet();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.0, 0.0, 0.04));
  const Eigen::Isometry3f Tf = T.cast<float>();
  Points target;
  for (const auto& p : source) target.push_back(Tf * p);
  const auto row = [](const Eigen::Isometry3d& M) {
    nlohmann::json j = nlohmann::json::array();
    for (int k = 0; k < 16; ++k) j.push_back(M.matrix()(k / 4, k % 4));
    return j;
  };
  const nlohmann::json seq = {{"scenario", "tilt.json"}, {"set", {{"subject", "s1"}}}};
  nlohmann::json runs = nlohmann::json::array();
  // Variant a: three repeats; the median runtime (0.2 s) carries the exact transform, the others
  // the identity. Variant b: failed only, so no figure.
  for (const auto& [rt, M] : std::vector<std::pair<double, Eigen::Isometry3d>>{
           {0.3, Eigen::Isometry3d::Identity()}, {0.2, T}, {0.1, Eigen::Isometry3d::Identity()}}) {
    runs.push_back({{"protocol", "pair"},
                    {"variant", "a"},
                    {"posture", "tilt"},
                    {"subject", "s1"},
                    {"sequence", seq},
                    {"source_frame", 0},
                    {"target_frame", 9},
                    {"status", "ok"},
                    {"runtime_s", rt},
                    {"T_target_source", row(M)},
                    {"repeat", static_cast<int>(runs.size())}});
  }
  runs.push_back({{"protocol", "pair"},
                  {"variant", "b"},
                  {"posture", "tilt"},
                  {"subject", "s1"},
                  {"sequence", seq},
                  {"source_frame", 0},
                  {"target_frame", 9},
                  {"status", "error: x"},
                  {"T_target_source", nullptr}});
  runs.push_back({{"protocol", "pair"},
                  {"variant", "c"},
                  {"posture", "tilt"},
                  {"subject", "s1"},
                  {"sequence", seq},
                  {"source_frame", 0},
                  {"target_frame", 9},
                  {"status", "ok"},
                  {"runtime_s", 1.0},
                  {"T_target_source", row(T)}});
  int calls = 0;
  const auto figures = write_run_report(dir.string(), {{"runs", runs}},
                                        [&](const nlohmann::json&) -> std::optional<PairFrames> {
                                          ++calls;
                                          PairFrames f;
                                          f.source = source;
                                          f.target = target;
                                          f.truth_source = source;
                                          f.truth_target = target;
                                          f.body = source;
                                          return f;
                                        });
  EXPECT_EQ(calls, 1);  // one sequence and frame pair, shared by the variants
  // a and c: a pair figure and an error map each; one back figure for the posture and subject.
  ASSERT_EQ(figures.size(), 5u);
  EXPECT_TRUE(fs::exists(dir / "images" / "back_tilt_s1.png"));
  const fs::path a = dir / "images" / "pair_tilt_s1_a.png";
  ASSERT_TRUE(fs::exists(a));
  EXPECT_FALSE(fs::exists(dir / "images" / "pair_tilt_s1_b.png"));
  // The median repeat is the exact one: zero residuals, the low colour in the residual panel.
  const auto pair_side =
      nlohmann::json::parse(read_file((dir / "images" / "pair_tilt_s1_a.json").string()));
  EXPECT_LT(pair_side.at("data").at("residual_rms_mm").get<double>(), 1e-3);
  // The 3D view's scene of this posture and subject: the target and a's and c's aligned source.
  const auto scene =
      nlohmann::json::parse(read_file((dir / "images" / "pair_tilt_s1.viewer.json").string()));
  EXPECT_EQ(scene.at("format"), "bathbench.viewer/1");
  ASSERT_EQ(scene.at("clouds").size(), 3u);
  // 4800 points thinned to at most kViewerMaxPoints: every 2nd.
  EXPECT_EQ(scene.at("clouds")[0].at("points_mm").size(), 3u * 2400u);
  // Exact estimate: every error is zero and the map says so.
  const auto side =
      nlohmann::json::parse(read_file((dir / "images" / "error_tilt_s1_a.json").string()));
  EXPECT_NEAR(side.at("data").at("rmse_mm").get<double>(), 0.0, 1e-3);
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_THROW(transform_from_json(nlohmann::json::array({1, 2, 3})), std::invalid_argument);

  // A sequence that cannot be opened costs its figures, not the page.
  const fs::path dir2 = fresh_dir("run_report_missing");
  const auto none = write_run_report(dir2.string(), {{"runs", runs}},
                                     [](const nlohmann::json&) -> std::optional<PairFrames> {
                                       throw std::runtime_error("gone/sequence.json: missing");
                                     });
  EXPECT_TRUE(none.empty());
  const std::string html = read_file((dir2 / "report.html").string());
  EXPECT_NE(html.find("No figures for tilt · s1: gone/sequence.json: missing"), std::string::npos);
}

TEST(RegionsFigure, QuadrantsAndLinesOnTheSkin) {
  // Chair frame: a sheet facing +Z at Z = 0.1 − 0.5 x², the spine at x = 0, the waist at y = 0.3.
  Points p;
  std::vector<std::int8_t> q;
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 50; ++j) {
      const float x = -0.2f + 0.01f * i, y = 0.05f + 0.01f * j;
      p.emplace_back(x, y, 0.1f - 0.5f * x * x);
      q.push_back(static_cast<std::int8_t>((x >= 0.0f ? 1 : 0) | (y < 0.3f ? 2 : 0)));
    }
  }
  p.emplace_back(0.0f, 0.7f, 0.1f);  // a head point, not back
  q.push_back(-1);
  const RegionFigureInput r = regions_from_quadrants(p, q, 0.0, 0.3, 0.05, 0.55);
  EXPECT_EQ(r.other.size(), 1u);
  EXPECT_EQ(r.upper_left.size() + r.upper_right.size() + r.lower_left.size() + r.lower_right.size(),
            p.size() - 1);
  for (const auto& x : r.upper_left) EXPECT_TRUE(x.x() < 0.0f && x.y() >= 0.3f);
  for (const auto& x : r.lower_right) EXPECT_TRUE(x.x() >= 0.0f && x.y() < 0.3f);
  ASSERT_EQ(r.spine_line.size(), 41u);
  EXPECT_NEAR(r.spine_line.front().y(), 0.05f, 1e-6f);
  EXPECT_NEAR(r.spine_line.back().y(), 0.55f, 1e-6f);
  for (const auto& x : r.spine_line) EXPECT_NEAR(x.z(), 0.1f, 1e-6f);  // on the skin at x = 0
  ASSERT_EQ(r.waist_line.size(), 41u);
  EXPECT_NEAR(r.waist_line.front().x(), -0.2f, 1e-6f);
  EXPECT_NEAR(r.waist_line.back().x(), 0.2f, 1e-6f);
  // The nearest grid point is at most 5 mm away in x: z within 0.5 · (0.2² − 0.195²) of the skin.
  for (const auto& x : r.waist_line) EXPECT_NEAR(x.z(), 0.1f - 0.5f * x.x() * x.x(), 1.1e-3f);
  EXPECT_TRUE(r.key_points.empty());
  // Key points given as (x, y) are laid on the skin too (grid points: exactly).
  const RegionFigureInput k =
      regions_from_quadrants(p, q, 0.0, 0.3, 0.05, 0.55, {{-0.1f, 0.05f}, {0.2f, 0.55f}});
  ASSERT_EQ(k.key_points.size(), 2u);
  EXPECT_NEAR(k.key_points[0].z(), 0.1f - 0.5f * 0.01f, 1e-6f);
  EXPECT_NEAR(k.key_points[1].z(), 0.1f - 0.5f * 0.04f, 1e-6f);
  EXPECT_NEAR(k.key_points[1].x(), 0.2f, 1e-6f);
  EXPECT_THROW(regions_from_quadrants(p, {0}, 0, 0, 0, 0), std::invalid_argument);
}

TEST(Markdown, PipeTablesHeadingsAndEscaping) {
  const std::string html = markdown_to_html(
      "# Table 1\n\nRuntime [s] <median>\n\n| posture | paper |\n|---|---:|\n| tilt | 0.49 |\n"
      "| a \\| b | `x` |\n\n- one\n- **two**\n");
  EXPECT_NE(html.find("<h3>Table 1</h3>"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>Runtime [s] &lt;median&gt;</p>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><th>posture</th><th>paper</th></tr>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>tilt</td><td class=\"num\">0.49</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>a | b</td><td><code>x</code></td>"), std::string::npos) << html;
  EXPECT_EQ(html.find("---"), std::string::npos) << html;
  EXPECT_NE(html.find("<li><strong>two</strong></li>"), std::string::npos) << html;
}

TEST(Markdown, NumbersAlignRightNamesStartingWithADigitDoNot) {
  const std::string html = markdown_to_html(
      "| a | b | c | d |\n|---|---|---|---|\n| 3Dcs-ICP | 3.04 [2.9–3.2] | 6 / 6 | -1.5 |\n");
  EXPECT_NE(html.find("<td>3Dcs-ICP</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"num\">3.04 [2.9–3.2]</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"num\">6 / 6</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"num\">-1.5</td>"), std::string::npos) << html;
}

TEST(SvgChart, OneBarPerValueAndNaForMissing) {
  BarChart c;
  c.title = "t";
  c.y_label = "runtime [s]";
  c.groups = {"tilt", "twist"};
  c.series = {"a", "b"};
  c.values = {{{1.0, 0.5, 1.5}, {2.0}}, {{3.0}, {}}};
  const std::string svg = bar_chart_svg(c);
  const auto n = [&](const std::string& what) {
    std::size_t k = 0;
    for (auto pos = svg.find(what); pos != std::string::npos; pos = svg.find(what, pos + 1)) ++k;
    return k;
  };
  EXPECT_EQ(n("<title>"), 3u);  // one per bar with a value
  EXPECT_EQ(n(">n/a<"), 1u);
  EXPECT_EQ(n("<path d="), 1u);  // one whisker
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("http"), std::string::npos);
  EXPECT_DOUBLE_EQ(nice_axis_max(c), 3.0);
}

TEST(Report, HoldsEveryImageAndTableAndNoNetworkReference) {
  const fs::path dir = fresh_dir("report");
  DemoOptions o;
  o.points_per_back = 1500;
  o.repeats = 2;
  const nlohmann::json results = write_demo_report(dir.string(), o);
  // A harness-style table file beside the results is embedded.
  write_file_atomically((dir / "table1_runtime.md").string(),
                        "| posture | This paper's algorithm |\n|---|---|\n| tilt | 0.123 |\n");
  // Without three.js the page still builds, says where the 3D view would be, and has no script.
  ReportOptions ro;
  ro.three_dir = (dir / "no-three-here").string();
  write_report_html(dir.string(), results, ro);
  const std::string html = read_file((dir / "report.html").string());
  EXPECT_NE(html.find("id=\"bb-viewer-missing\""), std::string::npos);
  EXPECT_NE(html.find("npm ci"), std::string::npos);

  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(dir / "images")) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    const std::string bytes = read_file(e.path().string());
    // Inlined whole: the file's base64 is in the page.
    EXPECT_NE(html.find(base64(bytes)), std::string::npos) << e.path();
    EXPECT_NE(html.find(e.path().filename().string()), std::string::npos) << e.path();
    const auto side =
        nlohmann::json::parse(read_file(fs::path(e.path()).replace_extension(".json").string()));
    EXPECT_NE(html.find(escape_html(side.at("caption").get<std::string>())), std::string::npos)
        << e.path();
  }
  // Every figure kind of the demo (figures for s1): 4 back, 1 regions, 4 postures x 3 backends
  // pair and error, 1 path.
  EXPECT_EQ(pngs, 30u);
  std::size_t data_uris = 0;
  for (auto pos = html.find("src=\"data:image/png;base64,"); pos != std::string::npos;
       pos = html.find("src=\"data:image/png;base64,", pos + 1)) {
    ++data_uris;
  }
  EXPECT_EQ(data_uris, pngs);
  for (const char* heading : {"Figure 9 analogue", "Figure 5 analogue", "Figure 10 analogue",
                              "Per-point error", "Figure 13 analogue"}) {
    EXPECT_NE(html.find(heading), std::string::npos) << heading;
  }
  // The table file, the charts, the failed run and the meta data.
  EXPECT_NE(html.find("table1_runtime.md"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">0.123</td>"), std::string::npos);
  EXPECT_NE(html.find("Running time by posture and backend"), std::string::npos);
  EXPECT_NE(html.find("RMSE z"), std::string::npos);
  EXPECT_NE(html.find("demo of a failed run"), std::string::npos);
  EXPECT_NE(html.find("git_revision"), std::string::npos);
  // Nothing to fetch: no URL of any scheme but data:, no script.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  std::smatch m;
  const std::regex src(R"re(src="(?!data:)[^"]*")re");
  EXPECT_FALSE(std::regex_search(html, m, src)) << m.str();

  // Same inputs, same page.
  EXPECT_EQ(report_html(dir.string(), results, ro), html);
}

// A stand-in three.js package: the page must inline both files (module import pointed at the
// core by the viewer script), the scene data with "<" escaped, and refuse a file that would end
// its script element early.
TEST(Report, ViewerInlinesThreeAndTheSceneData) {
  const fs::path dir = fresh_dir("viewer");
  const fs::path three = dir / "three";
  fs::create_directories(three / "build");
  write_file_atomically(
      (three / "build" / "three.core.js").string(),
      "/**\n * licence\n */\n\t// a comment line\nexport const REVISION = 'fake-core';\n");
  write_file_atomically((three / "build" / "three.module.js").string(),
                        "import { REVISION } from './three.core.js';\nexport { REVISION };\n");
  ViewerScene v;
  v.title = "a <b> scene";
  v.clouds.push_back({"back", {220, 30, 30}, sheet()});
  v.lines.push_back({"path", {0, 0, 0}, {{0.f, 0.f, 1.f}, {0.1f, 0.f, 1.f}}});
  write_viewer_scene(viewer_path(dir.string(), "pair", {"tilt", "s1", "", ""}), v);
  ReportOptions ro;
  ro.three_dir = three.string();
  const std::string html = report_html(dir.string(), nlohmann::json::object(), ro);
  EXPECT_NE(html.find("<div id=\"bb-viewer\""), std::string::npos);
  EXPECT_NE(html.find("export const REVISION = 'fake-core';"), std::string::npos);
  EXPECT_EQ(html.find("a comment line"), std::string::npos);  // whole-line comments stripped
  EXPECT_EQ(html.find("licence"), std::string::npos);
  EXPECT_NE(html.find("import { REVISION } from './three.core.js';"), std::string::npos);
  EXPECT_NE(html.find("a \\u003cb> scene"), std::string::npos);
  EXPECT_EQ(html.find("a <b> scene"), std::string::npos);
  EXPECT_NE(html.find("<script type=\"module\">"), std::string::npos);
  // Points thinned to kViewerMaxPoints; 4800 points in, every 2nd kept.
  const auto scene =
      nlohmann::json::parse(read_file((dir / "images" / "pair_tilt_s1.viewer.json").string()));
  EXPECT_EQ(scene.at("clouds")[0].at("points_mm").size(), 3u * 2400u);
  EXPECT_EQ(scene.at("lines")[0].at("points_mm").size(), 6u);
  // Nothing fetched: no src or href but data: and the page's own anchors.
  std::smatch m;
  EXPECT_FALSE(std::regex_search(html, m, std::regex(R"re((src|href)="(?!data:|#)[^"]*")re")))
      << m.str();

  write_file_atomically((three / "build" / "three.core.js").string(), "var s = '</script>';\n");
  const std::string refused = report_html(dir.string(), nlohmann::json::object(), ro);
  EXPECT_NE(refused.find("id=\"bb-viewer-missing\""), std::string::npos);
  EXPECT_EQ(refused.find("<script"), std::string::npos);

  // A scene file that is not one names itself.
  write_file_atomically((dir / "images" / "bad.viewer.json").string(), "{\"format\": \"x\"}");
  try {
    report_html(dir.string(), nlohmann::json::object(), ro);
    ADD_FAILURE() << "no error for a bad scene file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.viewer.json"), std::string::npos) << e.what();
  }
}

TEST(Report, LinkedImagesAndDerivedTablesWithoutTableFiles) {
  const fs::path dir = fresh_dir("linked");
  DemoOptions o;
  o.points_per_back = 800;
  o.repeats = 1;
  const nlohmann::json results = write_demo_report(dir.string(), o);
  ReportOptions ro;
  ro.inline_images = false;
  const std::string html = report_html(dir.string(), results, ro);
  EXPECT_EQ(html.find("data:image"), std::string::npos);
  EXPECT_NE(html.find("src=\"images/pair_tilt_s1_paper.png\""), std::string::npos);
  EXPECT_NE(html.find("derived from the runs"), std::string::npos);
  // A run-less results object still gives a page.
  const std::string empty = report_html(fresh_dir("empty").string(), nlohmann::json::object());
  EXPECT_NE(empty.find("No runs to chart"), std::string::npos);
  EXPECT_NE(empty.find("No images"), std::string::npos);
}

}  // namespace
}  // namespace bathbench::report
