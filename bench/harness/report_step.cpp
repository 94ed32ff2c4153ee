// The report step of `run` and `merge` (issue 6), called by write_run_outputs() after
// results.json and the tables are written. The render engineer adds the reports/ calls here
// (images under out_dir/images/, out_dir/report.html); until then it writes nothing.
#include "bench/harness/outputs.hpp"

namespace bathbench::harness {

void write_reports(const std::string& /*out_dir*/, const nlohmann::json& /*results*/) {
  // reports/ calls go here.
}

}  // namespace bathbench::harness
