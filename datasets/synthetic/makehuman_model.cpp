#include "datasets/synthetic/makehuman_model.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace bathbench {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json parse_json(const std::string& path) {
  try {
    return nlohmann::json::parse(slurp(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

// OBJ index: 1-based, the part before the first '/'.
int obj_index(const std::string& token, int vertex_count, const std::string& path) {
  const int i = std::atoi(token.substr(0, token.find('/')).c_str());
  const int idx = i < 0 ? vertex_count + i : i - 1;
  if (i == 0 || idx < 0 || idx >= vertex_count)
    throw std::runtime_error(path + ": face index '" + token + "' out of range");
  return idx;
}

}  // namespace

int MakeHumanModel::bone(const std::string& name) const {
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  throw std::invalid_argument("makehuman: no bone '" + name + "'");
}

MakeHumanModel read_makehuman(const std::string& folder, const std::string& target,
                              double stature_m) {
  const std::string obj_path = folder + "/base.obj";
  std::istringstream obj(slurp(obj_path));
  std::vector<Eigen::Vector3d> all;  // every vertex, helpers included (they place the joints)
  std::vector<std::vector<int>> body_faces;
  std::string line, group;
  while (std::getline(obj, line)) {
    if (line.size() < 2) continue;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      if (!(ls >> p.x() >> p.y() >> p.z()))
        throw std::runtime_error(obj_path + ": bad vertex line");
      all.push_back(p);
    } else if (tag == "g") {
      ls >> group;
    } else if (tag == "f" && group == "body") {
      std::vector<int> f;
      std::string tok;
      while (ls >> tok) f.push_back(obj_index(tok, static_cast<int>(all.size()), obj_path));
      if (f.size() < 3) throw std::runtime_error(obj_path + ": face with fewer than 3 vertices");
      body_faces.push_back(f);
    }
  }
  if (body_faces.empty()) throw std::runtime_error(obj_path + ": no faces in group 'body'");

  const std::string target_path = folder + "/targets/" + target + ".target";
  std::istringstream tgt(slurp(target_path));
  while (std::getline(tgt, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    int i;
    Eigen::Vector3d d;
    if (!(ls >> i >> d.x() >> d.y() >> d.z()) || i < 0 || i >= static_cast<int>(all.size()))
      throw std::runtime_error(target_path + ": bad line '" + line + "'");
    all[i] += d;
  }
  // Decimetres to metres; facing +Z to facing -Z (180 deg about Y keeps Y up and handedness).
  for (Eigen::Vector3d& p : all) p = Eigen::Vector3d(-0.1 * p.x(), 0.1 * p.y(), -0.1 * p.z());

  MakeHumanModel m;
  int body_count = 0;
  for (const auto& f : body_faces)
    for (int i : f) body_count = std::max(body_count, i + 1);
  double y_min = 1e9, y_max = -1e9;
  for (int i = 0; i < body_count; ++i) {
    y_min = std::min(y_min, all[i].y());
    y_max = std::max(y_max, all[i].y());
  }
  const double scale = stature_m > 0.0 ? stature_m / (y_max - y_min) : 1.0;
  for (Eigen::Vector3d& p : all) p *= scale;
  m.stature_m = (y_max - y_min) * scale;
  m.vertices.assign(all.begin(), all.begin() + body_count);
  for (const auto& f : body_faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) m.triangles.emplace_back(f[0], f[k], f[k + 1]);

  // Skeleton: joints are means of vertex groups; bones ordered parents first.
  const std::string skel_path = folder + "/default.mhskel";
  const nlohmann::json skel = parse_json(skel_path);
  std::map<std::string, Eigen::Vector3d> joint;
  try {
    for (const auto& [name, ids] : skel.at("joints").items()) {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for (int i : ids) {
        if (i < 0 || i >= static_cast<int>(all.size()))
          throw std::runtime_error(skel_path + ": joint '" + name + "' vertex out of range");
        s += all[i];
      }
      if (ids.empty())
        throw std::runtime_error(skel_path + ": joint '" + name + "' has no vertices");
      joint[name] = s / static_cast<double>(ids.size());
    }
    const auto& bones = skel.at("bones");
    std::map<std::string, int> index;
    bool progress = true;
    while (progress && index.size() < bones.size()) {
      progress = false;
      for (const auto& [name, b] : bones.items()) {
        if (index.count(name)) continue;
        const bool root = b.at("parent").is_null();
        const std::string parent = root ? "" : b.at("parent").get<std::string>();
        if (!root && !index.count(parent)) continue;
        MakeHumanBone mb;
        mb.name = name;
        mb.parent = root ? -1 : index[parent];
        mb.head = joint.at(b.at("head").get<std::string>());
        mb.tail = joint.at(b.at("tail").get<std::string>());
        index[name] = static_cast<int>(m.bones.size());
        m.bones.push_back(mb);
        progress = true;
      }
    }
    if (index.size() != bones.size())
      throw std::runtime_error(skel_path + ": bone parents form no tree");
    if (m.bones.empty() || m.bones[0].parent != -1)
      throw std::runtime_error(skel_path + ": no root bone");
    for (std::size_t i = 1; i < m.bones.size(); ++i)
      if (m.bones[i].parent < 0) throw std::runtime_error(skel_path + ": more than one root bone");

    const std::string w_path = folder + "/default_weights.mhw";
    const nlohmann::json wj = parse_json(w_path);
    m.weights.assign(m.vertices.size(), {});
    for (const auto& [name, list] : wj.at("weights").items()) {
      auto it = index.find(name);
      if (it == index.end())
        throw std::runtime_error(w_path + ": weights for unknown bone '" + name + "'");
      for (const auto& vw : list) {
        const int v = vw.at(0).get<int>();
        const double w = vw.at(1).get<double>();
        if (v >= 0 && v < static_cast<int>(m.vertices.size()) && w > 0.0)
          m.weights[v].emplace_back(it->second, w);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(skel_path + " / default_weights.mhw: " + e.what());
  } catch (const std::out_of_range& e) {
    throw std::runtime_error(skel_path + ": missing joint (" + e.what() + ")");
  }
  // The weights are not normalised in the file (README): normalise per vertex.
  for (std::size_t v = 0; v < m.weights.size(); ++v) {
    double sum = 0.0;
    for (const auto& bw : m.weights[v]) sum += bw.second;
    if (sum <= 0.0) {
      m.weights[v] = {{0, 1.0}};  // unweighted vertex follows the root
      continue;
    }
    for (auto& bw : m.weights[v]) bw.second /= sum;
  }
  return m;
}

}  // namespace bathbench
