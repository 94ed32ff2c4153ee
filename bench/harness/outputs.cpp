#include "bench/harness/outputs.hpp"

#include <filesystem>

#include "bench/harness/tables.hpp"
#include "datasets/io/atomic_file.hpp"

namespace bathbench::harness {

void write_run_outputs(const std::string& out_dir, const nlohmann::json& results) {
  std::filesystem::create_directories(out_dir);
  write_file_atomically((std::filesystem::path(out_dir) / "results.json").string(),
                        results.dump(1) + "\n");
  write_tables(out_dir, results);
  write_reports(out_dir, results);
}

}  // namespace bathbench::harness
