#include "report_scene.hpp"

#include <urdf_parser/urdf_parser.h>

#include <stdexcept>

#include "momentum/algorithms/kinematics.hpp"

namespace momentum::cli {

std::vector<VisualShape> visualShapes(const Model& model, const std::string& urdf_xml) {
  const auto urdf = urdf::parseURDF(urdf_xml);
  if (!urdf) throw std::runtime_error("the model's URDF does not parse");
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  std::vector<VisualShape> out;
  for (const auto& link : links) {
    const int frame = model.frameIndex(link->name);
    if (frame < 0) continue;
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      VisualShape s;
      s.link = link->name;
      s.frame = frame;
      const auto& g = *visual->geometry;
      if (g.type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.type = "box";
        s.size = {b.dim.x, b.dim.y, b.dim.z};
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        s.type = "cylinder";
        s.size = {c.radius, c.length, 0.0};
      } else if (g.type == urdf::Geometry::SPHERE) {
        s.type = "sphere";
        s.size = {static_cast<const urdf::Sphere&>(g).radius, 0.0, 0.0};
      } else {
        continue;  // meshes: the report draws primitives only
      }
      s.rgba = {0.6, 0.6, 0.65, 1.0};
      if (visual->material) {
        const auto& c = visual->material->color;
        if (c.r + c.g + c.b > 0.0) s.rgba = {c.r, c.g, c.b, c.a};
      }
      const auto& o = visual->origin;
      double qx, qy, qz, qw;
      o.rotation.getQuaternion(qx, qy, qz, qw);
      s.origin = Eigen::Isometry3d::Identity();
      s.origin.translate(Vector3(o.position.x, o.position.y, o.position.z));
      s.origin.rotate(Eigen::Quaterniond(qw, qx, qy, qz));
      out.push_back(s);
    }
  }
  return out;
}

std::vector<std::array<double, 7>> shapePoses(const Model& model, Data& data, const std::vector<VisualShape>& shapes,
                                              const VectorX& q) {
  forwardKinematics(model, data, q);
  std::vector<std::array<double, 7>> out;
  out.reserve(shapes.size());
  for (const auto& s : shapes) {
    const Eigen::Isometry3d pose = data.frame_pose[static_cast<size_t>(s.frame)] * s.origin;
    const Eigen::Quaterniond r(pose.rotation());
    out.push_back({pose.translation().x(), pose.translation().y(), pose.translation().z(), r.x(), r.y(), r.z(), r.w()});
  }
  return out;
}

}  // namespace momentum::cli
