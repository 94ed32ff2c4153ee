// `bathbench generate`: a synthetic posture sequence written as a bathbench.sequence/1 folder.
// Exit 0 written, 2 bad input, 130 / 143 stopped by SIGINT / SIGTERM (nothing written: the
// temporary folder is removed and --out keeps what it had).
#include <chrono>
#include <iostream>
#include <stdexcept>

#include "bench/cli/arg_parser.hpp"
#include "bench/harness/out_dir.hpp"
#include "bench/harness/progress.hpp"
#include "datasets/sequence/sequence_folder.hpp"
#include "datasets/sequence/synthetic_sequence.hpp"

namespace bathbench::cli {

int cmd_generate(const Args& args) {
  ArgParser parser(
      "generate",
      "--scenario FILE [--set key=value]... --out DIR\n\n"
      "  Writes DIR/sequence.json, DIR/frames/NNNNNN.pcd, DIR/meshes/NNNNNN.ply and\n"
      "  DIR/background.pcd and DIR/landmarks.json (skin markers) (datasets/FORMAT.md). Keys: any "
      "scenario field, dotted for\n"
      "  nested ones (motion.amplitude_deg=10, noise.enabled=false); subject=s1|s2 or\n"
      "  subject.height_m, .mass_kg, .sex, .age_years, .name (any subject; FORMAT.md),\n"
      "  seed=N and frames=N (count, keeping the start and end postures) always.\n"
      "  The folder is built beside DIR and renamed at the end.");
  parser.option("scenario", "scenario file (scenarios/postures/*.json)", true);
  parser.repeated("set", "override a scenario field: key=value");
  parser.option("out", "output folder (replaced if it already holds a sequence)", true);
  parser.option("encoding", "PCD encoding: binary_compressed (default) or binary");
  parser.flag("no-meshes", "do not write the ground-truth meshes");
  parser.flag("no-landmarks", "do not write landmarks.json (the skin markers)");
  if (!parser.parse(args)) return 0;

  SequenceWriteOptions options;
  const std::string encoding = parser.get_or("encoding", "binary_compressed");
  if (encoding == "binary") {
    options.encoding = PcdEncoding::kBinary;
  } else if (encoding != "binary_compressed") {
    throw std::invalid_argument("generate: --encoding must be binary_compressed or binary, got '" +
                                encoding + "'");
  }
  options.meshes = !parser.has("no-meshes");
  const std::string out = *parser.get("out");
  harness::check_out_dir(out, "generate");
  harness::InterruptGuard interrupt;
  options.stop_requested = [] { return harness::InterruptGuard::requested(); };
  const auto start = std::chrono::steady_clock::now();
  const auto sequence = make_synthetic_sequence(*parser.get("scenario"), parser.all("set"));
  if (!parser.has("no-landmarks")) {
    options.landmarks_at = [&sequence](int i) { return sequence->skin_landmarks(i); };
  }
  if (!write_sequence(*sequence, out, options)) {
    std::cerr << "generate: stopped; nothing written to " << out << "\n";
    return harness::InterruptGuard::exit_code();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SequenceInfo& info = sequence->info();
  std::cout << "wrote " << out << ": " << info.name << ", " << info.frame_count << " frames of "
            << info.camera.width << "x" << info.camera.height << " in " << seconds << " s\n";
  return 0;
}

}  // namespace bathbench::cli
