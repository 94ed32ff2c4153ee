#pragma once
// A suite's registration problems as files, and the scoring of answers to them (issue 18 item 3,
// the way Fontana et al.'s registration benchmark keeps problems as data): `bathbench export`
// writes one problem per sequence, the pair protocol's (first frame onto the last, from the
// identity, the same input clouds), and `bathbench score` scores a folder of answer files with
// the pair protocol's metrics (metrics.hpp). Layout in bench/harness/README.md ("export, score").
#include <nlohmann/json.hpp>
#include <string>

#include "bench/harness/runner.hpp"
#include "bench/harness/suite.hpp"

namespace bathbench::harness {

/// Writes into `dir` (an existing or new folder, checked by the caller): index.json,
/// problems/<id>/{source.pcd, target.pcd, init.txt} and, apart from them, truth/<id>/
/// {truth.json, source_frame.pcd, source_mesh.ply, target_mesh.ply} (the last three only for
/// sequences with ground truth). Returns the index.
nlohmann::json export_problems(const Suite& suite, const SequenceOpener& open,
                               const std::string& dir);

/// Scores `answers_dir`/<id>.json (the exec backend's OUT.json format) against the problems in
/// `problems_dir`: one record per problem with the pair protocol's status, converged and metric
/// fields (null for a missing or invalid answer, which counts as a failure and is named in its
/// status), and a summary. Throws std::runtime_error naming the file when the problems folder is
/// not one that export wrote.
nlohmann::json score_answers(const std::string& problems_dir, const std::string& answers_dir);

/// The scores as a Markdown table, one row per problem, then the summary line.
std::string scores_table(const nlohmann::json& scores);

}  // namespace bathbench::harness
