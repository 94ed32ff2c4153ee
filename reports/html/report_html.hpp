#pragma once
// DIR/report.html: one self-contained page for a run, readable from disk with no server and no
// network. It holds the tables (DIR/table*.md as the harness wrote them, or tables derived from
// the runs when there are none), SVG charts of runtime and per-axis RMSE by backend and posture,
// every figure found in DIR/images/ (PNG + bathbench.figure/1 sidecar) with its caption, the
// failed runs, and the run's meta data.
//
// Images are inlined as base64 data URIs by default: the page is then one file that survives
// being copied, mailed or attached to a CI run, and no relative path can break. The PNGs stay in
// DIR/images/ for the README and for anyone who wants the files.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bathbench::report {

struct ReportOptions {
  std::string title = "bathbench report";
  bool inline_images = true;       ///< false: <img src="images/…"> next to the page instead
  std::vector<std::string> notes;  ///< shown under Figures (e.g. figures that could not be drawn)
  std::string three_dir;  ///< the three.js package for the 3D view; "" = three_dir_or_default()
};

/// `results` is results.json (bathbench.results/1: `meta`, `runs`). Writes DIR/report.html
/// atomically; throws std::runtime_error naming the file it could not read or write.
void write_report_html(const std::string& out_dir, const nlohmann::json& results,
                       const ReportOptions& options = {});

/// The page as text (what write_report_html writes).
std::string report_html(const std::string& out_dir, const nlohmann::json& results,
                        const ReportOptions& options = {});

}  // namespace bathbench::report
