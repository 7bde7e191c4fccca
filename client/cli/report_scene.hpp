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

// An arm link drawn between its two joints: the segment from its parent link's origin to its own
// (the URDF puts each link's sphere at its COM, so the spheres alone look like beads on a string).
struct Bone {
  std::string link;  // the child link
  int parent_frame = -1, child_frame = -1;
  double radius = 0.0;  // m: the link's visual sphere's, else 3.5 cm
};

// One bone per URDF joint between two links off the base (the arms), longer than 1 cm at q = 0.
std::vector<Bone> armBones(const Model& model, const std::string& urdf_xml);

// Per shape: position (m) then orientation quaternion (x, y, z, w), in {I}.
std::vector<std::array<double, 7>> shapePoses(const Model& model, Data& data, const std::vector<VisualShape>& shapes,
                                              const VectorX& q);
// Per bone: its two end points (x0, y0, z0, x1, y1, z1) in {I}, from data's kinematics (after
// shapePoses or forwardKinematics at the configuration).
std::vector<std::array<double, 6>> bonePoses(const Data& data, const std::vector<Bone>& bones);

}  // namespace momentum::cli
