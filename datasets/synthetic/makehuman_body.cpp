// The MakeHuman hm08 body, seated: the standing mesh is the bind pose; fixed rest rotations bend
// the hips and knees 90 deg and lower the arms from the A-pose, and the posture drives the same
// bones as in the procedural body (spine05..spine01, neck01-02, clavicles, upper arms) through
// MakeHuman's own weights.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "datasets/synthetic/anthropometry.hpp"
#include "datasets/synthetic/body.hpp"
#include "datasets/synthetic/makehuman_model.hpp"
#include "datasets/synthetic/procedural_layout.hpp"
#include "datasets/synthetic/shape_tools.hpp"
#include "datasets/synthetic/skinned_body.hpp"
#include "datasets/synthetic/spine_motion.hpp"

namespace bathbench {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = M_PI / 180.0;

struct Spec {
  std::string folder;
  std::string target;  ///< empty: by sex
};

Spec parse_spec(const std::string& spec) {
  Spec s;
  std::size_t start = 0;
  bool first = true;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::string part =
        spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (first) {
      s.folder = part;
      first = false;
    } else if (part.rfind("target=", 0) == 0 && part.size() > 7) {
      s.target = part.substr(7);
    } else {
      throw std::invalid_argument("body=makehuman: unknown option '" + part +
                                  "' (expected PATH[,target=NAME])");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (s.folder.empty()) throw std::invalid_argument("body=makehuman: empty PATH");
  if (s.target.find('/') != std::string::npos || s.target.find("..") != std::string::npos)
    throw std::invalid_argument("body=makehuman: target must be a file name, got '" + s.target +
                                "'");
  return s;
}

// Which of White & Panjabi's levels each MakeHuman spine bone carries (the bones' heads stand at
// about L5-S1, L3, T12-L1, T9 and T4 on the standing mesh: README joint heights).
struct SpineBone {
  const char* name;
  const char* first;
  const char* last;
};
constexpr SpineBone kSpine[] = {{"spine05", "L4-L5", "L5-S1"},
                                {"spine04", "L2-L3", "L3-L4"},
                                {"spine03", "T12-L1", "L1-L2"},
                                {"spine02", "T6-T7", "T11-T12"},
                                {"spine01", "T1-T2", "T5-T6"}};
const Vector3d kNeckCounter(0.3, 0.5, 0.5);  // as in procedural_body.cpp
constexpr double kGirdleShare = 0.1;

bool starts_with(const std::string& s, const std::string& p) {
  return s.rfind(p, 0) == 0;
}

bool torso_bone(const std::string& n) {
  return starts_with(n, "spine") || n == "root" || starts_with(n, "pelvis") ||
         starts_with(n, "breast") || starts_with(n, "clavicle") || starts_with(n, "shoulder01");
}

class Seater {
 public:
  Seater(MakeHumanModel model, const Subject& subject)
      : m_(std::move(model)), a_(anthropometry_for(subject)) {}

  std::unique_ptr<SkinnedBody> build() {
    make_bones();
    make_skin();
    // First pass: seat, then move the bind pose so the seated buttocks land at Y = 0 and
    // kButtockBackZ, centred on X = 0.
    const Vector3d shift =
        placement(SkinnedBody(bones_, bind_,
                              std::vector<int32_t>(bind_.triangles.size(), kLabelBody), skin_, {})
                      .rest());
    for (auto& v : bind_.vertices) v += shift.cast<float>();
    for (Bone& b : bones_) b.joint += shift;
    SkinnedBody seated(bones_, bind_, std::vector<int32_t>(bind_.triangles.size(), kLabelBody),
                       skin_, {});
    const std::vector<int32_t> labels = label(seated.rest());
    return std::make_unique<SkinnedBody>(bones_, bind_, labels, skin_, breathing());
  }

 private:
  void make_bones() {
    bones_.resize(m_.bones.size());
    const Vector3d hip =
        0.5 * (m_.bones[m_.bone("upperleg01.L")].head + m_.bones[m_.bone("upperleg01.R")].head);
    for (std::size_t i = 0; i < m_.bones.size(); ++i) {
      bones_[i].name = m_.bones[i].name;
      bones_[i].parent = m_.bones[i].parent;
      bones_[i].joint = m_.bones[i].head;
    }
    // Recline: the trunk pitches about the hip axis; the legs undo it about the same point.
    Bone& root = bones_[m_.bone("root")];
    root.joint = hip;
    root.drive.recline_share = 1.0;
    for (const char* p : {"pelvis.L", "pelvis.R"}) {
      bones_[m_.bone(p)].joint = hip;
      bones_[m_.bone(p)].drive.recline_share = -1.0;
    }
    for (const SpineBone& s : kSpine)
      bones_[m_.bone(s.name)].drive.spine_share =
          spine_share(spine_level(s.first), spine_level(s.last));
    for (const char* n : {"neck01", "neck02"}) {
      bones_[m_.bone(n)].drive.counter_share = 0.5 * kNeckCounter;
      bones_[m_.bone(n)].drive.recline_share = -0.25;
    }
    for (const char* c : {"clavicle.L", "clavicle.R"})
      bones_[m_.bone(c)].drive.girdle_share = kGirdleShare;
    // MakeHuman's .R is the person's right, +X here.
    bones_[m_.bone("upperarm01.R")].drive.arm_flexion = 1.0;
    bones_[m_.bone("upperarm01.L")].drive.arm_flexion = -1.0;

    // Seat: hips flexed 90 deg (thighs to -Z), knees flexed 90 deg (shanks down).
    for (const char* s : {"L", "R"}) {
      const std::string side = s;
      bones_[m_.bone("upperleg01." + side)].rest_rotation =
          Eigen::AngleAxisd(90 * kDeg, Vector3d::UnitX()).toRotationMatrix();
      bones_[m_.bone("lowerleg01." + side)].rest_rotation =
          Eigen::AngleAxisd(-90 * kDeg, Vector3d::UnitX()).toRotationMatrix();
      // Arms from the A-pose to hanging (3 deg out, 4 deg forward).
      const double sx = side == "R" ? 1.0 : -1.0;
      const Vector3d from = (m_.bones[m_.bone("lowerarm01." + side)].head -
                             m_.bones[m_.bone("upperarm01." + side)].head)
                                .normalized();
      const Vector3d to = Vector3d(sx * std::sin(3 * kDeg), -1.0, -std::sin(4 * kDeg)).normalized();
      const Eigen::Matrix3d hang = Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
      bones_[m_.bone("upperarm01." + side)].rest_rotation = hang;
      // The forearm: 65 deg of flexion from the hanging upper arm, whatever the A-pose elbow was.
      const Vector3d fa_from = hang * (m_.bones[m_.bone("wrist." + side)].head -
                                       m_.bones[m_.bone("lowerarm01." + side)].head)
                                          .normalized();
      const Vector3d fa_to = Eigen::AngleAxisd(65 * kDeg, Vector3d::UnitX()) * to;
      const Eigen::Matrix3d flex =
          Eigen::Quaterniond::FromTwoVectors(fa_from, fa_to).toRotationMatrix();
      bones_[m_.bone("lowerarm01." + side)].rest_rotation = hang.transpose() * flex * hang;
    }
    bind_.vertices.clear();
    for (const Vector3d& v : m_.vertices) bind_.vertices.push_back(v.cast<float>());
    bind_.triangles = m_.triangles;
  }

  void make_skin() {
    skin_.clear();
    for (const auto& list : m_.weights) {
      std::vector<double> w(bones_.size(), 0.0);
      for (const auto& [b, x] : list) w[b] += x;
      skin_.push_back(top_influences(w));
    }
  }

  std::string dominant(int v) const { return bones_[skin_[v].bone[0]].name; }

  Vector3d placement(const BodySurface& seated) const {
    const std::set<std::string> seat_bones = {"root",         "pelvis.L",     "pelvis.R",
                                              "spine05",      "upperleg01.L", "upperleg01.R",
                                              "upperleg02.L", "upperleg02.R"};
    const std::set<std::string> buttock_bones = {"root",    "pelvis.L",     "pelvis.R",
                                                 "spine05", "upperleg01.L", "upperleg01.R"};
    double min_y = 1e9, max_z = -1e9;
    for (std::size_t v = 0; v < seated.mesh.vertices.size(); ++v) {
      const std::string b = dominant(static_cast<int>(v));
      if (seat_bones.count(b)) min_y = std::min<double>(min_y, seated.mesh.vertices[v].y());
      if (buttock_bones.count(b)) max_z = std::max<double>(max_z, seated.mesh.vertices[v].z());
    }
    const double x = bones_[m_.bone("root")].joint.x();
    return Vector3d(-x, -min_y, kButtockBackZ - max_z);
  }

  // Back skin: triangles of torso bones between the top of the buttocks and C7 (the head of
  // neck01), facing the back and inside 0.85 of the torso's half-width at that height.
  std::vector<int32_t> label(const BodySurface& s) const {
    const double y_c7 =
        bones_[m_.bone("neck01")].joint.y();  // spine bones are not moved by seating
    const double y_low = a_.buttock_top_sitting;
    std::map<int, double> half_width;  // per cm of height
    for (std::size_t v = 0; v < s.mesh.vertices.size(); ++v) {
      const std::string b = dominant(static_cast<int>(v));
      if (!(starts_with(b, "spine") || b == "root" || starts_with(b, "pelvis"))) continue;
      const int bin = static_cast<int>(std::floor(s.mesh.vertices[v].y() * 100));
      half_width[bin] = std::max<double>(half_width[bin], std::abs(s.mesh.vertices[v].x()));
    }
    // Smoothed (vertex) normals give a less ragged boundary on this coarse mesh.
    std::vector<Vector3d> vn(s.mesh.vertices.size(), Vector3d::Zero());
    for (const Eigen::Vector3i& t : s.mesh.triangles) {
      const Vector3d n = (s.mesh.vertices[t[1]] - s.mesh.vertices[t[0]])
                             .cast<double>()
                             .cross((s.mesh.vertices[t[2]] - s.mesh.vertices[t[0]]).cast<double>());
      for (int k = 0; k < 3; ++k) vn[t[k]] += n;
    }
    for (Vector3d& n : vn) n.normalize();
    std::vector<int32_t> out;
    for (const Eigen::Vector3i& t : s.mesh.triangles) {
      const Vector3d p0 = s.mesh.vertices[t[0]].cast<double>(),
                     p1 = s.mesh.vertices[t[1]].cast<double>(),
                     p2 = s.mesh.vertices[t[2]].cast<double>();
      const Vector3d c = (p0 + p1 + p2) / 3.0;
      const Vector3d n = (vn[t[0]] + vn[t[1]] + vn[t[2]]).normalized();
      int torso_vertices = 0;
      for (int k = 0; k < 3; ++k) torso_vertices += torso_bone(dominant(t[k])) ? 1 : 0;
      const bool torso = torso_vertices >= 2;
      const auto hw = half_width.find(static_cast<int>(std::floor(c.y() * 100)));
      const bool inside = hw != half_width.end() && std::abs(c.x()) < 0.85 * hw->second;
      const bool back = torso && inside && c.y() >= y_low && c.y() <= y_c7 && n.z() > 0.45;
      out.push_back(back ? kLabelBack : kLabelBody);
    }
    return out;
  }

  // Posterior thoracic expansion (as in the procedural body): along the normal, on the skin that
  // spine01/spine02 carry, 3.5 mm at breathing = 1, larger in front, none on the shoulder tops.
  std::vector<Eigen::Vector3f> breathing() const {
    std::vector<Vector3d> normal(bind_.vertices.size(), Vector3d::Zero());
    for (const Eigen::Vector3i& t : bind_.triangles) {
      const Vector3d n = (bind_.vertices[t[1]] - bind_.vertices[t[0]])
                             .cast<double>()
                             .cross((bind_.vertices[t[2]] - bind_.vertices[t[0]]).cast<double>());
      for (int k = 0; k < 3; ++k) normal[t[k]] += n;
    }
    const int s1 = m_.bone("spine01"), s2 = m_.bone("spine02");
    std::vector<Eigen::Vector3f> out;
    for (std::size_t v = 0; v < bind_.vertices.size(); ++v) {
      const Vector3d n = normal[v].normalized();
      double w = 0.0;
      for (const auto& [b, x] : m_.weights[v])
        if (b == s1 || b == s2) w += x;
      const double amp =
          0.0035 * (1.0 + 0.6 * smoothstep(0.0, 0.8, -n.z())) * (1.0 - smoothstep(0.5, 0.9, n.y()));
      out.push_back((w * amp * n).cast<float>());
    }
    return out;
  }

  MakeHumanModel m_;
  Anthropometry a_;
  std::vector<Bone> bones_;
  Mesh bind_;
  std::vector<SkinInfluence> skin_;
};

}  // namespace

std::unique_ptr<Body> load_makehuman_body(const std::string& spec_text, const Subject& subject) {
  const Spec spec = parse_spec(spec_text);
  anthropometry_for(subject);  // validates the subject
  const std::string target = !spec.target.empty()    ? spec.target
                             : subject.sex == "male" ? "caucasian-male-young"
                                                     : "caucasian-female-young";
  return Seater(read_makehuman(spec.folder, target, subject.stature_m), subject).build();
}

}  // namespace bathbench
