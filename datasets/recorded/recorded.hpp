#pragma once
// Recorded data without ground truth, read as a SequenceSource (DESIGN.md, other recorded
// inputs; formats in datasets/recorded/README.md): a folder of plain PCD/PLY frames, or TUM
// RGB-D style 16-bit depth PNGs listed in depth.txt with intrinsics.json. Frames are read when
// asked for; every error names the file.
#include <memory>
#include <string>

#include "datasets/sequence/sequence.hpp"

namespace bathbench {

/// Every *.pcd / *.ply in `dir` (not recursive), sorted by name, as frames i / fps seconds
/// apart; `background.pcd` or `background.ply`, when present, is the background, not a frame.
std::unique_ptr<SequenceSource> open_plain_folder(const std::string& dir, double fps = 30.0);

/// `dir/depth.txt` ("timestamp filename" lines, # comments) and `dir/intrinsics.json`; each
/// frame is its depth image back-projected to an organized cloud, NaN where depth is 0.
std::unique_ptr<SequenceSource> open_tum_depth(const std::string& dir);

/// open_tum_depth when `dir` has a depth.txt, else open_plain_folder (a bathbench.sequence/1
/// folder with sequence.json is datasets/sequence's to open, not this).
std::unique_ptr<SequenceSource> open_recorded(const std::string& dir, double fps = 30.0);

}  // namespace bathbench
