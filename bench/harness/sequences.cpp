#include "bench/harness/sequences.hpp"

#include <filesystem>
#include <stdexcept>

#include "datasets/sequence/sequence_folder.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench::harness {

std::unique_ptr<SequenceSource> open_sequence(const SequenceSpec& spec) {
  if (!spec.folder.empty()) {
    if (!std::filesystem::exists(std::filesystem::path(spec.folder) / "sequence.json")) {
      throw std::runtime_error(spec.folder +
                               ": no recorded sequence here (write one first with `bathbench "
                               "generate --scenario FILE --out " +
                               spec.folder + "`)");
    }
    return open_sequence_folder(spec.folder);
  }
  std::vector<std::string> overrides;
  for (const auto& [key, value] : spec.set) overrides.push_back(key + "=" + value);
  return make_synthetic_sequence(spec.scenario, overrides);
}

}  // namespace bathbench::harness
