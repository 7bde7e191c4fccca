#pragma once
// The robot's URDF visual shapes (box, cylinder, sphere; meshes are skipped) and their poses in {I}
// for a configuration, from our kinematics: what the report's 3D replay draws.
#include <array>
#include <string>
#include <vector>

#include "momentum/model/data.hpp"

namespace momentum::cli {

struct VisualShape {
  std::string link;
  std::string type;            // box, cylinder, sphere
  std::array<double, 3> size;  // box: x, y, z; cylinder: radius, length; sphere: radius (m)
  std::array<double, 4> rgba;
  int frame = -1;                                            // the model frame of its link
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

std::vector<VisualShape> visualShapes(const Model& model, const std::string& urdf_xml);

// Per shape: position (m) then orientation quaternion (x, y, z, w), in {I}.
std::vector<std::array<double, 7>> shapePoses(const Model& model, Data& data, const std::vector<VisualShape>& shapes,
                                              const VectorX& q);

}  // namespace momentum::cli
