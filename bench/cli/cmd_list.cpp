// `bathbench list [--json]`: the backends with their settings, and the scenarios and suites found.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/registration/registry.hpp"
#include "bench/cli/arg_parser.hpp"
#include "bench/cli/paths.hpp"

namespace bathbench::cli {
namespace {

std::vector<std::string> json_files(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int cmd_list(const Args& args) {
  ArgParser parser("list", "[--json]");
  parser.flag("json", "print one JSON object");
  if (!parser.parse(args)) return 0;

  nlohmann::json backends = nlohmann::json::array();
  for (const auto& entry : register_all()) {
    const auto backend = entry.make();
    nlohmann::json settings = nlohmann::json::array();
    for (const auto& s : backend->settings().all()) {
      settings.push_back({{"name", s.name},
                          {"type", s.type},
                          {"default", s.default_value},
                          {"unit", s.unit},
                          {"range", s.range},
                          {"doc", s.doc}});
    }
    backends.push_back({{"name", backend->name()},
                        {"label", backend->label()},
                        {"description", backend->description()},
                        {"settings", settings}});
  }
  const auto root = project_root();
  const auto scenarios = json_files(root / "scenarios" / "postures");
  const auto suites = json_files(root / "scenarios" / "suites");

  if (parser.has("json")) {
    std::cout << nlohmann::json{{"backends", backends},
                                {"scenarios", scenarios},
                                {"suites", suites}}
                     .dump(2)
              << "\n";
    return 0;
  }
  for (const auto& b : backends) {
    std::cout << b["name"].get<std::string>() << "  (" << b["label"].get<std::string>() << ")\n  "
              << b["description"].get<std::string>() << "\n";
    for (const auto& s : b["settings"]) {
      const std::string unit = s["unit"].get<std::string>();
      std::cout << "    " << s["name"].get<std::string>() << " = "
                << s["default"].get<std::string>() << (unit.empty() ? "" : " [" + unit + "]")
                << "  (" << s["range"].get<std::string>() << ")  " << s["doc"].get<std::string>()
                << "\n";
    }
    std::cout << "\n";
  }
  std::cout << "scenarios:\n";
  for (const auto& s : scenarios) std::cout << "  " << s << "\n";
  std::cout << "suites:\n";
  for (const auto& s : suites) std::cout << "  " << s << "\n";
  return 0;
}

}  // namespace bathbench::cli
