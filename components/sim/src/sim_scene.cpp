#include "footfall/sim/sim_scene.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>

namespace footfall::sim {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("SimScene: cannot read the robot model '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> MovedStones(const Scenario& s) {
  std::set<std::string> moved;
  for (const auto& e : s.events) moved.insert(e.stone);
  return moved;
}

Eigen::Isometry3d BoxPose(const TerrainBoxSpec& b) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = b.center;
  T.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

}  // namespace

std::string DefaultBipedModelPath() { return FOOTFALL_SIM_MODEL_DIR "/biped.xml"; }

Box FloorBox(bool forbidden) {
  Box b;
  b.name = "floor";
  b.pose.translation() = Eigen::Vector3d(0, 0, -0.05);
  b.size = Eigen::Vector3d(100, 100, 0.1);
  b.forbidden = forbidden;
  return b;
}

std::vector<Box> ScenarioBoxes(const Scenario& s) {
  std::vector<Box> boxes{FloorBox(s.forbidden_ground)};
  for (const auto& t : s.terrain) {
    Box b;
    b.name = t.name;
    b.pose = BoxPose(t);
    b.size = t.size;
    b.forbidden = t.forbidden;
    boxes.push_back(b);
  }
  return boxes;
}

std::string BuildSceneXml(const Scenario& s, const std::string& robot_model_path) {
  std::string xml = ReadFile(robot_model_path);
  const std::size_t at = xml.rfind("</worldbody>");
  if (at == std::string::npos)
    throw std::runtime_error("SimScene: '" + robot_model_path + "' has no </worldbody>");
  const std::set<std::string> moved = MovedStones(s);
  std::ostringstream t;
  t << std::setprecision(17);
  t << "    <!-- terrain of scenario '" << s.name << "' -->\n";
  t << "    <geom name=\"floor\" class=\"terrain\" type=\"plane\" size=\"0 0 1\"/>\n";
  for (const auto& b : s.terrain) {
    const double c = std::cos(0.5 * b.yaw), sn = std::sin(0.5 * b.yaw);
    std::ostringstream pose;
    pose << std::setprecision(17) << "pos=\"" << b.center.x() << " " << b.center.y() << " "
         << b.center.z() << "\" quat=\"" << c << " 0 0 " << sn << "\"";
    std::ostringstream size;
    size << std::setprecision(17) << "size=\"" << 0.5 * b.size.x() << " " << 0.5 * b.size.y()
         << " " << 0.5 * b.size.z() << "\"";
    if (moved.count(b.name)) {
      t << "    <body name=\"stone_" << b.name << "\" mocap=\"true\" " << pose.str() << ">\n"
        << "      <geom name=\"terrain_" << b.name << "\" class=\"terrain\" type=\"box\" "
        << size.str() << "/>\n    </body>\n";
    } else {
      t << "    <geom name=\"terrain_" << b.name << "\" class=\"terrain\" type=\"box\" "
        << pose.str() << " " << size.str() << "/>\n";
    }
  }
  xml.insert(at, t.str());
  return xml;
}

SimScene::SimScene(const Scenario& scenario, const std::string& robot_model_path)
    : scenario_(scenario) {
  const std::string xml = BuildSceneXml(scenario, robot_model_path);
  // Compile from memory through a virtual file system (mjVFS is large: keep it on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "footfall_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("SimScene: cannot create the in-memory scene file");
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m)
    throw std::runtime_error("SimScene: MuJoCo cannot compile the scene of '" + scenario.name +
                             "': " + error);
  model_.reset(m);

  boxes_ = ScenarioBoxes(scenario);
  box_geom_.assign(boxes_.size(), -1);
  box_mocap_.assign(boxes_.size(), -1);
  geom_box_.assign(m->ngeom, -1);
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const std::string geom = i == 0 ? "floor" : "terrain_" + boxes_[i].name;
    const int g = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
    if (g < 0) throw std::runtime_error("SimScene: geom '" + geom + "' missing after compile");
    box_geom_[i] = g;
    geom_box_[g] = static_cast<int>(i);
    const int body = m->geom_bodyid[g];
    if (body > 0 && m->body_mocapid[body] >= 0) box_mocap_[i] = m->body_mocapid[body];
  }
}

}  // namespace footfall::sim
