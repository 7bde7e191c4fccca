#include "momentum/transport/ros_trajectories.hpp"

#include "momentum/transport/ros_tf.hpp"
#include "ros_plan_support.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace momentum::transport {
namespace {

namespace tm = trajectory_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;

template <class Repeated>
std::vector<double> slice(const Repeated& r, int begin, int end) {
  return {r.begin() + begin, r.begin() + end};
}

gm::Vector3_ vector3(const Vector3& v) {
  gm::Vector3_ out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

gm::Twist_ twist(const Vector3& linear, const Vector3& angular) {
  gm::Twist_ t;
  t.linear(vector3(linear));
  t.angular(vector3(angular));
  return t;
}

}  // namespace

tm::JointTrajectory_ toJointTrajectory(const plan::Plan& p, const Model& model) {
  tm::JointTrajectory_ t;
  t.header().frame_id("world");
  t.header().stamp(stampOf(p));
  t.joint_names({p.joint_names().begin(), p.joint_names().end()});
  const size_t n = static_cast<size_t>(p.joint_names_size());
  for (const auto& k : p.knots()) {
    tm::JointTrajectoryPoint_ point;
    point.positions({k.q().begin(), k.q().end()});
    point.velocities({k.qd().begin(), k.qd().end()});
    point.accelerations({k.qdd().begin(), k.qdd().end()});
    // The two lean coordinates have no actuator: effort 0.
    if (k.actuator_inputs_size() == model.nu() && n == static_cast<size_t>(model.nq())) {
      std::vector<double> effort(n, 0.0);
      for (int i = 0; i < model.nu(); ++i) effort[static_cast<size_t>(Model::coordinateOf(i))] = k.actuator_inputs(i);
      point.effort(std::move(effort));
    }
    point.time_from_start(durationOf(k.t()));
    t.points().push_back(std::move(point));
  }
  return t;
}

tm::JointTrajectory_ toArmTrajectory(const plan::Plan& p, const Model& model, bool with_effort) {
  requireModelsPlan(p, model);
  const int nq = model.nq();
  tm::JointTrajectory_ t;
  t.header().frame_id("world");
  t.header().stamp(stampOf(p));
  t.joint_names({p.joint_names().begin() + kBaseDofs, p.joint_names().end()});
  for (const auto& k : p.knots()) {
    tm::JointTrajectoryPoint_ point;
    point.positions(slice(k.q(), kBaseDofs, nq));
    point.velocities(slice(k.qd(), kBaseDofs, nq));
    point.accelerations(slice(k.qdd(), kBaseDofs, nq));
    if (with_effort && k.actuator_inputs_size() == model.nu()) {
      std::vector<double> effort;
      for (int c = kBaseDofs; c < nq; ++c) effort.push_back(k.actuator_inputs(Model::inputOf(c)));
      point.effort(std::move(effort));
    }
    point.time_from_start(durationOf(k.t()));
    t.points().push_back(std::move(point));
  }
  return t;
}

tm::MultiDOFJointTrajectory_ toBaseTrajectory(const plan::Plan& p, const Model& model) {
  requireModelsPlan(p, model);
  tm::MultiDOFJointTrajectory_ t;
  t.header().frame_id("world");
  t.header().stamp(stampOf(p));
  t.joint_names({model.bodies[static_cast<size_t>(model.body_index)].name});
  for (const auto& k : p.knots()) {
    const double a = k.q(kLeanX), b = k.q(kLeanY), c = k.q(kYaw);
    const double da = k.qd(kLeanX), db = k.qd(kLeanY), dc = k.qd(kYaw);
    // The Euler chain's axes in world: x, then y turned by lean_x, then z turned by both.
    const Eigen::AngleAxisd rx(a, Vector3::UnitX()), ry(b, Vector3::UnitY()), rz(c, Vector3::UnitZ());
    const Vector3 ex = Vector3::UnitX(), ey = rx * Vector3::UnitY(), ez = rx * (ry * Vector3::UnitZ());
    const Vector3 omega_xy = da * ex + db * ey;  // of the frame the yaw axis is fixed in
    const Vector3 omega = omega_xy + dc * ez;
    // d/dt of each turned axis is the angular velocity of the frame it is fixed in, crossed with it.
    const Vector3 alpha =
        k.qdd(kLeanX) * ex + k.qdd(kLeanY) * ey + db * (da * ex).cross(ey) + k.qdd(kYaw) * ez + dc * omega_xy.cross(ez);

    const gm::Transform_ pose =
        toRosTransform(Vector3(k.q(kBallX), k.q(kBallY), model.ball_radius), Eigen::Quaterniond(rx * ry * rz));

    tm::MultiDOFJointTrajectoryPoint_ point;
    point.transforms({pose});
    point.velocities({twist(Vector3(k.qd(kBallX), k.qd(kBallY), 0.0), omega)});
    point.accelerations({twist(Vector3(k.qdd(kBallX), k.qdd(kBallY), 0.0), alpha)});
    point.time_from_start(durationOf(k.t()));
    t.points().push_back(std::move(point));
  }
  return t;
}

}  // namespace momentum::transport
