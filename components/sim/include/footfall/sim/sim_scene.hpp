// The MuJoCo scene of one scenario: the biped of models/biped.xml plus the floor (a plane at
// z = 0) and the scenario's boxes. Boxes that an event moves become mocap bodies (a stone
// pulled by a rope: kinematic, it pushes the robot but nothing pushes it); the others are
// static geoms of the world body.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "footfall/sim/depth_camera.hpp"
#include "footfall/sim/scenario.hpp"

namespace footfall::sim {

/// The biped MJCF shipped in the source tree (components/sim/models/biped.xml).
std::string DefaultBipedModelPath();

/// The floor as a Box for the camera and WorldState: top at z = 0, 100 m square.
Box FloorBox(bool forbidden);

/// The scenario's terrain as Boxes: boxes()[0] is the floor, then terrain[i] at i + 1.
std::vector<Box> ScenarioBoxes(const Scenario& scenario);

/// The scene's MJCF text: the robot file with the terrain inserted before </worldbody>.
/// @throws std::runtime_error if the robot file cannot be read or has no </worldbody>.
std::string BuildSceneXml(const Scenario& scenario, const std::string& robot_model_path);

/// A compiled scene and the map from boxes to MuJoCo ids.
class SimScene {
 public:
  /// Builds and compiles the scene. @throws std::runtime_error with MuJoCo's message.
  SimScene(const Scenario& scenario, const std::string& robot_model_path = DefaultBipedModelPath());

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  const Scenario& scenario() const { return scenario_; }
  /// Boxes at their initial poses (index 0 = floor, i + 1 = scenario.terrain[i]).
  const std::vector<Box>& initial_boxes() const { return boxes_; }
  /// MuJoCo geom id of box i (the floor's is the plane).
  int box_geom(int i) const { return box_geom_[i]; }
  /// Mocap index of box i, or -1 when it is static.
  int box_mocap(int i) const { return box_mocap_[i]; }
  /// Box index of a geom, or -1 when the geom is not terrain.
  int geom_box(int geom) const { return geom_box_[geom]; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  Scenario scenario_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::vector<Box> boxes_;
  std::vector<int> box_geom_, box_mocap_, geom_box_;
};

}  // namespace footfall::sim
