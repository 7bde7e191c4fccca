#include "momentum/model/model_loader.hpp"

#include "momentum/common/install_paths.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/collision.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/stable_hash.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/mass_properties.hpp"

#include <Eigen/LU>

namespace momentum {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  out.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  out.translation() = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

MassProperties linkMass(const urdf::Link& link, const Eigen::Isometry3d& link_in_body) {
  MassProperties out;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
    throw ModelError("link '" + link.name + "': mass must be finite and >= 0");
  }
  Matrix3 i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!i.allFinite()) throw ModelError("link '" + link.name + "': inertia is not finite");
  const Eigen::Isometry3d com_frame = link_in_body * toIsometry(in.origin);
  out.mass = in.mass;
  out.com = com_frame.translation();
  out.inertia = com_frame.linear() * i * com_frame.linear().transpose();
  return out;
}

class TreeBuilder {
 public:
  TreeBuilder(const config::ModelConfig& config, const urdf::ModelInterface& urdf, Model& model)
      : config_(config), urdf_(urdf), model_(model) {}

  void build() {
    const auto body_link = urdf_.getLink(config_.body_link());
    if (!body_link) throw ModelError("body_link '" + config_.body_link() + "' is not a link of the URDF");
    if (urdf_.getRoot()->name != body_link->name) {
      throw ModelError("body_link '" + config_.body_link() + "' must be the URDF's root link (root is '" +
                       urdf_.getRoot()->name + "')");
    }
    const auto ball_link = urdf_.getLink(config_.ball_link());
    if (!ball_link) throw ModelError("ball_link '" + config_.ball_link() + "' is not a link of the URDF");
    if (!ball_link->parent_joint || ball_link->parent_joint->parent_link_name != body_link->name) {
      throw ModelError("ball_link '" + config_.ball_link() + "' must be a child of body_link '" + config_.body_link() +
                       "'");
    }
    if (!ball_link->child_links.empty()) {
      throw ModelError("ball_link '" + config_.ball_link() + "' must have no child links");
    }
    ball_name_ = ball_link->name;
    addBase(*ball_link);
    for (const auto& ee : config_.end_effectors()) {
      if (!urdf_.getLink(ee.frame())) {
        throw ModelError("end effector '" + ee.name() + "': frame '" + ee.frame() + "' is not a link of the URDF");
      }
      if (ee.frame() == ball_name_) throw ModelError("end effector '" + ee.name() + "' cannot be the ball");
    }
    addLinkToBody(*body_link, kYaw, Eigen::Isometry3d::Identity());
    model_.subtree_end.resize(model_.joints.size());
    for (int k = model_.nq() - 1; k >= 0; --k) {
      int end = k + 1;
      for (int c = k + 1; c < model_.nq(); ++c) {
        if (model_.joints[static_cast<size_t>(c)].parent == k)
          end = std::max(end, model_.subtree_end[static_cast<size_t>(c)]);
      }
      model_.subtree_end[static_cast<size_t>(k)] = end;
    }
  }

 private:
  int addJoint(const std::string& name, JointType type, int parent, const Eigen::Isometry3d& placement,
               const Vector3& axis, const std::string& body_name) {
    Joint j;
    j.name = name;
    j.type = type;
    j.parent = parent;
    j.placement = placement;
    j.axis = axis;
    model_.joints.push_back(j);
    Body b;
    b.name = body_name;
    model_.bodies.push_back(b);
    return model_.nq() - 1;
  }

  // Ball translation (x, y at height r_b) and the body's XYZ Euler angles as a chain of five
  // one-DOF joints; the ball's mass rides on the second link, which translates but never rotates.
  void addBase(const urdf::Link& ball) {
    const double r = config_.ball_radius();
    Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
    lift.translation() = Vector3(0, 0, r);
    const Eigen::Isometry3d id = Eigen::Isometry3d::Identity();
    addJoint("ball_x", JointType::kPrismatic, -1, lift, Vector3::UnitX(), "");
    addJoint("ball_y", JointType::kPrismatic, kBallX, id, Vector3::UnitY(), ball.name);
    addJoint("lean_x", JointType::kRevolute, kBallY, id, Vector3::UnitX(), "");
    addJoint("lean_y", JointType::kRevolute, kLeanX, id, Vector3::UnitY(), "");
    addJoint("yaw", JointType::kRevolute, kLeanY, id, Vector3::UnitZ(), config_.body_link());

    const MassProperties p = linkMass(ball, Eigen::Isometry3d::Identity());
    if (p.mass <= 0.0) throw ModelError("ball_link '" + ball.name + "' needs a positive mass");
    const double mean = p.inertia.trace() / 3.0;
    if ((p.inertia - mean * Matrix3::Identity()).norm() > 1e-6 * std::max(1.0, mean)) {
      throw ModelError("ball_link '" + ball.name + "' must have an isotropic inertia (ixx = iyy = izz, no products)");
    }
    model_.ball_mass = p.mass;
    model_.ball_inertia = mean;
    Body& b = model_.bodies[kBallY];
    b.mass = p.mass;  // the ball's rotation is added analytically from the rolling constraint
    Frame f;
    f.name = ball.name;
    f.body = kBallY;
    f.placement = id;
    f.parent_link = config_.body_link();
    model_.frames.push_back(f);
    addCollisionShapes(ball, kBallY, id);
  }

  // The link's <collision> shapes as capsules in the body's frame (CollisionShape).
  void addCollisionShapes(const urdf::Link& link, int body, const Eigen::Isometry3d& link_in_body) {
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      const Eigen::Isometry3d placement = link_in_body * toIsometry(collision->origin);
      CollisionShape shape;
      shape.link = link.name;
      shape.body = body;
      shape.a = shape.b = placement.translation();
      const urdf::Geometry& g = *collision->geometry;
      if (g.type == urdf::Geometry::SPHERE) {
        shape.geometry = "sphere";
        shape.radius = static_cast<const urdf::Sphere&>(g).radius;
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        shape.geometry = "cylinder";
        shape.radius = c.radius;
        shape.a = placement * Vector3(0, 0, -0.5 * c.length);
        shape.b = placement * Vector3(0, 0, 0.5 * c.length);
      } else if (g.type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(g);
        shape.geometry = "box";
        shape.radius = 0.5 * Vector3(b.dim.x, b.dim.y, b.dim.z).norm();
      } else {
        throw ModelError("link '" + link.name +
                         "': mesh collision geometry is not supported for self-collision (spheres, cylinders, boxes)");
      }
      if (!(shape.radius >= 0.0) || !std::isfinite(shape.radius) || !shape.a.allFinite() || !shape.b.allFinite()) {
        throw ModelError("link '" + link.name + "': collision geometry is not finite and >= 0");
      }
      model_.collision_shapes.push_back(shape);
    }
  }

  // Index of the first end effector in the subtree of `link`, for ordering children.
  int firstEndEffectorBelow(const urdf::Link& link) const {
    int best = config_.end_effectors_size();
    for (int i = 0; i < config_.end_effectors_size(); ++i) {
      for (auto l = urdf_.getLink(config_.end_effectors(i).frame()); l; l = l->getParent()) {
        if (l->name == link.name) {
          best = std::min(best, i);
          break;
        }
      }
    }
    return best;
  }

  void addLinkToBody(const urdf::Link& link, int body, const Eigen::Isometry3d& link_in_body) {
    const MassProperties own = linkMass(link, link_in_body);
    addMass(model_.bodies[static_cast<size_t>(body)], own);
    addCollisionShapes(link, body, link_in_body);
    Frame f;
    f.name = link.name;
    f.body = body;
    f.placement = link_in_body;
    f.link_mass = own.mass;
    f.link_com = link.inertial ? own.com : link_in_body.translation();
    if (link.parent_joint) f.parent_link = link.parent_joint->parent_link_name;
    model_.frames.push_back(f);

    std::vector<urdf::LinkSharedPtr> children(link.child_links.begin(), link.child_links.end());
    std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return firstEndEffectorBelow(*a) < firstEndEffectorBelow(*b);
    });
    for (const auto& child : children) {
      if (child->name == ball_name_) continue;
      const urdf::Joint& joint = *child->parent_joint;
      const Eigen::Isometry3d placement = link_in_body * toIsometry(joint.parent_to_joint_origin_transform);
      switch (joint.type) {
        case urdf::Joint::FIXED:
          addLinkToBody(*child, body, placement);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          Vector3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
          if (!axis.allFinite() || axis.norm() < 1e-9)
            throw ModelError("joint '" + joint.name + "': zero or invalid axis");
          axis.normalize();
          const JointType type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          const int k = addJoint(joint.name, type, body, placement, axis, child->name);
          addJointLimits(joint, k);
          addLinkToBody(*child, k, Eigen::Isometry3d::Identity());
          break;
        }
        default:
          throw ModelError("joint '" + joint.name +
                           "': only fixed, revolute, continuous and prismatic joints are "
                           "supported below the body (floating/planar joints only for the ball)");
      }
    }
  }

  void addJointLimits(const urdf::Joint& joint, int k) {
    JointRange r;
    if (joint.type != urdf::Joint::CONTINUOUS && joint.limits) {
      r.lower = joint.limits->lower;
      r.upper = joint.limits->upper;
      if (!(r.lower <= r.upper)) throw ModelError("joint '" + joint.name + "': lower limit above upper limit");
    }
    if (joint.limits && joint.limits->velocity > 0.0) r.velocity = joint.limits->velocity;
    if (joint.limits && joint.limits->effort > 0.0) r.effort = joint.limits->effort;
    ranges_[k] = r;
  }

 public:
  struct JointRange {
    double lower = -kInfinity, upper = kInfinity, velocity = kInfinity, effort = kInfinity;
  };
  std::map<int, JointRange> ranges_;

 private:
  const config::ModelConfig& config_;
  const urdf::ModelInterface& urdf_;
  Model& model_;
  std::string ball_name_;
};

// Solves the two lean angles so that the COM is above the contact point (a balanced rest pose).
void balanceLean(const Model& model, VectorX& q) {
  Data data(model);
  const VectorX rest = VectorX::Zero(model.nq());
  for (int iteration = 0; iteration < 20; ++iteration) {
    computeCentroidal(model, data, q, rest);
    const Eigen::Vector2d offset = data.com.head<2>() - q.head<2>();
    if (offset.norm() < 1e-12) return;
    const Eigen::Matrix2d j = data.com_jacobian.block<2, 2>(0, kLeanX);
    q.segment<2>(kLeanX) -= j.partialPivLu().solve(offset);
  }
  if (!(q.segment<2>(kLeanX).cwiseAbs().maxCoeff() < model.limits.q_upper[kLeanX])) {
    throw ModelError("model config: the neutral pose cannot be balanced within the lean limits");
  }
}

// Which arm moves each collision shape, and the pairs the planner keeps apart (Model's comment).
void selectCollisionPairs(Model& model) {
  for (auto& shape : model.collision_shapes) {
    int k = shape.body;
    if (k <= model.body_index) continue;
    while (model.joints[static_cast<size_t>(k)].parent != model.body_index)
      k = model.joints[static_cast<size_t>(k)].parent;
    shape.chain = k;
  }
  // Poses across the joints' ranges (a fixed sequence, so that a model loads the same every time):
  // a pair whose distance none of them changes cannot come closer (a shoulder's link turning
  // about its own centre, against the body) and is left out.
  std::vector<Data> poses;
  for (int s = 1; s <= 8; ++s) {
    VectorX q = model.neutral_pose;
    for (int k = kBaseDofs; k < model.nq(); ++k) {
      const double lo = model.limits.q_lower[k], hi = model.limits.q_upper[k];
      const double u = std::fmod(0.618034 * (s * model.nq() + k), 1.0);  // golden-ratio sequence in [0, 1)
      q[k] = std::isfinite(lo) && std::isfinite(hi) ? lo + u * (hi - lo) : q[k] + 2.0 * (u - 0.5);
    }
    forwardKinematics(model, poses.emplace_back(model), q);
  }
  Data data(model);
  forwardKinematics(model, data, model.neutral_pose);
  const int n = static_cast<int>(model.collision_shapes.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const int ci = model.collision_shapes[static_cast<size_t>(i)].chain;
      const int cj = model.collision_shapes[static_cast<size_t>(j)].chain;
      if (ci == cj) continue;  // two parts of the base, or of one arm
      const int bi = model.collision_shapes[static_cast<size_t>(i)].body;
      const int bj = model.collision_shapes[static_cast<size_t>(j)].body;
      const auto parent = [&](int b) { return model.joints[static_cast<size_t>(b)].parent; };
      if (parent(bi) == bj || parent(bj) == bi) continue;          // adjacent links, joined at their joint
      const CollisionPair pair{ci >= 0 ? i : j, ci >= 0 ? j : i};  // the arm's shape first
      const double at_rest = collisionDistance(model, data, pair);
      if (at_rest < model.collision_margin) continue;
      const bool moves = std::any_of(poses.begin(), poses.end(), [&](const Data& posed) {
        return std::abs(collisionDistance(model, posed, pair) - at_rest) > 1e-9;
      });
      if (moves) model.collision_pairs.push_back(pair);
    }
  }
}

void positive(double v, const std::string& field) {
  if (!(v > 0.0) || !std::isfinite(v)) throw ModelError("model config: " + field + " must be a finite number > 0");
}

}  // namespace

config::ModelConfig readModelConfig(const std::string& path) {
  config::ModelConfig config;
  try {
    readMessage(path, &config);
  } catch (const FileFormatError& e) {
    throw ModelError(std::string("model config ") + e.what());
  }
  return config;
}

Model buildModel(const config::ModelConfig& config, const std::string& urdf_xml) {
  positive(config.ball_radius(), "ball_radius");
  if (config.body_link().empty()) throw ModelError("model config: body_link is not set");
  if (config.ball_link().empty()) throw ModelError("model config: ball_link is not set");
  if (config.end_effectors().empty()) throw ModelError("model config: no end_effectors");
  const auto& bl = config.base_limits();
  positive(bl.ball_velocity(), "base_limits.ball_velocity");
  positive(bl.ball_acceleration(), "base_limits.ball_acceleration");
  positive(bl.lean_angle(), "base_limits.lean_angle");
  positive(bl.lean_rate(), "base_limits.lean_rate");
  positive(bl.lean_acceleration(), "base_limits.lean_acceleration");
  positive(bl.yaw_rate(), "base_limits.yaw_rate");
  positive(bl.yaw_acceleration(), "base_limits.yaw_acceleration");
  positive(bl.ball_drive_force(), "base_limits.ball_drive_force");
  positive(bl.yaw_torque(), "base_limits.yaw_torque");

  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  if (!urdf) throw ModelError("malformed URDF (urdfdom could not parse it)");

  Model model;
  model.ball_radius = config.ball_radius();
  model.gravity = config.gravity() == 0.0 ? 9.81 : config.gravity();
  positive(model.gravity, "gravity");
  TreeBuilder builder(config, *urdf, model);
  builder.build();

  for (const auto& ee : config.end_effectors()) {
    if (model.endEffectorIndex(ee.name()) >= 0) throw ModelError("end effector '" + ee.name() + "' named twice");
    model.end_effectors.push_back({ee.name(), model.frameIndex(ee.frame())});
  }

  const int n = model.nq();
  Limits& lim = model.limits;
  lim.q_lower = VectorX::Constant(n, -kInfinity);
  lim.q_upper = VectorX::Constant(n, kInfinity);
  lim.qd_max = VectorX::Constant(n, kInfinity);
  lim.qdd_max = VectorX::Constant(n, kInfinity);
  lim.effort_max = VectorX::Constant(n, kInfinity);
  lim.q_lower.segment<2>(kLeanX).setConstant(-bl.lean_angle());
  lim.q_upper.segment<2>(kLeanX).setConstant(bl.lean_angle());
  lim.qd_max.head<2>().setConstant(bl.ball_velocity());
  lim.qdd_max.head<2>().setConstant(bl.ball_acceleration());
  lim.qd_max.segment<2>(kLeanX).setConstant(bl.lean_rate());
  lim.qdd_max.segment<2>(kLeanX).setConstant(bl.lean_acceleration());
  lim.qd_max[kYaw] = bl.yaw_rate();
  lim.qdd_max[kYaw] = bl.yaw_acceleration();
  lim.effort_max.head<2>().setConstant(bl.ball_drive_force());
  lim.effort_max[kYaw] = bl.yaw_torque();
  lim.effort_max.segment<2>(kLeanX).setZero();
  for (const auto& [k, r] : builder.ranges_) {
    lim.q_lower[k] = r.lower;
    lim.q_upper[k] = r.upper;
    lim.qd_max[k] = r.velocity;
    lim.effort_max[k] = r.effort;
    // URDF has no acceleration limits; the arms' default follows the velocity limit reached in 0.1 s.
    lim.qdd_max[k] = std::isfinite(r.velocity) ? 10.0 * r.velocity : kInfinity;
  }
  for (const auto& b : model.bodies) model.total_mass += b.mass;
  model.neutral_pose = VectorX::Zero(n);
  for (const auto& jv : config.neutral_pose()) {
    const int k = model.jointIndex(jv.joint());
    if (k < 0) throw ModelError("model config: neutral_pose names unknown joint '" + jv.joint() + "'");
    if (!(jv.value() >= lim.q_lower[k] && jv.value() <= lim.q_upper[k])) {
      throw ModelError("model config: neutral_pose of '" + jv.joint() + "' is outside its limits");
    }
    model.neutral_pose[k] = jv.value();
  }
  balanceLean(model, model.neutral_pose);
  model.collision_margin = config.collision_margin() == 0.0 ? 0.02 : config.collision_margin();
  positive(model.collision_margin, "collision_margin");
  model.planning_effort_share = config.planning_effort_share() == 0.0 ? 1.0 : config.planning_effort_share();
  if (!(model.planning_effort_share > 0.0 && model.planning_effort_share <= 1.0)) {
    throw ModelError("model config: planning_effort_share must be in (0, 1], got " +
                     std::to_string(config.planning_effort_share()));
  }
  selectCollisionPairs(model);
  return model;
}

std::string modelUrdfPath(const std::string& config_path) {
  const config::ModelConfig config = readModelConfig(config_path);
  if (config.urdf().empty()) throw ModelError("model config '" + config_path + "': urdf is not set");
  std::filesystem::path urdf_path(config.urdf());
  if (urdf_path.is_relative()) urdf_path = std::filesystem::path(config_path).parent_path() / urdf_path;
  return urdf_path.string();
}

Model loadModel(const std::string& config_path) {
  const config::ModelConfig config = readModelConfig(config_path);
  const std::filesystem::path urdf_path(modelUrdfPath(config_path));
  std::string xml;
  try {
    xml = readFile(urdf_path.string());
  } catch (const FileFormatError& e) {
    throw ModelError(std::string("URDF: ") + e.what());
  }
  try {
    return buildModel(config, xml);
  } catch (const ModelError& e) {
    throw ModelError(urdf_path.string() + ": " + e.what());
  }
}

ModelIdentity modelIdentity(const std::string& config_path) {
  const std::string config_text = readFile(config_path);
  const std::string urdf_text = readFile(modelUrdfPath(config_path));
  // The boundary between the two files counts.
  const std::uint64_t h = stableHash(urdf_text, stableHash(std::string_view("\0", 1), stableHash(config_text)));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_text);
  if (!urdf) throw ModelError("malformed URDF '" + modelUrdfPath(config_path) + "' (urdfdom could not parse it)");
  return {urdf->getName(), hex};
}

std::string defaultModelConfigPath() { return configDir() + "/ballbot/model.pbtxt"; }

}  // namespace momentum
