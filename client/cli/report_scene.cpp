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

std::vector<Bone> armBones(const Model& model, const std::string& urdf_xml) {
  const auto urdf = urdf::parseURDF(urdf_xml);
  if (!urdf) throw std::runtime_error("the model's URDF does not parse");
  Data data(model);
  forwardKinematics(model, data, VectorX::Zero(model.nq()));
  std::vector<Bone> out;
  for (const auto& [name, joint] : urdf->joints_) {
    Bone b;
    b.link = joint->child_link_name;
    b.parent_frame = model.frameIndex(joint->parent_link_name);
    b.child_frame = model.frameIndex(joint->child_link_name);
    if (b.parent_frame < 0 || b.child_frame < 0) continue;
    if (model.frames[static_cast<size_t>(b.parent_frame)].body < kBaseDofs) continue;  // the body, the ball
    const Vector3 a = data.frame_pose[static_cast<size_t>(b.parent_frame)].translation();
    const Vector3 c = data.frame_pose[static_cast<size_t>(b.child_frame)].translation();
    if ((c - a).norm() < 0.01) continue;
    b.radius = 0.035;
    const auto link = urdf->getLink(b.link);
    if (link && link->visual && link->visual->geometry && link->visual->geometry->type == urdf::Geometry::SPHERE) {
      b.radius = static_cast<const urdf::Sphere&>(*link->visual->geometry).radius;
    }
    out.push_back(b);
  }
  return out;
}

std::vector<std::array<double, 6>> bonePoses(const Data& data, const std::vector<Bone>& bones) {
  std::vector<std::array<double, 6>> out;
  out.reserve(bones.size());
  for (const auto& b : bones) {
    const Vector3 a = data.frame_pose[static_cast<size_t>(b.parent_frame)].translation();
    const Vector3 c = data.frame_pose[static_cast<size_t>(b.child_frame)].translation();
    out.push_back({a.x(), a.y(), a.z(), c.x(), c.y(), c.z()});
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
