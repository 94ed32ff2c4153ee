#include "datasets/sequence/scenario.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/untrusted_input.hpp"
#include "datasets/synthetic/aging.hpp"

namespace bathbench {
namespace {

using nlohmann::json;

constexpr const char* kScenarioFormat = "bathbench.scenario/1";
constexpr const char* kSessionFormat = "bathbench.session/1";
constexpr double kPi = 3.14159265358979323846;

// The five trunk/arm angles a scenario may set, as they are spelled in the file.
const char* const kAngleKeys[] = {"flexion_deg", "lateral_bend_deg", "axial_twist_deg",
                                  "trunk_recline_deg", "arm_swing_deg"};

double* angle_field(Posture& p, const std::string& key) {
  if (key == "flexion_deg") return &p.flexion_deg;
  if (key == "lateral_bend_deg") return &p.lateral_bend_deg;
  if (key == "axial_twist_deg") return &p.axial_twist_deg;
  if (key == "trunk_recline_deg") return &p.trunk_recline_deg;
  if (key == "arm_swing_deg") return &p.arm_swing_deg;
  return nullptr;
}

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what);

// `subject` is a preset name or an object of fields; in the schema it is always the object. Null
// fields take the preset's value (a custom subject without a preset must give them).
json subject_schema(const std::string& preset) {
  return json{{"preset", preset},   {"name", ""}, {"height_m", nullptr},
              {"mass_kg", nullptr}, {"sex", ""},  {"age_years", nullptr}};
}

// The file's or an override's `subject` as the schema's object: "s2" -> {"preset": "s2"}; an
// object without a preset is a custom subject ({"preset": ""}).
json subject_object(const json& value, const std::string& origin) {
  if (value.is_string()) return json{{"preset", value}};
  if (!value.is_object()) {
    fail(origin, "subject",
         std::string("expected a preset name (s1, s2) or an object of fields, got ") +
             value.type_name());
  }
  json out = value;
  if (!out.contains("preset")) out["preset"] = "";
  return out;
}

// Every key a scenario may hold, with its default: the schema. A null default (motion.end.*)
// means "same as the start posture" and accepts a number.
json defaults() {
  const Scenario s;
  json posture = json::object();
  json end = json::object();
  for (const char* k : kAngleKeys) {
    posture[k] = 0.0;
    end[k] = nullptr;
  }
  return json{
      {"format", kScenarioFormat},
      {"name", ""},
      {"posture", ""},
      {"description", ""},
      {"subject", subject_schema(s.subject)},
      {"body", s.body},
      {"seed", s.seed},
      {"duration_s", s.duration_s},
      {"fps", s.fps},
      {"frames", s.frames},
      {"motion",
       {{"joint", "none"},
        {"amplitude_deg", 0.0},
        {"start", posture},
        {"end", end},
        {"rigid",
         {{"axis", {0.0, 1.0, 0.0}}, {"angle_deg", 0.0}, {"translation_mm", {0.0, 0.0, 0.0}}}}}},
      {"start_hold_s", s.start_hold_s},
      {"segments", json::array()},
      {"drift",
       {{"trunk_sigma_deg", s.drift.trunk_sigma_deg},
        {"arm_sigma_deg", s.drift.arm_sigma_deg},
        {"pelvis_sigma_mm", s.drift.pelvis_sigma_m * 1e3},
        {"tau_s", s.drift.tau_s}}},
      {"breathing", {{"amount", s.breathing.amount}, {"rate_hz", s.breathing.rate_hz}}},
      {"sway", {{"amplitude_mm", s.sway.amplitude_m * 1e3}, {"period_s", s.sway.period_s}}},
      {"noise",
       {{"model", "ideal"},
        {"d455",
         {{"correlation_length_px", s.noise.d455.correlation_length_px},
          {"disparity_step_px", s.noise.d455.disparity_step_px},
          {"bias_d_px", s.noise.d455.bias_d_px},
          {"grazing_start_deg", s.noise.d455.grazing_start_deg},
          {"grazing_full_deg", s.noise.d455.grazing_full_deg},
          {"patch_share", s.noise.d455.patch_share},
          {"patch_size_px", s.noise.d455.patch_size_px}}},
        {"enabled", s.noise.enabled},
        {"sigma_d_px", s.noise.sigma_d_px},
        {"baseline_mm", s.noise.baseline_m * 1e3},
        {"quantization_mm", s.noise.quantization_m * 1e3},
        {"min_depth_m", s.noise.min_depth_m},
        {"max_depth_m", s.noise.max_depth_m},
        {"dropout_share", s.noise.dropout_share},
        {"flying_share", s.noise.flying_share},
        {"edge_threshold_mm", s.noise.edge_threshold_m * 1e3}}},
      {"camera",
       {{"model", s.camera.model},
        {"width", s.camera.width},
        {"height", s.camera.height},
        {"hfov_deg", s.camera.hfov_deg},
        {"vfov_deg", s.camera.vfov_deg},
        {"distance_to_back_mm", s.camera.distance_to_back_m * 1e3},
        {"height_above_seat_mm", s.camera.height_above_seat_m * 1e3},
        {"pitch_down_deg", s.camera.pitch_down_deg}}},
      {"occluder",
       {{"enabled", s.occluder.enabled},
        {"brush_diameter_mm", s.occluder.brush_diameter_m * 1e3},
        {"brush_thickness_mm", s.occluder.brush_thickness_m * 1e3},
        {"gap_mm", s.occluder.gap_m * 1e3},
        {"wrist_length_mm", s.occluder.wrist_length_m * 1e3},
        {"arm_diameter_mm", s.occluder.arm_diameter_m * 1e3},
        {"base_mm",
         {s.occluder.base_m.x() * 1e3, s.occluder.base_m.y() * 1e3, s.occluder.base_m.z() * 1e3}},
        {"period_s", s.occluder.period_s},
        {"strokes", s.occluder.strokes}}},
  };
}

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw std::invalid_argument(origin + ": " + key + ": " + what);
}

const char* type_name(const json& j) {
  if (j.is_null()) return "a number";  // a null default (motion.end.*) takes a number
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

bool same_kind(const json& base, const json& value) {
  if (base.is_null()) return value.is_null() || value.is_number();
  if (base.is_number()) return value.is_number();
  if (base.is_boolean()) return value.is_boolean();
  if (base.is_string()) return value.is_string();
  if (base.is_array()) return value.is_array();
  return value.is_object();
}

// Copies `patch` into `base`, refusing keys the schema does not have and values of the wrong type.
void merge(json& base, const json& patch, const std::string& prefix, const std::string& origin) {
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (!base.contains(it.key())) fail(origin, key, "unknown key");
    json& slot = base[it.key()];
    if (!same_kind(slot, *it)) {
      fail(origin, key, std::string("expected ") + type_name(slot) + ", got " + it->type_name());
    }
    if (slot.is_object()) {
      merge(slot, *it, key, origin);
    } else {
      slot = *it;
    }
  }
}

// --set key=value: the value's type is the schema's type at that key.
void apply_override(json& root, const std::string& text, const std::string& origin,
                    std::map<std::string, std::string>& set) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail(origin, "--set " + text, "expected key=value");
  }
  const std::string key = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  if (key == "subject") {  // a preset name or a JSON object of fields: replaces the subject
    json given = value;
    if (!value.empty() && value.front() == '{') {
      try {
        given = json::parse(value);
      } catch (const json::exception&) {
        fail(origin, key, "expected a preset name or a JSON object, got '" + value + "'");
      }
    }
    root["subject"] = subject_schema("");
    merge(root["subject"], subject_object(given, origin), key, origin);
    set[key] = value;
    return;
  }
  json* slot = &root;
  std::stringstream parts(key);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (!slot->is_object() || !slot->contains(part)) fail(origin, key, "unknown key");
    slot = &(*slot)[part];
  }
  json parsed;
  if (slot->is_string()) {
    parsed = value;
  } else {
    try {
      parsed = json::parse(value);
    } catch (const json::exception&) {
      fail(origin, key, std::string("expected ") + type_name(*slot) + ", got '" + value + "'");
    }
    if (!same_kind(*slot, parsed)) {
      fail(origin, key, std::string("expected ") + type_name(*slot) + ", got '" + value + "'");
    }
  }
  if (slot->is_object()) {
    merge(*slot, parsed, key, origin);
  } else {
    *slot = parsed;
  }
  set[key] = value;
}

// Typed, range-checked reads from the merged document.
struct Reader {
  const json& root;
  const std::string& origin;
  std::string prefix;  ///< put before every key in messages ("segments[2].")

  const json& at(const std::string& key) const {
    const json* j = &root;
    std::stringstream parts(key);
    std::string part;
    while (std::getline(parts, part, '.')) j = &j->at(part);
    return *j;
  }
  double number(const std::string& key, double lo, double hi) const {
    const double v = at(key).get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os << "must be in [" << lo << ", " << hi << "], got " << v;
      fail(origin, prefix + key, os.str());
    }
    return v;
  }
  int64_t integer(const std::string& key, int64_t lo, int64_t hi) const {
    const json& j = at(key);
    const double v = j.get<double>();
    if (std::floor(v) != v) fail(origin, prefix + key, "expected an integer, got " + j.dump());
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
      std::ostringstream os;
      os << "must be in [" << lo << ", " << hi << "], got " << j.dump();
      fail(origin, prefix + key, os.str());
    }
    return j.is_number_unsigned() ? static_cast<int64_t>(j.get<uint64_t>()) : j.get<int64_t>();
  }
  std::string text(const std::string& key) const { return at(key).get<std::string>(); }
  Eigen::Vector3d vec3(const std::string& key, double scale) const {
    const json& j = at(key);
    if (j.size() != 3)
      fail(origin, prefix + key, "expected 3 numbers, got " + std::to_string(j.size()));
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      if (!j[i].is_number())
        fail(origin, prefix + key, std::string("expected 3 numbers, got a ") + j[i].type_name());
      v[i] = j[i].get<double>() * scale;
      if (!std::isfinite(v[i])) fail(origin, prefix + key, "not finite");
    }
    return v;
  }
};

// A session's segments: each an object with posture, amplitude_deg, duration_s and hold_s.
std::vector<SessionSegment> read_segments(const json& list, const std::string& origin) {
  std::vector<SessionSegment> segments;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "segments[" + std::to_string(i) + "]";
    const json& j = list[i];
    if (!j.is_object()) fail(origin, key, std::string("expected an object, got ") + j.type_name());
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() != "posture" && it.key() != "amplitude_deg" && it.key() != "duration_s" &&
          it.key() != "hold_s") {
        fail(origin, key + "." + it.key(), "unknown key");
      }
    }
    const json full = {{"posture", j.value("posture", json())},
                       {"amplitude_deg", j.value("amplitude_deg", json(0.0))},
                       {"duration_s", j.value("duration_s", json())},
                       {"hold_s", j.value("hold_s", json(0.0))}};
    if (!full["posture"].is_string()) fail(origin, key + ".posture", "missing (a string)");
    if (!full["duration_s"].is_number()) fail(origin, key + ".duration_s", "missing (a number)");
    for (const char* f : {"amplitude_deg", "hold_s"}) {
      if (!full[f].is_number()) fail(origin, key + "." + f, "expected a number");
    }
    const Reader r{full, origin, key + "."};
    SessionSegment seg;
    seg.posture = r.text("posture");
    seg.amplitude_deg = r.number("amplitude_deg", -90.0, 90.0);
    seg.duration_s = r.number("duration_s", 0.1, 600.0);
    seg.hold_s = r.number("hold_s", 0.0, 3600.0);
    try {
      (void)segment_target(seg);
    } catch (const std::invalid_argument& e) {
      fail(origin, key + ".posture", e.what());
    }
    segments.push_back(seg);
  }
  return segments;
}

// "f160cm50kg80y": a name for a subject given by fields (usable in file names).
std::string subject_label(const Subject& p) {
  std::ostringstream os;
  os << (p.sex == "female" ? 'f' : 'm') << std::lround(p.stature_m * 100.0) << "cm"
     << std::lround(p.mass_kg) << "kg" << std::lround(p.age_years) << 'y';
  return os.str();
}

void read_subject(const Reader& r, Scenario& s) {
  const std::string& origin = r.origin;
  const std::string preset = r.text("subject.preset");
  Subject& p = s.person;
  if (!preset.empty()) {
    try {
      p = subject_preset(preset);
    } catch (const std::exception& e) {
      fail(origin, "subject", e.what());
    }
  } else {
    for (const char* k : {"height_m", "mass_kg"}) {
      if (r.at(std::string("subject.") + k).is_null())
        fail(origin, std::string("subject.") + k, "missing (a subject without a preset needs it)");
    }
    if (r.text("subject.sex").empty())
      fail(origin, "subject.sex", "missing (a subject without a preset needs it)");
  }
  bool fields = preset.empty();
  if (!r.at("subject.height_m").is_null()) {
    p.stature_m = r.number("subject.height_m", 1.2, 2.2);
    fields = true;
  }
  if (!r.at("subject.mass_kg").is_null()) {
    p.mass_kg = r.number("subject.mass_kg", 30.0, 200.0);
    fields = true;
  }
  if (const std::string sex = r.text("subject.sex"); !sex.empty()) {
    if (sex != "female" && sex != "male")
      fail(origin, "subject.sex", "expected \"female\" or \"male\", got \"" + sex + "\"");
    p.sex = sex;
    fields = true;
  }
  if (!r.at("subject.age_years").is_null()) {
    p.age_years = r.number("subject.age_years", 18.0, 100.0);
    fields = true;
  }
  const std::string name = r.text("subject.name");
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
      fail(origin, "subject.name", "letters, digits, '_' and '-' only, got \"" + name + "\"");
  }
  p.name = !name.empty() ? name : fields ? subject_label(p) : preset;
  s.subject = p.name;
  s.custom_subject = fields;
}

Scenario to_scenario(const json& root, const std::string& origin, bool duration_given) {
  const Reader r{root, origin, ""};
  Scenario s;
  const std::string format = r.text("format");
  if (format != kScenarioFormat && format != kSessionFormat) {
    fail(origin, "format",
         std::string("expected \"") + kScenarioFormat + "\" or \"" + kSessionFormat + "\", got \"" +
             format + "\"");
  }
  s.session = format == kSessionFormat;
  s.name = r.text("name");
  s.posture = r.text("posture");
  if (s.name.empty()) fail(origin, "name", "missing or empty");
  if (s.posture.empty()) fail(origin, "posture", "missing or empty");
  read_subject(r, s);
  s.body = r.text("body");
  if (s.body != "procedural" && s.body.rfind("makehuman:", 0) != 0) {
    fail(origin, "body",
         "expected \"procedural\" or \"makehuman:PATH[,target=NAME]\", got \"" + s.body + "\"");
  }
  s.seed = static_cast<uint64_t>(r.integer("seed", 0, int64_t{1} << 53));
  s.start_hold_s = r.number("start_hold_s", 0.0, 3600.0);
  s.segments = read_segments(r.at("segments"), origin);
  if (s.session) {
    if (s.segments.empty()) fail(origin, "segments", "a session needs at least one segment");
    if (duration_given) fail(origin, "duration_s", "is computed from a session's segments");
    s.duration_s = session_duration_s(s.start_hold_s, s.segments);
    if (s.duration_s > 3600.0) fail(origin, "segments", "more than 3600 s in all");
  } else {
    if (!s.segments.empty())
      fail(origin, "segments", "only a session (" + std::string(kSessionFormat) + ") has segments");
    if (s.start_hold_s != 0.0) fail(origin, "start_hold_s", "only a session has start_hold_s");
    s.duration_s = r.number("duration_s", 0.01, 3600.0);
  }
  s.fps = r.number("fps", 0.1, 1000.0);
  s.frames = static_cast<int>(r.integer("frames", 0, 100000));
  if (s.frames == 1) fail(origin, "frames", "must be 0 (from duration and fps) or at least 2");
  if (s.frame_count() > 100000) fail(origin, "duration_s", "more than 100000 frames");

  constexpr double kMaxAngle = 90.0;
  for (const char* k : kAngleKeys) {
    *angle_field(s.motion.start, k) =
        r.number(std::string("motion.start.") + k, -kMaxAngle, kMaxAngle);
  }
  s.motion.end = s.motion.start;
  for (const char* k : kAngleKeys) {
    const std::string key = std::string("motion.end.") + k;
    if (!r.at(key).is_null()) *angle_field(s.motion.end, k) = r.number(key, -kMaxAngle, kMaxAngle);
  }
  s.motion.joint = r.text("motion.joint");
  s.motion.amplitude_deg = r.number("motion.amplitude_deg", -kMaxAngle, kMaxAngle);
  if (s.motion.joint == "none") {
    if (s.motion.amplitude_deg != 0.0) {
      fail(origin, "motion.amplitude_deg", "needs motion.joint (it is \"none\")");
    }
  } else {
    const std::string key = s.motion.joint + "_deg";
    double* end_angle = angle_field(s.motion.end, key);
    if (end_angle == nullptr) {
      fail(origin, "motion.joint",
           "expected none, flexion, lateral_bend, axial_twist, trunk_recline or arm_swing, got \"" +
               s.motion.joint + "\"");
    }
    if (!r.at("motion.end." + key).is_null()) {
      fail(origin, "motion.end." + key, "is set by motion.amplitude_deg (motion.joint)");
    }
    *end_angle = *angle_field(s.motion.start, key) + s.motion.amplitude_deg;
    if (std::abs(*end_angle) > kMaxAngle) {
      fail(origin, "motion.amplitude_deg", "start + amplitude leaves [-90, 90] degrees");
    }
  }
  if (s.session && s.motion.joint != "none") {
    fail(origin, "motion.joint", "a session moves through its segments (motion.start only)");
  }
  const Eigen::Vector3d axis = r.vec3("motion.rigid.axis", 1.0);
  if (axis.norm() < 1e-9) fail(origin, "motion.rigid.axis", "must not be zero");
  s.motion.rigid_axis = axis.normalized();
  s.motion.rigid_angle_deg = r.number("motion.rigid.angle_deg", -180.0, 180.0);
  s.motion.rigid_translation_m = r.vec3("motion.rigid.translation_mm", 1e-3);
  if (s.motion.rigid_translation_m.norm() > 1.0) {
    fail(origin, "motion.rigid.translation_mm", "must be at most 1000 mm long");
  }

  if (s.session && (s.motion.rigid_angle_deg != 0.0 || !s.motion.rigid_translation_m.isZero())) {
    fail(origin, "motion.rigid", "is for posture scenarios, not sessions");
  }
  s.drift.trunk_sigma_deg = r.number("drift.trunk_sigma_deg", 0.0, 10.0);
  s.drift.arm_sigma_deg = r.number("drift.arm_sigma_deg", 0.0, 30.0);
  s.drift.pelvis_sigma_m = r.number("drift.pelvis_sigma_mm", 0.0, 50.0) * 1e-3;
  s.drift.tau_s = r.number("drift.tau_s", 0.5, 60.0);

  s.breathing.amount = r.number("breathing.amount", 0.0, 1.0);
  s.breathing.rate_hz = r.number("breathing.rate_hz", 0.01, 2.0);
  s.sway.amplitude_m = r.number("sway.amplitude_mm", 0.0, 100.0) * 1e-3;
  s.sway.period_s = r.number("sway.period_s", 0.5, 600.0);

  DepthNoiseSettings& n = s.noise;
  n.enabled = r.at("noise.enabled").get<bool>();
  n.sigma_d_px = r.number("noise.sigma_d_px", 0.0, 5.0);
  n.baseline_m = r.number("noise.baseline_mm", 1.0, 1000.0) * 1e-3;
  n.quantization_m = r.number("noise.quantization_mm", 0.0, 100.0) * 1e-3;
  n.min_depth_m = r.number("noise.min_depth_m", 0.0, 100.0);
  n.max_depth_m = r.number("noise.max_depth_m", 0.01, 100.0);
  if (n.max_depth_m <= n.min_depth_m)
    fail(origin, "noise.max_depth_m", "must exceed noise.min_depth_m");
  n.dropout_share = r.number("noise.dropout_share", 0.0, 1.0);
  n.flying_share = r.number("noise.flying_share", 0.0, 1.0);
  n.edge_threshold_m = r.number("noise.edge_threshold_mm", 1.0, 10000.0) * 1e-3;
  const std::string model = r.text("noise.model");
  if (model != "ideal" && model != "d455") {
    fail(origin, "noise.model", "expected \"ideal\" or \"d455\", got \"" + model + "\"");
  }
  n.model = model == "d455" ? NoiseModel::kD455 : NoiseModel::kIdeal;
  if (n.model == NoiseModel::kIdeal && r.at("noise.d455") != defaults().at("noise").at("d455")) {
    fail(origin, "noise.d455", "is set, but noise.model is \"ideal\" (set noise.model=d455)");
  }
  D455NoiseSettings& d = n.d455;
  d.correlation_length_px = r.number("noise.d455.correlation_length_px", 0.0, 20.0);
  d.disparity_step_px = r.number("noise.d455.disparity_step_px", 0.0, 1.0);
  d.bias_d_px = r.number("noise.d455.bias_d_px", -1.0, 1.0);
  d.grazing_start_deg = r.number("noise.d455.grazing_start_deg", 0.0, 90.0);
  d.grazing_full_deg = r.number("noise.d455.grazing_full_deg", 0.0, 90.0);
  if (d.grazing_full_deg <= d.grazing_start_deg) {
    fail(origin, "noise.d455.grazing_full_deg", "must exceed noise.d455.grazing_start_deg");
  }
  d.patch_share = r.number("noise.d455.patch_share", 0.0, 0.5);
  d.patch_size_px = r.number("noise.d455.patch_size_px", 0.5, 50.0);

  CameraSettings& c = s.camera;
  c.model = r.text("camera.model");
  c.width = static_cast<int>(r.integer("camera.width", 16, 8192));
  c.height = static_cast<int>(r.integer("camera.height", 16, 8192));
  c.hfov_deg = r.number("camera.hfov_deg", 10.0, 170.0);
  c.vfov_deg = r.number("camera.vfov_deg", 10.0, 170.0);
  c.distance_to_back_m = r.number("camera.distance_to_back_mm", 100.0, 10000.0) * 1e-3;
  c.height_above_seat_m = r.number("camera.height_above_seat_mm", -2000.0, 3000.0) * 1e-3;
  c.pitch_down_deg = r.number("camera.pitch_down_deg", -60.0, 60.0);

  OccluderSettings& o = s.occluder;
  o.enabled = r.at("occluder.enabled").get<bool>();
  if (!o.enabled) {
    json given = r.at("occluder");
    given.erase("enabled");
    json schema = defaults().at("occluder");
    schema.erase("enabled");
    if (given != schema) {
      fail(origin, "occluder", "is set, but occluder.enabled is false (set occluder.enabled=true)");
    }
  }
  o.brush_diameter_m = r.number("occluder.brush_diameter_mm", 10.0, 500.0) * 1e-3;
  o.brush_thickness_m = r.number("occluder.brush_thickness_mm", 1.0, 500.0) * 1e-3;
  o.gap_m = r.number("occluder.gap_mm", 0.0, 200.0) * 1e-3;
  o.wrist_length_m = r.number("occluder.wrist_length_mm", 1.0, 1000.0) * 1e-3;
  o.arm_diameter_m = r.number("occluder.arm_diameter_mm", 10.0, 500.0) * 1e-3;
  o.base_m = r.vec3("occluder.base_mm", 1e-3);
  if (o.base_m.norm() > 5.0) fail(origin, "occluder.base_mm", "must be within 5000 mm of the seat");
  o.period_s = r.number("occluder.period_s", 0.1, 3600.0);
  o.strokes = static_cast<int>(r.integer("occluder.strokes", 0, 100));
  return s;
}

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(kPi * s);  // zero velocity at both ends
}

}  // namespace

int Scenario::frame_count() const {
  if (frames > 0) return frames;
  return static_cast<int>(std::lround(duration_s * fps)) + 1;
}

double Scenario::frame_time_s(int index) const {
  const int n = frame_count();
  return n < 2 ? 0.0 : duration_s * static_cast<double>(index) / static_cast<double>(n - 1);
}

Scenario parse_scenario(const std::string& json_text, const std::string& origin,
                        const std::vector<std::string>& overrides) {
  json file;
  try {
    file = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(not_json_message(origin, json_text, e.byte));
  } catch (const json::out_of_range&) {  // a number beyond double
    throw std::invalid_argument(origin + ": not valid JSON: a number is out of range");
  }
  if (!file.is_object()) throw std::invalid_argument(origin + ": expected a JSON object");
  for (const char* required : {"format", "name"}) {
    if (!file.contains(required)) fail(origin, required, "missing");
  }
  json root = defaults();
  // A session's posture is "session" unless it says otherwise; a scenario must name one.
  if (file.at("format") == kSessionFormat) root["posture"] = "session";
  if (!file.contains("posture") && root["posture"] == "") fail(origin, "posture", "missing");
  if (file.contains("subject")) file["subject"] = subject_object(file["subject"], origin);
  merge(root, file, "", origin);
  std::map<std::string, std::string> set;
  for (const std::string& o : overrides) apply_override(root, o, origin, set);
  Scenario s = to_scenario(root, origin, file.contains("duration_s") || set.count("duration_s"));
  s.file = origin;
  s.set = std::move(set);
  s.effective_json = root.dump(2);
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = read_file(path);  // refuses a FIFO or directory without blocking
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string(e.what()) + " (scenario file)");
  }
  return parse_scenario(text, path, overrides);
}

double motion_progress(const Scenario& scenario, double t_s) {
  return smoothstep(t_s / scenario.duration_s);
}

Posture posture_at(const Scenario& scenario, double t_s) {
  Posture p;
  if (scenario.session) {
    p = session_posture_at(scenario.motion.start, scenario.start_hold_s, scenario.segments, t_s);
  } else {
    const double a = motion_progress(scenario, t_s);
    const Posture& p0 = scenario.motion.start;
    const Posture& p1 = scenario.motion.end;
    p.flexion_deg = p0.flexion_deg + a * (p1.flexion_deg - p0.flexion_deg);
    p.lateral_bend_deg = p0.lateral_bend_deg + a * (p1.lateral_bend_deg - p0.lateral_bend_deg);
    p.axial_twist_deg = p0.axial_twist_deg + a * (p1.axial_twist_deg - p0.axial_twist_deg);
    p.trunk_recline_deg = p0.trunk_recline_deg + a * (p1.trunk_recline_deg - p0.trunk_recline_deg);
    p.arm_swing_deg = p0.arm_swing_deg + a * (p1.arm_swing_deg - p0.arm_swing_deg);
  }
  p = age_limited(p, age_effects(scenario.person.age_years));
  // Breathing starts exhaled; sway starts centred (both zero at t = 0).
  p.breathing = scenario.breathing.amount *
                (0.5 - 0.5 * std::cos(2.0 * kPi * scenario.breathing.rate_hz * t_s));
  const double w = 2.0 * kPi / scenario.sway.period_s;
  p.sway_m = scenario.sway.amplitude_m *
             Eigen::Vector3d(std::sin(w * t_s), 0.0, 0.5 * std::sin(0.61 * w * t_s));
  add_drift(p, scenario.drift, scenario.seed, t_s);
  return p;
}

Eigen::Isometry3d rigid_motion_at(const Scenario& scenario, double t_s) {
  const double a = motion_progress(scenario, t_s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(a * scenario.motion.rigid_angle_deg * kPi / 180.0,
                                 scenario.motion.rigid_axis)
                   .toRotationMatrix();
  T.translation() = a * scenario.motion.rigid_translation_m;
  return T;
}

}  // namespace bathbench
