// A folder of plain PCD/PLY frames (no ground truth), sorted by file name.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "datasets/io/cloud_io.hpp"
#include "datasets/io/untrusted_input.hpp"
#include "datasets/recorded/recorded.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

class PlainFolder final : public SequenceSource {
 public:
  PlainFolder(const std::string& dir, double fps) {
    if (!(fps > 0.0) || !std::isfinite(fps)) {
      throw std::invalid_argument(dir + ": fps must be positive, got " + std::to_string(fps));
    }
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a folder");
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      const std::string ext = lower_extension(e.path());
      if (ext != ".pcd" && ext != ".ply") continue;
      if (e.is_directory()) continue;  // a folder named x.pcd is not a frame
      // A frame that is a FIFO, a device or a symlink out of the folder is an error, not
      // skipped: the folder is data from elsewhere (issue 16).
      const std::string path = confined_file(dir, e.path().filename().string(), dir);
      if (e.path().stem() == "background") {
        background_ = path;
      } else {
        frames_.push_back(path);
      }
    }
    if (frames_.empty()) throw std::runtime_error(dir + ": no .pcd or .ply frames");
    std::sort(frames_.begin(), frames_.end());

    info_.name = fs::path(dir).lexically_normal().filename().string();
    if (info_.name.empty())
      info_.name = fs::path(dir).lexically_normal().parent_path().filename().string();
    info_.posture = "";
    info_.fps = fps;
    info_.frame_count = static_cast<int>(frames_.size());
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      info_.frame_times_s.push_back(static_cast<double>(i) / fps);
    }
    info_.has_meshes = false;
    info_.has_background = !background_.empty();
    // Intrinsics are unknown (0); the image size is the first frame's when it is organized.
    const PointTable first = read_cloud(frames_.front());
    info_.camera = CameraIntrinsics{};
    info_.camera.model = "unknown";
    info_.camera.width = first.organized() ? static_cast<int>(first.width) : 0;
    info_.camera.height = first.organized() ? static_cast<int>(first.height) : 0;
  }

  const SequenceInfo& info() const override { return info_; }

  PointTable frame(int index) const override {
    if (index < 0 || index >= info_.frame_count) {
      throw std::out_of_range("frame " + std::to_string(index) + " of " +
                              std::to_string(info_.frame_count));
    }
    return read_cloud(frames_[static_cast<std::size_t>(index)]);
  }

  Mesh mesh(int) const override {
    throw std::runtime_error(info_.name + ": a plain folder of frames has no meshes");
  }

  std::optional<PointTable> background() const override {
    if (background_.empty()) return std::nullopt;
    return read_cloud(background_);
  }

 private:
  SequenceInfo info_;
  std::vector<std::string> frames_;
  std::string background_;
};

}  // namespace

std::unique_ptr<SequenceSource> open_plain_folder(const std::string& dir, double fps) {
  return std::make_unique<PlainFolder>(dir, fps);
}

}  // namespace bathbench
