// WorldState -> the boxes and poses the vision-side simulators need, with validation.
#pragma once

#include <string>
#include <vector>

#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/sim/depth_camera.hpp"

namespace footfall::sim {

/// Fills `boxes` from a WorldState; returns "" or why the message was refused (a NaN or
/// non-unit pose, a size that is not positive, no boxes at all).
inline std::string BoxesFromWorld(const footfall::msg::WorldState& w, std::vector<Box>* boxes) {
  if (w.boxes().empty()) return "WorldState has no terrain boxes";
  boxes->resize(w.boxes().size());
  for (std::size_t i = 0; i < w.boxes().size(); ++i) {
    const auto& b = w.boxes()[i];
    if (!msg_conversion::IsValid(b.pose())) return "box '" + b.name() + "' has an invalid pose";
    const Eigen::Vector3d size = msg_conversion::FromMsg(b.size());
    if (!(size.minCoeff() > 0.0) || !size.allFinite()) return "box '" + b.name() + "' has a non-positive size";
    (*boxes)[i].name = b.name();
    (*boxes)[i].pose = msg_conversion::FromMsg(b.pose());
    (*boxes)[i].size = size;
    (*boxes)[i].forbidden = b.forbidden();
  }
  return "";
}

}  // namespace footfall::sim
