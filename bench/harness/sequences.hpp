#pragma once
// Opens the sequence a suite names: a scenario generated lazily in memory, or a recorded folder.
#include <memory>

#include "bench/harness/suite.hpp"
#include "datasets/sequence/sequence.hpp"

namespace bathbench::harness {

/// Throws (std::invalid_argument / std::runtime_error) naming the scenario file or folder.
std::unique_ptr<SequenceSource> open_sequence(const SequenceSpec& spec);

}  // namespace bathbench::harness
