#include "reports/html/viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "reports/html/markdown.hpp"

namespace bathbench::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "bathbench.viewer/1";

// The viewer: an ES module that loads the inlined three.js from blob: URLs (ES modules cannot
// be inlined as such), draws the scene's layers and orbits on drag and wheel. It sets
// data-viewer-status ("drawn" or "error: ..."), -points (shown at first), -ink (non-background
// pixels read back from the GL buffer after the first frame) and -rect on the host element.
constexpr const char* kViewerJs = R"js(
// bathbench's 3D viewer (reports/html/viewer.cpp inlines this script, and three.js, into
// report.html). three.js arrives as two text blocks; ES modules cannot be inlined as such, so
// each becomes a blob: URL, with three.module.js's import of './three.core.js' pointed at the
// core's blob. Everything else is plain WebGL through three: points, lines, a small orbit
// control of our own. The host element's data-viewer-* attributes say what was drawn (the
// screenshot test reads them).
const host = document.getElementById('bb-viewer');
const status = (s) => { host.dataset.viewerStatus = s; };
try {
  const text = (id) => document.getElementById(id).textContent;
  const blob = (s) => URL.createObjectURL(new Blob([s], {type: 'text/javascript'}));
  const core = blob(text('bb-three-core'));
  const THREE = await import(blob(text('bb-three-module').split("'./three.core.js'").join("'" + core + "'")));
  const scenes = JSON.parse(text('bb-viewer-data'));
  const pick = document.getElementById('bb-viewer-scene');
  const legend = document.getElementById('bb-viewer-legend');
  const caption = document.getElementById('bb-viewer-caption');
  const renderer = new THREE.WebGLRenderer({antialias: false, preserveDrawingBuffer: true});
  renderer.setPixelRatio(1);
  renderer.setSize(host.clientWidth, host.clientHeight);
  host.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(30, host.clientWidth / host.clientHeight, 0.01, 100);
  // Orbit state: angles from the initial view (from behind, as the camera sees the back).
  const orbit = {theta: 0, phi: 0, dist: 1, target: new THREE.Vector3(), back: new THREE.Vector3(),
                 up: new THREE.Vector3(), right: new THREE.Vector3()};
  let points = 0;
  const draw = () => {
    const o = orbit, c = Math.cos(o.phi);
    const dir = o.back.clone().multiplyScalar(c * Math.cos(o.theta))
                    .addScaledVector(o.right, c * Math.sin(o.theta)).addScaledVector(o.up, Math.sin(o.phi));
    camera.position.copy(o.target).addScaledVector(dir, o.dist);
    camera.up.copy(o.up);
    camera.lookAt(o.target);
    renderer.render(scene, camera);
  };
  const show = (k) => {
    scene.clear();
    const s = scenes[k];
    caption.textContent = s.caption;
    legend.textContent = '';
    const box = new THREE.Box3();
    points = 0;
    // The target and the first aligned cloud shown at first (the others a click away, so the
    // clouds do not start as one speckle); every line shown.
    for (const [idx, layer] of s.clouds.concat(s.lines).entries()) {
      const xyz = new Float32Array(layer.points_mm.length);
      for (let i = 0; i < xyz.length; ++i) xyz[i] = layer.points_mm[i] / 1000;
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
      g.computeBoundingBox();
      box.union(g.boundingBox);
      const isLine = s.lines.includes(layer);
      const obj = isLine
          ? new THREE.Line(g, new THREE.LineBasicMaterial({color: layer.color}))
          : new THREE.Points(g, new THREE.PointsMaterial({color: layer.color, size: 3, sizeAttenuation: false}));
      obj.visible = isLine || idx < 2;
      if (isLine) obj.renderOrder = 1, obj.material.depthTest = false;
      else if (obj.visible) points += xyz.length / 3;
      scene.add(obj);
      const label = document.createElement('label');
      const box_ = document.createElement('input');
      box_.type = 'checkbox';
      box_.checked = obj.visible;
      box_.onchange = () => { obj.visible = box_.checked; draw(); };
      const swatch = document.createElement('span');
      swatch.style.cssText = 'display:inline-block;width:12px;height:12px;margin:0 4px;background:' + layer.color;
      label.append(box_, swatch, layer.name);
      legend.append(label);
    }
    // From behind the person: the camera frame looks along +z with y down; the chair frame along
    // -Z with Y up (DESIGN.md, frames).
    const chair = s.frame === 'chair';
    orbit.up.set(0, chair ? 1 : -1, 0);
    orbit.back.set(0, 0, chair ? 1 : -1);
    orbit.right.crossVectors(orbit.up, orbit.back);
    box.getCenter(orbit.target);
    const size = box.getSize(new THREE.Vector3()).length();
    orbit.dist = 1.2 * size / Math.tan(camera.fov * Math.PI / 360) / 2 + 0.01;
    orbit.theta = 0;
    orbit.phi = 0;
    draw();
  };
  scenes.forEach((s, k) => pick.add(new Option(s.title, k)));
  pick.onchange = () => show(Number(pick.value));
  let drag = null;
  host.addEventListener('pointerdown', (e) => { drag = [e.clientX, e.clientY]; host.setPointerCapture(e.pointerId); });
  host.addEventListener('pointerup', () => { drag = null; });
  host.addEventListener('pointermove', (e) => {
    if (!drag) return;
    orbit.theta -= (e.clientX - drag[0]) * 0.01;
    orbit.phi = Math.max(-1.5, Math.min(1.5, orbit.phi + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    draw();
  });
  host.addEventListener('wheel', (e) => {
    e.preventDefault();
    orbit.dist *= Math.exp(e.deltaY * 0.001);
    draw();
  }, {passive: false});
  show(0);
  // What the first frame drew, read back from the GL buffer: pixels that are not background.
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let ink = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250) ++ink;
  const r = renderer.domElement.getBoundingClientRect();
  host.dataset.viewerPoints = String(points);
  host.dataset.viewerInk = String(ink);
  host.dataset.viewerRect = [r.left + window.scrollX, r.top + window.scrollY, r.width, r.height].map(Math.round).join(',');
  status('drawn');
} catch (e) {
  status('error: ' + e.message);
  host.textContent = '3D viewer failed: ' + e.message;
}
)js";

std::string hex(render::Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

json layer_json(const ViewerLayer& l, bool thin) {
  json xyz = json::array();
  const std::size_t step = thin && l.points.size() > kViewerMaxPoints
                               ? (l.points.size() + kViewerMaxPoints - 1) / kViewerMaxPoints
                               : 1;
  for (std::size_t k = 0; k < l.points.size(); k += step) {
    const Eigen::Vector3f& p = l.points[k];
    if (!p.allFinite()) continue;
    for (int a = 0; a < 3; ++a) xyz.push_back(static_cast<int>(std::lround(p[a] * 1000.0f)));
  }
  return {{"name", l.name}, {"color", hex(l.color)}, {"points_mm", std::move(xyz)}};
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("report: cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A script element's text ends at the first "</script"; "<!--" changes how the parser reads
// it. three.js 0.187 holds neither; a file that does is not inlined.
bool safe_in_script(const std::string& text) {
  const std::string l = lower(text);
  return l.find("</script") == std::string::npos && l.find("<!--") == std::string::npos &&
         l.find("<script") == std::string::npos;
}

std::string missing(const std::string& why) {
  return "<section id=\"viewer\"><h2>3D view</h2>\n<p class=\"note\" id=\"bb-viewer-missing\">The "
         "interactive 3D view of the back, the aligned clouds and the path would be here, but " +
         escape_html(why) +
         " Install it with <code>npm ci</code> in <code>reports/viewer/</code> (scripts/setup.sh "
         "does this; it needs npm) and write the report again (<code>bathbench run</code> or "
         "<code>bathbench merge</code>), or point <code>BATHBENCH_THREE_DIR</code> at an "
         "unpacked <code>three</code> 0.187.0 package.</p>\n</section>\n";
}

}  // namespace

std::string viewer_path(const std::string& out_dir, const std::string& kind,
                        const FigureLabel& label) {
  fs::path p = figure_path(out_dir, kind, label);
  return p.replace_extension(".viewer.json").string();
}

void write_viewer_scene(const std::string& path, const ViewerScene& scene) {
  json clouds = json::array(), lines = json::array();
  for (const auto& l : scene.clouds) clouds.push_back(layer_json(l, true));
  for (const auto& l : scene.lines) lines.push_back(layer_json(l, false));
  const json j = {{"format", kFormat},
                  {"title", scene.title},
                  {"caption", scene.caption},
                  {"frame", scene.frame == render::DataFrame::chair ? "chair" : "camera"},
                  {"clouds", std::move(clouds)},
                  {"lines", std::move(lines)}};
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  write_file_atomically(path, j.dump() + "\n");
}

std::string three_dir_or_default(const std::string& three_dir) {
  if (!three_dir.empty()) return three_dir;
  if (const char* env = std::getenv("BATHBENCH_THREE_DIR"); env && *env) return env;
  return BATHBENCH_SOURCE_DIR "/reports/viewer/node_modules/three";
}

std::string strip_comment_lines(const std::string& js) {
  std::string out;
  std::istringstream in(js);
  std::string line;
  bool in_block = false;
  while (std::getline(in, line)) {
    const std::size_t b = line.find_first_not_of(" \t\r");
    std::string t = b == std::string::npos ? "" : line.substr(b);
    if (in_block) {
      const std::size_t e = t.find("*/");
      if (e == std::string::npos) continue;
      in_block = false;
      t = t.substr(e + 2);
      const std::size_t r = t.find_first_not_of(" \t\r");
      t = r == std::string::npos ? "" : t.substr(r);
    }
    if (t.empty() || t.rfind("//", 0) == 0) continue;
    if (t.rfind("/*", 0) == 0) {
      const std::size_t e = t.find("*/", 2);
      if (e == std::string::npos) {
        in_block = true;
        continue;
      }
      const std::string rest = t.substr(e + 2);
      if (rest.find_first_not_of(" \t\r") == std::string::npos) continue;
    }
    out += t;
    out += '\n';
  }
  return out;
}

std::string viewer_section(const std::string& out_dir, const std::string& three_dir) {
  const fs::path dir = fs::path(out_dir) / "images";
  std::vector<fs::path> files;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      const std::string suffix = ".viewer.json";
      if (e.is_regular_file() && name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        files.push_back(e.path());
      }
    }
  }
  if (files.empty()) return "";
  std::sort(files.begin(), files.end());
  if (files.size() > kViewerMaxScenes) files.resize(kViewerMaxScenes);
  json scenes = json::array();
  for (const auto& f : files) {
    json j;
    try {
      j = json::parse(read_text(f));
    } catch (const json::exception& e) {
      throw std::runtime_error("report: " + f.string() + " is not JSON: " + e.what());
    }
    if (!j.is_object() || j.value("format", "") != kFormat || !j.contains("clouds")) {
      throw std::runtime_error("report: " + f.string() + " is not a " + kFormat + " scene");
    }
    scenes.push_back(std::move(j));
  }
  const fs::path three(three_dir_or_default(three_dir));
  const fs::path core = three / "build" / "three.core.js",
                 module = three / "build" / "three.module.js";
  if (!fs::is_regular_file(core) || !fs::is_regular_file(module)) {
    return missing("three.js was not found at " + three.string() + ".");
  }
  const std::string core_js = strip_comment_lines(read_text(core));
  const std::string module_js = strip_comment_lines(read_text(module));
  if (!safe_in_script(core_js) || !safe_in_script(module_js)) {
    return missing("the three.js files at " + three.string() +
                   " cannot be inlined (they hold "
                   "\"</script\" or \"<!--\").");
  }
  // JSON inside a script element: "<" escaped, so no "</script" can end it early.
  std::string data = scenes.dump();
  std::string safe;
  for (char c : data) safe += c == '<' ? std::string("\\u003c") : std::string(1, c);
  std::ostringstream s;
  s << "<section id=\"viewer\"><h2>3D view</h2>\n"
    << "<p>Drag to orbit, wheel to zoom; the boxes show or hide a layer. Scene: <select "
       "id=\"bb-viewer-scene\"></select> <span id=\"bb-viewer-legend\"></span></p>\n"
    << "<div id=\"bb-viewer\" data-viewer-status=\"loading\" style=\"width:100%;max-width:1000px;"
       "height:560px;border:1px solid #ddd;touch-action:none\"></div>\n"
    << "<p id=\"bb-viewer-caption\" style=\"font-size:13px\"></p>\n"
    << "<script type=\"application/json\" id=\"bb-viewer-data\">" << safe << "</script>\n"
    << "<script type=\"text/plain\" id=\"bb-three-core\">" << core_js << "</script>\n"
    << "<script type=\"text/plain\" id=\"bb-three-module\">" << module_js << "</script>\n"
    << "<script type=\"module\">" << kViewerJs << "</script>\n</section>\n";
  return s.str();
}

}  // namespace bathbench::report
