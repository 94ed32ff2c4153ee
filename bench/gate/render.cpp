#include "bench/gate/render.hpp"

#include <cstdio>
#include <sstream>

namespace bathbench::gate {
namespace {

using nlohmann::json;

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%g%%", 100.0 * share);
  return text;
}

std::string mm(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g mm", value);
  return text;
}

// Table cells must not break the Markdown table.
std::string cell_text(std::string text) {
  for (char& ch : text) {
    if (ch == '|') ch = '/';
    if (ch == '\n') ch = ' ';
  }
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

std::string side(const json& meta, const std::string& file) {
  std::string text = "`" + file + "`";
  text += " (rev " + meta.value("git_revision", std::string("?")).substr(0, 12);
  if (meta.value("git_dirty", false) == true) text += "+dirty";
  text += ", " + meta.value("date", std::string("?")) + ", " +
          meta.value("cpu_model", std::string("?")) + ")";
  return text;
}

json number_or_null(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

}  // namespace

std::string render_markdown(const Comparison& c) {
  std::ostringstream out;
  const int regressions = c.regressions();
  out << "## bathbench compare: " << (regressions == 0 ? "PASS" : "FAIL") << " (" << regressions
      << " regression(s) in " << c.cells.size() << " cells)\n\n";
  out << "- baseline: " << side(c.baseline_meta, c.baseline_file) << "\n";
  out << "- current: " << side(c.current_meta, c.current_file) << "\n";
  const Tolerances& t = c.tolerances;
  out << "- tolerances: accuracy regressed when it grows by more than " << mm(t.rmse_abs_mm)
      << " and " << percent(t.rmse_rel) << "; speed regressed when the ratio to `"
      << t.speed_reference << "` grows by more than " << percent(t.speed_rel)
      << (t.speed_reference == "none" ? " (absolute seconds)" : "")
      << "; the path's within-tolerance share (scene, session) and the share of perturbed "
         "starts reaching the floor regressed when they drop by more than "
      << percent(t.share_abs)
      << " (absolute); any drop in success rate or a repeat that was ok and now fails is a "
         "regression\n";
  if (regressions > 0) {
    out << "\n### Regressions\n\n";
    for (const auto& cell : c.cells) {
      for (const auto& row : cell.rows) {
        if (row.verdict != Verdict::kRegressed) continue;
        out << "- " << cell.key.text() << ": " << row.metric << " " << row.baseline_text << " -> "
            << row.current_text << (row.note.empty() ? "" : " (" + row.note + ")") << "\n";
      }
    }
  }
  out << "\n| variant | sequence | protocol | metric | baseline | current | change | verdict |\n"
         "|---|---|---|---|---:|---:|---:|---|\n";
  for (const auto& cell : c.cells) {
    for (const auto& row : cell.rows) {
      std::string verdict = verdict_name(row.verdict);
      if (row.verdict == Verdict::kRegressed) verdict = "**" + verdict + "**";
      if (!row.note.empty()) verdict += ": " + cell_text(row.note);
      out << "| " << cell.key.variant << " | " << cell.key.sequence_text() << " | "
          << cell.key.protocol << " | " << row.metric << " | " << cell_text(row.baseline_text)
          << " | " << cell_text(row.current_text) << " | " << cell_text(row.change) << " | "
          << verdict << " |\n";
    }
  }
  return out.str();
}

json render_json(const Comparison& c) {
  json cells = json::array();
  for (const auto& cell : c.cells) {
    json rows = json::array();
    for (const auto& row : cell.rows) {
      rows.push_back({{"metric", row.metric},
                      {"baseline", number_or_null(row.baseline)},
                      {"current", number_or_null(row.current)},
                      {"baseline_text", row.baseline_text},
                      {"current_text", row.current_text},
                      {"change", row.change},
                      {"verdict", verdict_name(row.verdict)},
                      {"note", row.note}});
    }
    cells.push_back({{"variant", cell.key.variant},
                     {"scenario", cell.key.scenario},
                     {"subject", cell.key.subject},
                     {"posture", cell.key.posture},
                     {"protocol", cell.key.protocol},
                     {"ordinal", cell.key.ordinal},
                     {"regressed", cell.regressed()},
                     {"rows", rows}});
  }
  const Tolerances& t = c.tolerances;
  const auto side_json = [](const json& meta, const std::string& file) {
    return json{{"file", file},
                {"git_revision", meta.value("git_revision", json())},
                {"date", meta.value("date", json())},
                {"cpu_model", meta.value("cpu_model", json())}};
  };
  return {{"format", "bathbench.compare/1"},
          {"baseline", side_json(c.baseline_meta, c.baseline_file)},
          {"current", side_json(c.current_meta, c.current_file)},
          {"tolerances",
           {{"rmse_abs_mm", t.rmse_abs_mm},
            {"rmse_rel", t.rmse_rel},
            {"speed_rel", t.speed_rel},
            {"share_abs", t.share_abs},
            {"speed_reference", t.speed_reference}}},
          {"regressed", c.regressions() > 0},
          {"regressions", c.regressions()},
          {"cells", cells}};
}

}  // namespace bathbench::gate
