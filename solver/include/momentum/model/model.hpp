#pragma once
// The immutable planning model of a single-ball balancing robot: a tree of one-degree-of-freedom
// joints in depth-first order, so that the subtree of joint k is the index range
// [k, subtree_end[k]). Joint k moves body k. Per-evaluation state lives in Data (data.hpp).
#include <limits>
#include <string>
#include <vector>

#include "momentum/spatial/spatial.hpp"

namespace momentum {

enum class JointType { kPrismatic, kRevolute };

struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int parent = -1;              // parent body, -1 for the inertial frame
  Eigen::Isometry3d placement;  // joint frame in the parent body's frame at q = 0
  Vector3 axis;                 // unit axis in the joint (= child body) frame
};

struct Body {
  std::string name;  // URDF link it came from ("" for the massless links of the base chain)
  double mass = 0.0;
  Vector3 com = Vector3::Zero();      // in the body frame
  Matrix3 inertia = Matrix3::Zero();  // about the COM, body-frame axes
};

// A named frame rigidly attached to a body (every URDF link becomes one).
struct Frame {
  std::string name;
  int body = 0;
  Eigen::Isometry3d placement;  // frame pose in its body's frame
  std::string parent_link;      // the URDF's parent link ("" for the root link): the tf tree
  // The link's own share of its body: its URDF mass and COM in the body's frame (mass_change.hpp
  // moves it; 0 for the ball, whose mass is the model's ball_mass).
  double link_mass = 0.0;
  Vector3 link_com = Vector3::Zero();
};

struct EndEffector {
  std::string name;
  int frame = 0;
};

// A collision shape of the URDF's <collision>, as the planner approximates it: a capsule, the points
// within `radius` of the segment [a, b] in its body's frame (a sphere when a == b). A cylinder becomes
// the capsule around its whole axis (which contains it), a box its circumscribed sphere.
struct CollisionShape {
  std::string link;      // URDF link
  std::string geometry;  // the URDF's: "sphere", "cylinder" or "box"
  int body = 0;
  Vector3 a = Vector3::Zero(), b = Vector3::Zero();
  double radius = 0.0;
  int chain = -1;  // the first joint off the body of the arm that moves it; -1: the body or the ball
};

// Two shapes (indices into Model::collision_shapes) kept apart by the self-collision margin.
struct CollisionPair {
  int first = 0, second = 0;
};

struct Limits {
  VectorX q_lower, q_upper;  // rad or m
  VectorX qd_max;            // symmetric, rad/s or m/s
  VectorX qdd_max;           // symmetric, rad/s^2 or m/s^2
  VectorX effort_max;        // generalized-force limits of the actuated coordinates (N or N m)
};

// The five base coordinates come first: ball x, y (m); body Euler angles x, y, z (rad).
inline constexpr int kBallX = 0;
inline constexpr int kBallY = 1;
inline constexpr int kLeanX = 2;
inline constexpr int kLeanY = 3;
inline constexpr int kYaw = 4;
inline constexpr int kBaseDofs = 5;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Model {
  std::vector<Joint> joints;  // joint k moves body k
  std::vector<Body> bodies;
  std::vector<int> subtree_end;
  std::vector<Frame> frames;
  std::vector<EndEffector> end_effectors;
  Limits limits;

  double ball_radius = 0.0;
  double ball_mass = 0.0;
  double ball_inertia = 0.0;  // isotropic rotational inertia of the ball about its centre
  double gravity = 9.81;      // along -z
  double total_mass = 0.0;
  int body_index = kYaw;  // the body whose pose the Euler angles describe
  VectorX neutral_pose;   // upright at rest, arms in a comfortable pose

  // Self-collision: every arm shape against the body's, the ball's and the other arms' shapes, but
  // for adjacent links and the pairs closer than the margin in the neutral pose (touching by
  // construction: a shoulder and the body it is mounted on), as MoveIt's setup assistant disables
  // "adjacent" and "default" collisions. Pairs of the same two chains (an arm and the base, or two
  // arms) form a group, in order.
  std::vector<CollisionShape> collision_shapes;
  std::vector<CollisionPair> collision_pairs;
  double collision_margin = 0.0;       // m, between the surfaces of each pair
  double planning_effort_share = 1.0;  // of each actuator limit, for plans (the rest is the feedback's)

  int nq() const { return static_cast<int>(joints.size()); }
  int nu() const { return nq() - 2; }  // the two lean angles are unactuated
  // The actuation map, the one place that says which coordinate each of the nu actuator inputs
  // u = [f_x, f_y, τ_yaw, arm torques...] drives: f_x, f_y the ball (x, y), τ_yaw the yaw angle,
  // arm torque i arm joint i. The lean angles have no actuator (inputOf returns -1).
  static int coordinateOf(int input) { return input < 2 ? input : input == 2 ? kYaw : input + 2; }
  static int inputOf(int coordinate) {
    return coordinate == kLeanX || coordinate == kLeanY ? -1
           : coordinate < 2                             ? coordinate
           : coordinate == kYaw                         ? 2
                                                        : coordinate - 2;
  }
  bool isAncestorOrSelf(int ancestor, int body) const {
    return ancestor <= body && body < subtree_end[static_cast<size_t>(ancestor)];
  }
  // Index of the named joint, frame or end effector, or -1.
  int jointIndex(const std::string& name) const;
  int frameIndex(const std::string& name) const;
  int endEffectorIndex(const std::string& name) const;
  std::vector<std::string> jointNames() const;
};

}  // namespace momentum
