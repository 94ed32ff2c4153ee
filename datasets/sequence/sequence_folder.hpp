#pragma once
// The recorded-sequence folder format bathbench.sequence/1 (DESIGN.md; datasets/FORMAT.md):
// sequence.json, frames/NNNNNN.pcd, meshes/NNNNNN.ply, background.pcd.
#include <functional>
#include <memory>
#include <string>

#include "datasets/io/cloud_io.hpp"
#include "datasets/sequence/sequence.hpp"

namespace bathbench {

inline constexpr const char* kSequenceFormat = "bathbench.sequence/1";

struct SequenceWriteOptions {
  PcdEncoding encoding = PcdEncoding::kBinaryCompressed;
  bool meshes = true;      ///< write meshes/ when the source has them
  bool background = true;  ///< write background.pcd when the source has one
  /// When set, landmarks.json gets these points for frame i (asked right after frame i is
  /// written); otherwise it holds the source's landmarks(), if any.
  std::function<LandmarkFrame(int)> landmarks_at;
  /// Asked before each frame (a SIGINT/SIGTERM flag): true stops the write.
  std::function<bool()> stop_requested = [] { return false; };
};

/// Writes every frame of `source` into `dir`. The folder is built under a temporary sibling
/// name (DIR.tmp.PID) and renamed at the end, so a failure leaves nothing half-written; the
/// temporaries of writers that were killed (dead PIDs) are removed first. An existing `dir` is
/// replaced only if it is empty or holds a sequence.json; otherwise this throws. Returns false,
/// with the temporary removed and `dir` untouched, when options.stop_requested() said stop.
bool write_sequence(const SequenceSource& source, const std::string& dir,
                    const SequenceWriteOptions& options = {});

/// A SequenceSource over a folder; the manifest is validated now (std::runtime_error naming
/// the file and the field), frames are read when asked for.
std::unique_ptr<SequenceSource> open_sequence_folder(const std::string& dir);

/// File names inside a sequence folder: frames/000042.pcd, meshes/000042.ply.
std::string frame_file_name(int index);
std::string mesh_file_name(int index);

}  // namespace bathbench
