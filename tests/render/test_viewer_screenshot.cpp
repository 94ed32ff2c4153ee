// The 3D viewer really draws (issue 18): headless Chromium opens a generated report.html from
// file:// (offline: no network is needed or allowed by the page), and we check both what the page
// says it drew (data-viewer-status "drawn", its point count, non-background pixels it read back
// from the GL buffer) and a screenshot's pixels inside the viewer's canvas. Each check must fail
// on a page whose viewer is broken: one that throws before drawing, one that draws nothing but
// still says "drawn". Skipped (not passed) without Chromium or without three.js.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <regex>
#include <sstream>

#include "datasets/io/atomic_file.hpp"
#include "reports/html/demo.hpp"
#include "reports/html/report_html.hpp"
#include "reports/html/viewer.hpp"
#include "reports/render/image.hpp"

namespace bathbench::report {
namespace {

namespace fs = std::filesystem;

constexpr int kWindowW = 1280, kWindowH = 1000;

std::string chromium() {
  if (const char* env = std::getenv("BATHBENCH_CHROMIUM"); env && *env) return env;
  return BATHBENCH_CHROMIUM;  // found by CMake, "" if none
}

// Runs chromium headless on the page: the DOM after the page's scripts ran (stdout, returned) and
// a screenshot of the window into `png`, in one run.
std::string run_chromium(const fs::path& page, const fs::path& png, const fs::path& profile) {
  // SwiftShader: WebGL on the CPU, no GPU or display. --no-sandbox: the tests run as root in CI.
  const std::string cmd =
      "timeout 90 '" + chromium() +
      "' --headless --no-sandbox --disable-gpu-sandbox --use-gl=angle "
      "--use-angle=swiftshader --enable-unsafe-swiftshader --hide-scrollbars "
      "--no-first-run --user-data-dir='" +
      profile.string() + "' --virtual-time-budget=15000 --window-size=" + std::to_string(kWindowW) +
      "," + std::to_string(kWindowH) + " --dump-dom --screenshot='" + png.string() + "' 'file://" +
      page.string() + "' 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[65536];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
  }
  return out;
}

std::string attribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  const std::regex re("<div id=\"bb-viewer\"[^>]*\\s" + name + "=\"([^\"]*)\"");
  return std::regex_search(dom, m, re) ? m[1].str() : "";
}

struct Dom {
  std::string status, points, ink, rect;
};

// What the page says, then what the screenshot shows. "" = the viewer drew; else what is wrong.
std::string judge(const Dom& d, const fs::path& png) {
  if (d.status != "drawn") return "data-viewer-status is '" + d.status + "'";
  if (std::atol(d.points.c_str()) < 1000) return "only " + d.points + " points";
  if (std::atol(d.ink.c_str()) < 2000) return "GL buffer read back " + d.ink + " inked pixels";
  int x = 0, y = 0, w = 0, h = 0;
  if (std::sscanf(d.rect.c_str(), "%d,%d,%d,%d", &x, &y, &w, &h) != 4 || w < 100 || h < 100) {
    return "no canvas rectangle ('" + d.rect + "')";
  }
  if (y + h > kWindowH || x + w > kWindowW) return "the canvas is outside the screenshot";
  if (!fs::exists(png)) return "no screenshot";
  const render::Image img = render::decode_png(read_file(png.string()));
  std::size_t ink = 0, coloured = 0;
  for (int yy = y + 2; yy < y + h - 2 && yy < img.height; ++yy) {
    for (int xx = x + 2; xx < x + w - 2 && xx < img.width; ++xx) {
      const render::Rgb p = img.at(xx, yy);
      if (p.r < 245 || p.g < 245 || p.b < 245) ++ink;
      // The target is red, the first aligned source blue: saturated colours, not text.
      if (std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) > 100) ++coloured;
    }
  }
  if (ink < 2000 || coloured < 1000) {
    return "the screenshot's canvas holds " + std::to_string(ink) + " inked and " +
           std::to_string(coloured) + " coloured pixels";
  }
  return "";
}

// Skipped without Chromium or three.js, unless BATHBENCH_VIEWER_REQUIRED is set (CI sets it:
// there a missing install is a failure, not a skip).
#define VIEWER_SKIP_OR_FAIL(why)                           \
  do {                                                     \
    if (std::getenv("BATHBENCH_VIEWER_REQUIRED")) {        \
      FAIL() << why << " (BATHBENCH_VIEWER_REQUIRED set)"; \
    }                                                      \
    GTEST_SKIP() << why;                                   \
  } while (false)

class ViewerScreenshot : public ::testing::Test {
 protected:
  void SetUp() override {
    if (chromium().empty() || !fs::exists(chromium())) {
      VIEWER_SKIP_OR_FAIL("no Chromium (apt-get install chromium, or set BATHBENCH_CHROMIUM)");
    }
    const fs::path three(three_dir_or_default(""));
    if (!fs::exists(three / "build" / "three.module.js")) {
      VIEWER_SKIP_OR_FAIL("no three.js at " << three << " (npm ci in reports/viewer)");
    }
  }
};

TEST_F(ViewerScreenshot, DrawsTheBackAndABrokenViewerIsCaught) {
  const fs::path dir = fs::temp_directory_path() / "bathbench_test_viewer_screenshot";
  fs::remove_all(dir);
  DemoOptions o;
  o.points_per_back = 3000;
  o.repeats = 1;
  const nlohmann::json results = write_demo_report(dir.string(), o);
  // Images linked, not inlined: a small page that Chromium opens quickly (the viewer is inlined
  // either way).
  ReportOptions ro;
  ro.inline_images = false;
  const std::string good = report_html(dir.string(), results, ro);
  ASSERT_NE(good.find("id=\"bb-three-core\""), std::string::npos);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
  };
  // Broken 1: the renderer cannot be made (throws before any frame).
  // Broken 2: nothing added to the scene, yet the page says "drawn".
  const std::vector<std::pair<std::string, std::string>> pages = {
      {"good", good},
      {"throws", with("new THREE.WebGLRenderer(", "new THREE.NoSuchRenderer(")},
      {"empty", with("scene.add(obj);", "void obj;")}};
  // One Chromium per page, all at once (each waits mostly on its own start-up).
  std::vector<std::future<Dom>> runs;
  for (const auto& [name, html] : pages) {
    const fs::path page = dir / (name + ".html");
    write_file_atomically(page.string(), html);
    runs.push_back(std::async(std::launch::async, [page, dir, name = name] {
      const std::string dom = run_chromium(page, dir / (name + ".png"), dir / ("profile-" + name));
      return Dom{attribute(dom, "data-viewer-status"), attribute(dom, "data-viewer-points"),
                 attribute(dom, "data-viewer-ink"), attribute(dom, "data-viewer-rect")};
    }));
  }
  std::vector<Dom> d;
  for (auto& f : runs) d.push_back(f.get());

  EXPECT_EQ(judge(d[0], dir / "good.png"), "")
      << "status " << d[0].status << ", points " << d[0].points << ", ink " << d[0].ink;
  // The demo's first scene: 4 clouds of 3000 points, the target and the first aligned one shown.
  EXPECT_EQ(d[0].points, "6000");
  const std::string throws = judge(d[1], dir / "throws.png");
  EXPECT_NE(throws.find("status is 'error"), std::string::npos) << throws;
  const std::string empty = judge(d[2], dir / "empty.png");
  EXPECT_NE(empty, "");
  EXPECT_EQ(d[2].status, "drawn");  // it lies; the pixels give it away
  EXPECT_NE(empty.find("inked"), std::string::npos) << empty;
}

}  // namespace
}  // namespace bathbench::report
