// RealSense .bag files through Debian's ROS 1 rosbag_storage. The topic layout is librealsense's
// (doc/record-and-playback.md, src/media/ros/ros_writer.cpp): per stream
// /device_D/sensor_S/<Type>_K/image/data (sensor_msgs/Image; Z16 depth written as "mono16"),
// .../info/camera_info (sensor_msgs/CameraInfo, K = [fx 0 ppx; 0 fy ppy; 0 0 1]) and per sensor
// /device_D/sensor_S/option/Depth Units/value (std_msgs/Float32, metres per raw unit).
#include "datasets/recorded/realsense_bag.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float32.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <regex>
#include <stdexcept>

#include "datasets/recorded/depth_image.hpp"

namespace bathbench {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxSide = 8192;  // px; a D455 streams at most 1280 x 720 depth

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

// The first message of `topic` as T; the bag's own errors (a truncated chunk, a message that
// does not deserialize) become one naming the file and the topic.
template <typename T>
boost::shared_ptr<T> first_message(const std::string& path, const rosbag::Bag& bag,
                                   const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    boost::shared_ptr<T> msg = m.instantiate<T>();
    if (!msg) bad(path, topic + ": expected " + ros::message_traits::datatype<T>());
    return msg;
  }
  bad(path, topic + ": no message");
}

class RealsenseBag final : public SequenceSource {
 public:
  RealsenseBag(const std::string& path, RealsenseBagSummary* summary);
  const SequenceInfo& info() const override { return info_; }
  PointTable frame(int index) const override;
  Mesh mesh(int) const override { bad(path_, "a RealSense recording has no meshes"); }
  std::optional<PointTable> background() const override { return std::nullopt; }
  void set_chair_pose(const Eigen::Isometry3d& T) { info_.T_chair_camera = T; }

 private:
  void open(RealsenseBagSummary& summary);
  std::string path_;
  rosbag::Bag bag_;
  std::vector<rosbag::MessageInstance> depth_;
  std::string encoding_;
  double units_m_ = 0.0;
  SequenceInfo info_;
};

RealsenseBag::RealsenseBag(const std::string& path, RealsenseBagSummary* summary) : path_(path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) bad(path, "not a regular file");
  RealsenseBagSummary local;
  try {
    open(summary ? *summary : local);
  } catch (const rosbag::BagException& e) {  // not a bag, a truncated or unindexed one
    bad(path, std::string("not a readable ROS 1 bag (v2.0): ") + e.what());
  } catch (const ros::Exception& e) {  // a message that does not deserialize
    bad(path, std::string("a message is damaged: ") + e.what());
  }
}

void RealsenseBag::open(RealsenseBagSummary& summary) {
  bag_.open(path_, rosbag::bagmode::Read);
  const std::regex depth_re(R"(^/device_(\d+)/sensor_(\d+)/Depth_(\d+)/image/data$)");
  const std::regex color_re(R"(^/device_\d+/sensor_\d+/Color_\d+/image/data$)");
  std::string depth_topic, color_topic;
  std::smatch match;
  {
    rosbag::View all(bag_);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      if (c->datatype != "sensor_msgs/Image") continue;
      if (std::regex_match(c->topic, match, depth_re)) {
        if (depth_topic.empty() || c->topic < depth_topic) depth_topic = c->topic;
      } else if (std::regex_match(c->topic, color_re)) {
        if (color_topic.empty() || c->topic < color_topic) color_topic = c->topic;
      }
    }
  }
  if (depth_topic.empty()) {
    bad(path_,
        "no depth stream (no topic /device_N/sensor_N/Depth_N/image/data of type "
        "sensor_msgs/Image)");
  }
  std::regex_match(depth_topic, match, depth_re);
  const std::string stream = depth_topic.substr(0, depth_topic.size() - std::strlen("/image/data"));
  const std::string sensor = "/device_" + match[1].str() + "/sensor_" + match[2].str();
  summary.depth_topic = depth_topic;

  // Intrinsics: librealsense writes fx, ppx, fy, ppy into K; the pixel convention is its
  // rs2_deproject_pixel_to_point's, pixel (u, v) at (u, v), as in datasets/FORMAT.md.
  const std::string info_topic = stream + "/info/camera_info";
  const auto ci = first_message<sensor_msgs::CameraInfo>(path_, bag_, info_topic);
  CameraIntrinsics& cam = info_.camera;
  if (ci->width < 1 || ci->height < 1 || ci->width > kMaxSide || ci->height > kMaxSide) {
    bad(path_, info_topic + ": image size " + std::to_string(ci->width) + " x " +
                   std::to_string(ci->height) + " is outside 1.." + std::to_string(kMaxSide));
  }
  cam.width = static_cast<int>(ci->width);
  cam.height = static_cast<int>(ci->height);
  cam.fx = ci->K[0];
  cam.fy = ci->K[4];
  cam.cx = ci->K[2];
  cam.cy = ci->K[5];
  cam.model = "realsense";
  if (!(cam.fx > 0 && cam.fy > 0 && std::isfinite(cam.fx) && std::isfinite(cam.fy) &&
        std::isfinite(cam.cx) && std::isfinite(cam.cy))) {
    bad(path_, info_topic + ": K has no positive, finite focal lengths");
  }
  summary.distortion_model = ci->distortion_model;
  for (const double d : ci->D) summary.distortion_ignored |= d != 0.0;

  // Depth units: the sensor's option; every value the bag records must be the same positive one.
  const std::string units_topic = sensor + "/option/Depth Units/value";
  rosbag::View units(bag_, rosbag::TopicQuery(units_topic));
  if (units.size() == 0) bad(path_, "no depth scale (topic '" + units_topic + "')");
  for (const rosbag::MessageInstance& m : units) {
    const auto value = m.instantiate<std_msgs::Float32>();
    if (!value) bad(path_, units_topic + ": expected std_msgs/Float32");
    const double u = value->data;
    if (!(u > 0.0) || !std::isfinite(u)) {
      bad(path_, units_topic + ": depth scale must be positive, got " + std::to_string(u));
    }
    if (units_m_ != 0.0 && u != units_m_) bad(path_, units_topic + ": depth scale changes");
    units_m_ = u;
  }
  summary.depth_units_m = units_m_;

  rosbag::View depth(bag_, rosbag::TopicQuery(depth_topic));
  for (const rosbag::MessageInstance& m : depth) depth_.push_back(m);
  std::vector<double> times;
  for (const rosbag::MessageInstance& m : depth_) times.push_back(m.getTime().toSec());
  set_recorded_frames(info_, times, path_ + ": " + depth_topic);
  info_.name = fs::path(path_).stem().string();
  const auto first = depth_.front().instantiate<sensor_msgs::Image>();
  if (!first) bad(path_, depth_topic + ": expected sensor_msgs/Image");
  encoding_ = first->encoding;
  summary.depth_encoding = encoding_;
  frame(0);  // the first frame's size, encoding and bytes, checked now

  if (!color_topic.empty()) {
    rosbag::View color(bag_, rosbag::TopicQuery(color_topic));
    const auto image = first_message<sensor_msgs::Image>(path_, bag_, color_topic);
    summary.color = RealsenseBagSummary::Stream{
        color_topic, image->encoding, static_cast<int>(image->width),
        static_cast<int>(image->height), static_cast<int>(color.size())};
  }
}

PointTable RealsenseBag::frame(int index) const {
  if (index < 0 || index >= info_.frame_count) {
    throw std::out_of_range(path_ + ": frame " + std::to_string(index) + " of " +
                            std::to_string(info_.frame_count));
  }
  const std::string where = path_ + ": depth frame " + std::to_string(index);
  boost::shared_ptr<sensor_msgs::Image> image;
  try {
    image = depth_[static_cast<std::size_t>(index)].instantiate<sensor_msgs::Image>();
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": unreadable: " + e.what());
  }
  if (!image) throw std::runtime_error(where + ": expected sensor_msgs/Image");
  if (image->encoding != "mono16" && image->encoding != "16UC1") {  // Z16 only, as recorded
    throw std::runtime_error(where + ": encoding '" + image->encoding.substr(0, 32) +
                             "', expected mono16 or 16UC1 (16-bit depth)");
  }
  DepthImageView view;
  view.data = image->data.data();
  view.bytes = image->data.size();
  view.width = image->width;
  view.height = image->height;
  view.step = image->step;
  view.big_endian = image->is_bigendian != 0;
  view.encoding = image->encoding;
  return deproject_depth(view, info_.camera, units_m_, where);
}

}  // namespace

std::unique_ptr<SequenceSource> open_realsense_bag(const std::string& path,
                                                   RealsenseBagSummary* summary,
                                                   const Eigen::Isometry3d& T_chair_camera) {
  auto bag = std::make_unique<RealsenseBag>(path, summary);
  bag->set_chair_pose(T_chair_camera);
  return bag;
}

}  // namespace bathbench
