#include "momentum/planner/plan_report.hpp"

#include <Eigen/QR>

#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/collision.hpp"
#include "momentum/algorithms/cubic_hermite.hpp"
#include "momentum/algorithms/dynamics.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/geometry_proto.hpp"
#include "momentum/nlp/knot_evaluator.hpp"

namespace momentum {
namespace {

Eigen::Map<const VectorX> segment(const double* x, int start, int n) { return {x + start, n}; }

// The plan's curve on interval k (knots k − 1, k) at s in [0, 1], as the controller draws it: the
// cubic Hermite of (q, q̇), or with the Hermite–Simpson scheme's midpoint acceleration the quartic.
void planCurve(const VariableLayout& layout, const double* x, double dt, int k, double s, VectorX& q, VectorX& qd,
               VectorX& qdd) {
  const int nq = layout.nq();
  const auto q0 = segment(x, layout.q(k - 1), nq), qd0 = segment(x, layout.qd(k - 1), nq);
  const auto q1 = segment(x, layout.q(k), nq), qd1 = segment(x, layout.qd(k), nq);
  if (layout.quarticIntervals()) {
    VectorX mid(nq);
    midpointOutput(layout, x, k, MidpointWeights(dt), MidpointWeights::kQdd, mid);
    quarticHermite(s, dt, q0, qd0, q1, qd1, mid, q, qd);
    quarticHermiteAcceleration(s, dt, q0, qd0, q1, qd1, mid, qdd);
    return;
  }
  cubicHermite(s, dt, q0, qd0, q1, qd1, q, qd);
  cubicHermiteAcceleration(s, dt, q0, qd0, q1, qd1, qdd);
}

double orientationError(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

}  // namespace

void fillCollisionCheck(const Model& model, const VariableLayout& layout, const double* x, double dt,
                        plan::CollisionCheck* out) {
  out->Clear();
  if (model.collision_pairs.empty()) return;
  Data data(model);
  const int nq = model.nq();
  VectorX q(nq), qd(nq), qdd(nq);
  ClosestPair closest;
  double when = 0.0;
  auto at = [&](double t) {
    forwardKinematics(model, data, q);
    const ClosestPair c = closestCollisionPair(model, data);
    if (c.distance < closest.distance) {
      closest = c;
      when = t;
    }
  };
  for (int k = 0; k < layout.knots(); ++k) {
    q = segment(x, layout.q(k), nq);
    at(k * dt);
    if (k + 1 == layout.knots()) break;
    planCurve(layout, x, dt, k + 1, 0.5, q, qd, qdd);
    at((k + 0.5) * dt);
  }
  if (closest.pair < 0) return;  // no finite distance (an iterate with NaN)
  const CollisionPair& pair = model.collision_pairs[static_cast<size_t>(closest.pair)];
  out->set_min_distance(closest.distance);
  out->set_closest_pair(model.collision_shapes[static_cast<size_t>(pair.first)].link + " / " +
                        model.collision_shapes[static_cast<size_t>(pair.second)].link);
  out->set_closest_time(when);
}

double dynamicConsistency(const Model& model, const VariableLayout& layout, const double* x, double dt) {
  Data data(model);
  const int nq = model.nq();
  const double m = model.total_mass;
  auto angularAboutContact = [&](int k, Vector3& contact) {
    computeCentroidal(model, data, segment(x, layout.q(k), nq), segment(x, layout.qd(k), nq));
    contact = Vector3(x[layout.q(k) + kBallX], x[layout.q(k) + kBallY], 0.0);
    return Vector3(data.momentum.tail<3>() + (data.com - contact).cross(Vector3(data.momentum.head<3>())));
  };
  Vector3 c_prev;
  Vector3 k_prev = angularAboutContact(0, c_prev);
  double worst = 0.0;
  for (int k = 1; k < layout.knots(); ++k) {
    Vector3 c;
    const Vector3 kc = angularAboutContact(k, c);
    const Vector3 l = data.momentum.head<3>();
    const Vector3 c_dot(x[layout.qd(k) + kBallX], x[layout.qd(k) + kBallY], 0.0);
    const Vector3 residual =
        (kc - k_prev) / dt + c_dot.cross(l) - (data.com - c).cross(Vector3(0, 0, -m * model.gravity));
    worst = std::max(worst, residual.head<2>().cwiseAbs().maxCoeff());
    k_prev = kc;
  }
  return worst;
}

Eigen::Vector2d balanceResidualAboutContact(const Model& model, Data& data, const VectorX& q, const VectorX& qd,
                                            const VectorX& qdd) {
  computeCentroidalDerivatives(model, data, q, qd);
  // ḣ = A(q) q̈ + Ȧ(q, q̇) q̇ of the full model; about the contact c, gravity's moment balances
  // ḣ_angular + (r − c) × ḣ_linear (the contact force has none, and ċ × l cancels).
  const Vector6 h_dot = data.centroidal_matrix * qdd + data.centroidal_bias;
  const Vector3 weight(0, 0, -model.total_mass * model.gravity);
  const Vector3 lever = data.com - Vector3(q[kBallX], q[kBallY], 0.0);
  return (h_dot.tail<3>() + lever.cross(Vector3(h_dot.head<3>()) - weight)).head<2>();
}

double referenceDynamicConsistency(const Model& model, const VariableLayout& layout, const double* x, double dt) {
  Data data(model);
  const int nq = model.nq();
  VectorX q(nq), qd(nq), qdd(nq);
  double worst = 0.0;
  for (int k = 1; k < layout.knots(); ++k) {
    for (const double s : kBalanceSamples) {
      planCurve(layout, x, dt, k, s, q, qd, qdd);
      worst = std::max(worst, balanceResidualAboutContact(model, data, q, qd, qdd).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

void fillPlan(const Model& model, const PlanningProblem& problem, const VariableLayout& layout, const double* x,
              plan::Plan* out) {
  const int nq = model.nq();
  out->set_task_name(problem.name);
  out->clear_joint_names();
  for (const auto& name : model.jointNames()) out->add_joint_names(name);
  out->clear_end_effector_names();
  for (const auto& ee : model.end_effectors) out->add_end_effector_names(ee.name);
  out->set_dt(problem.dt);
  out->clear_knots();

  Data data(model);
  MatrixX s(nq, model.nu());
  VectorX mid_qdd(nq);
  double worst_ratio = 0.0;
  int worst_input = 0, worst_knot = 0;
  for (int k = 0; k < layout.knots(); ++k) {
    auto* knot = out->add_knots();
    knot->set_t(k * problem.dt);
    const auto q = segment(x, layout.q(k), nq), qd = segment(x, layout.qd(k), nq), qdd = segment(x, layout.qdd(k), nq);
    for (int j = 0; j < nq; ++j) {
      knot->add_q(q[j]);
      knot->add_qd(qd[j]);
      knot->add_qdd(qdd[j]);
    }
    if (layout.quarticIntervals() && k > 0) {
      midpointOutput(layout, x, k, MidpointWeights(problem.dt), MidpointWeights::kQdd, mid_qdd);
      for (int j = 0; j < nq; ++j) knot->add_qdd_mid(mid_qdd[j]);
    }
    toProto(Eigen::Map<const Vector3>(x + layout.com(k)), knot->mutable_com());
    toProto(Eigen::Map<const Vector3>(x + layout.comVelocity(k)), knot->mutable_com_velocity());
    toProto(Eigen::Map<const Vector3>(x + layout.comAcceleration(k)), knot->mutable_com_acceleration());
    toProto(Eigen::Map<const Vector3>(x + layout.force(k)), knot->mutable_contact_force());
    knot->set_contact_torque_z(x[layout.torqueZ(k)]);
    toProto(Eigen::Map<const Vector3>(x + layout.momentum(k)), knot->mutable_momentum()->mutable_linear());
    toProto(Eigen::Map<const Vector3>(x + layout.momentum(k) + 3), knot->mutable_momentum()->mutable_angular());
    toProto(Eigen::Map<const Vector3>(x + layout.momentumRate(k)), knot->mutable_momentum_rate()->mutable_linear());
    toProto(Eigen::Map<const Vector3>(x + layout.momentumRate(k) + 3),
            knot->mutable_momentum_rate()->mutable_angular());
    forwardKinematics(model, data, q);
    for (const auto& ee : model.end_effectors) {
      auto* pose = knot->add_end_effectors();
      toProto(data.frame_pose[static_cast<size_t>(ee.frame)].translation(), pose->mutable_position());
      toProto(frameQuaternion(data, ee.frame), pose->mutable_orientation());
    }
    // Actuator inputs: the least-squares u with S(q) u = M q̈ + C q̇ + G (the lean rows, which
    // no input drives directly, carry the plan's dynamic inconsistency).
    rnea(model, data, q, qd, qdd);
    actuationMatrix(model, q, s);
    const VectorX u = s.colPivHouseholderQr().solve(data.tau);
    for (int i = 0; i < u.size(); ++i) {
      knot->add_actuator_inputs(u[i]);
      const int coordinate = Model::coordinateOf(i);
      const double ratio = std::abs(u[i]) / model.limits.effort_max[coordinate];
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_input = coordinate;
        worst_knot = k;
      }
    }
  }
  out->mutable_actuator_check()->set_max_ratio(worst_ratio);
  out->mutable_actuator_check()->set_worst_input(model.joints[static_cast<size_t>(worst_input)].name);
  out->mutable_actuator_check()->set_worst_knot(worst_knot);

  const int last = layout.knots() - 1;
  auto* errors = out->mutable_goal_errors();
  errors->clear_end_effectors();
  forwardKinematics(model, data, segment(x, layout.q(last), nq));
  for (const auto& o : problem.end_effectors) {
    const auto& ee = model.end_effectors[static_cast<size_t>(o.end_effector)];
    auto* e = errors->add_end_effectors();
    e->set_name(ee.name);
    e->set_position_error((data.frame_pose[static_cast<size_t>(ee.frame)].translation() - o.position).norm());
    e->set_orientation_error(o.orientation ? orientationError(frameQuaternion(data, ee.frame), *o.orientation) : 0.0);
  }
  const Eigen::Vector2d ball_end(x[layout.q(last) + kBallX], x[layout.q(last) + kBallY]);
  const Eigen::Vector2d ball_start(x[layout.q(0) + kBallX], x[layout.q(0) + kBallY]);
  if (problem.base_weight.maxCoeff() > 0.0) errors->set_base_position_error((ball_end - problem.base_goal).norm());
  errors->set_final_com_offset((Eigen::Vector2d(x[layout.com(last)], x[layout.com(last) + 1]) - ball_end).norm());
  // The full model's momentum A(q) q̇ at the last two knots, not the (bounded) h variables.
  computeCentroidal(model, data, segment(x, layout.q(last - 1), nq), segment(x, layout.qd(last - 1), nq));
  const Vector6 h_before = data.momentum;
  computeCentroidal(model, data, segment(x, layout.q(last), nq), segment(x, layout.qd(last), nq));
  errors->set_final_momentum_norm(data.momentum.norm());
  errors->set_final_momentum_rate_norm(((data.momentum - h_before) / problem.dt).norm());
  errors->set_ball_travel((ball_end - ball_start).norm());
  errors->set_final_max_velocity(segment(x, layout.qd(last), nq).cwiseAbs().maxCoeff());
  fillCollisionCheck(model, layout, x, problem.dt, out->mutable_collision_check());
  out->mutable_statistics()->set_dynamic_consistency(dynamicConsistency(model, layout, x, problem.dt));
  out->mutable_statistics()->set_reference_dynamic_consistency(
      referenceDynamicConsistency(model, layout, x, problem.dt));
}

}  // namespace momentum
