#pragma once
// The interactive 3D view in report.html (issue 18): the back, the aligned clouds and the path
// of a few records, drawn with three.js in the reader's browser. Scenes are files beside the
// figures: DIR/images/<name>.viewer.json (bathbench.viewer/1, points as integer millimetres,
// each layer thinned to kViewerMaxPoints), written by whoever holds the clouds (the report step,
// the scene protocol) and collected by write_report_html(); in images/ they are staged,
// published and merged with the figures.
//
// three.js comes from the npm registry (reports/viewer/package-lock.json pins `three`; `npm ci`
// there, as scripts/setup.sh does, puts it in reports/viewer/node_modules/three) and is INLINED
// into the page with our viewer script, so the page stays one offline file. Without it the page
// still builds and says where the viewer would be and how to get it.
#include <string>
#include <vector>

#include "reports/html/figures.hpp"
#include "reports/render/scene.hpp"

namespace bathbench::report {

constexpr std::size_t kViewerMaxPoints = 4000;  ///< per layer: the page stays about a megabyte
constexpr std::size_t kViewerMaxScenes = 6;     ///< the first ones by file name go on the page

struct ViewerLayer {
  std::string name;
  render::Rgb color;
  Points points;  ///< [m]
};

struct ViewerScene {
  std::string title, caption;
  render::DataFrame frame = render::DataFrame::camera;  ///< sets the initial view (from behind)
  std::vector<ViewerLayer> clouds;                      ///< drawn as points
  std::vector<ViewerLayer> lines;                       ///< drawn as polylines on top
};

/// DIR/images/<kind>_<posture>_<subject>_<backend>.viewer.json (names as figure_path()).
std::string viewer_path(const std::string& out_dir, const std::string& kind,
                        const FigureLabel& label);

/// Writes the scene atomically (folder made if needed); clouds thinned to kViewerMaxPoints.
void write_viewer_scene(const std::string& path, const ViewerScene& scene);

/// Where three.js is looked for: `three_dir` if not empty, else $BATHBENCH_THREE_DIR, else the
/// source tree's reports/viewer/node_modules/three.
std::string three_dir_or_default(const std::string& three_dir);

/// The page's 3D view section, "" when DIR/images/ holds no scene. Throws std::runtime_error
/// naming a scene file that is not bathbench.viewer/1.
std::string viewer_section(const std::string& out_dir, const std::string& three_dir);

/// Whole-line comments, blank lines and indentation removed: three's sources shrink from 2.1 to
/// 1.2 MB. Only lines that start (after indentation) with a comment are touched, so code, strings
/// and the GLSL in template literals (whose comment lines are GLSL comments) are unchanged.
std::string strip_comment_lines(const std::string& js);

}  // namespace bathbench::report
