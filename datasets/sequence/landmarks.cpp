#include "datasets/sequence/landmarks.hpp"

#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"
#include "datasets/io/untrusted_input.hpp"

namespace bathbench {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& what) {
  throw std::runtime_error(file + ": " + key + ": " + what);
}

// NaN and Infinity are not JSON; a writer that emits them gets told so, not just "syntax error".
bool has_non_finite_word(const std::string& text) {
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (!std::isalpha(static_cast<unsigned char>(c))) continue;
    std::string word;
    while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])))
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i++])));
    --i;
    if (word.rfind("nan", 0) == 0 || word.rfind("inf", 0) == 0) return true;
  }
  return false;
}

// A name must be printable in messages and tables: letters, digits, '_', '-', '.'.
bool good_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return false;
  }
  return true;
}

json parse(const std::string& path, const std::string& text) {
  // nlohmann keeps the last of two equal keys silently; a marker given twice is an error here.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, check);
  } catch (const json::parse_error& e) {
    std::string message = not_json_message(path, text, e.byte);
    if (has_non_finite_word(text))
      message += " (NaN and Infinity are not JSON: leave an unseen marker out of that frame)";
    throw std::runtime_error(message);
  } catch (const json::out_of_range&) {
    throw std::runtime_error(path + ": not valid JSON: a number is out of range (not finite)");
  }
  if (!duplicate.empty()) {
    bad(path, shown_entry(duplicate), "given twice in one object");
  }
  return j;
}

void only_keys(const json& j, const std::set<std::string>& allowed, const std::string& file,
               const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (allowed.count(it.key()) == 0) bad(file, where + shown_entry(it.key()), "unknown key");
  }
}

}  // namespace

Landmarks read_landmarks(const std::string& path, int frame_count) {
  const std::string text = read_file(path);
  const json j = parse(path, text);
  if (!j.is_object()) bad(path, "(top level)", "expected an object");
  only_keys(j, {"format", "unit", "frames", "description"}, path, "");
  if (!j.contains("format") || !j.at("format").is_string()) bad(path, "format", "missing");
  const std::string format = j.at("format").get<std::string>();
  if (format != kLandmarksFormat) {
    bad(path, "format",
        "expected \"" + std::string(kLandmarksFormat) + "\", got " + shown_entry(format));
  }
  if (!j.contains("unit") || !j.at("unit").is_string())
    bad(path, "unit", "missing (\"m\" or \"mm\")");
  const std::string unit = j.at("unit").get<std::string>();
  if (unit != "m" && unit != "mm")
    bad(path, "unit", "expected \"m\" or \"mm\", got " + shown_entry(unit));
  const double to_m = unit == "mm" ? 1e-3 : 1.0;
  if (j.contains("description") && !j.at("description").is_string())
    bad(path, "description", "expected a string");
  if (!j.contains("frames") || !j.at("frames").is_array()) bad(path, "frames", "expected an array");

  Landmarks out;
  out.frames.resize(static_cast<std::size_t>(std::max(frame_count, 0)));
  std::vector<bool> seen(out.frames.size(), false);
  const json& frames = j.at("frames");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string where = "frames[" + std::to_string(k) + "]";
    const json& f = frames[k];
    if (!f.is_object()) bad(path, where, "expected an object {\"frame\": N, \"points\": {...}}");
    only_keys(f, {"frame", "points"}, path, where + ".");
    if (!f.contains("frame") || !f.at("frame").is_number_integer())
      bad(path, where + ".frame", "expected an integer frame index");
    const long long index = f.at("frame").get<long long>();
    if (index < 0 || index >= frame_count) {
      bad(path, where + ".frame",
          std::to_string(index) + " is not a frame of the sequence (0.." +
              std::to_string(frame_count - 1) + ")");
    }
    if (seen[static_cast<std::size_t>(index)])
      bad(path, where + ".frame", "frame " + std::to_string(index) + " is given twice");
    seen[static_cast<std::size_t>(index)] = true;
    if (!f.contains("points") || !f.at("points").is_object())
      bad(path, where + ".points", "expected an object {NAME: [x, y, z], ...}");
    LandmarkFrame& points = out.frames[static_cast<std::size_t>(index)];
    for (auto it = f.at("points").begin(); it != f.at("points").end(); ++it) {
      if (!good_name(it.key())) {
        bad(path, where + ".points." + shown_entry(it.key()),
            "a name must be 1-64 letters, digits, '_', '-' or '.'");
      }
      const std::string key = where + ".points." + it.key();
      const json& p = it.value();
      if (!p.is_array() || p.size() != 3) bad(path, key, "expected 3 numbers [x, y, z]");
      Eigen::Vector3d v;
      for (int c = 0; c < 3; ++c) {
        if (!p[c].is_number()) bad(path, key, "expected 3 numbers [x, y, z]");
        v[c] = p[c].get<double>() * to_m;
      }
      if (!v.allFinite()) bad(path, key, "not finite");
      if (v.cwiseAbs().maxCoeff() > kLandmarkLimitM) {
        bad(path, key,
            "more than 20 m from the camera: wrong units? (\"unit\": \"" + unit +
                "\"; camera frame, x right, y down, z forward)");
      }
      points[it.key()] = v;
    }
  }
  return out;
}

std::string landmarks_json(const Landmarks& landmarks) {
  json frames = json::array();
  for (std::size_t i = 0; i < landmarks.frames.size(); ++i) {
    if (landmarks.frames[i].empty()) continue;
    json points = json::object();
    for (const auto& [name, p] : landmarks.frames[i]) points[name] = {p.x(), p.y(), p.z()};
    frames.push_back({{"frame", i}, {"points", points}});
  }
  const json j = {{"format", kLandmarksFormat}, {"unit", "m"}, {"frames", frames}};
  return j.dump(2) + "\n";
}

}  // namespace bathbench
