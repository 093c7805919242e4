#include "footfall/control/robot_model.hpp"

#include <cmath>
#include <sstream>

namespace footfall::control {

std::string RobotModel::Validate() const {
  auto positive = [](const char* name, double v) -> std::string {
    if (!(std::isfinite(v) && v > 0.0)) {
      std::ostringstream s;
      s << "RobotModel." << name << " must be finite and > 0, got " << v;
      return s.str();
    }
    return "";
  };
  for (auto [name, v] : {std::pair{"hip_offset_y", hip_offset_y}, {"thigh_length", thigh_length},
                         {"shank_length", shank_length}, {"ankle_height", ankle_height},
                         {"pelvis_mass", pelvis_mass}, {"foot_length", foot_length},
                         {"foot_width", foot_width}}) {
    std::string r = positive(name, v);
    if (!r.empty()) return r;
  }
  for (int i = 0; i < kJointsPerLeg; ++i) {
    if (!(q_min[i] < q_max[i])) {
      std::ostringstream s;
      s << "RobotModel.q_min[" << i << "] = " << q_min[i] << " must be below q_max[" << i
        << "] = " << q_max[i];
      return s.str();
    }
  }
  return "";
}

}  // namespace footfall::control
