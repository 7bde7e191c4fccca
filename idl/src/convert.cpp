#include "momentum/transport/convert.hpp"

#include <cmath>

#include "momentum/task_fields.hpp"

namespace momentum::transport {
namespace {

wire::Vector3_ toWire(const geometry::Vec3& v) {
  wire::Vector3_ out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

void fromWire(const wire::Vector3_& v, geometry::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

wire::Quaternion_ toWire(const geometry::Quaternion& q) {
  wire::Quaternion_ out;
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
  out.w(q.w());
  return out;
}

void fromWire(const wire::Quaternion_& q, geometry::Quaternion* out) {
  out->set_x(q.x());
  out->set_y(q.y());
  out->set_z(q.z());
  out->set_w(q.w());
}

template <class Repeated>
std::vector<double> toVector(const Repeated& r) {
  return {r.begin(), r.end()};
}

template <class Repeated>
void fill(const std::vector<double>& v, Repeated* out) {
  out->Clear();
  for (double d : v) out->Add(d);
}

}  // namespace

wire::TaskSpec_ toWire(const task::Task& task) {
  wire::TaskSpec_ s;
  s.name(task.name());
  s.intervals(task::horizonIntervals(task));
  s.dt(task.dt());
  s.q0(toVector(task.initial_state().q()));
  s.qd0(toVector(task.initial_state().qd()));
  s.qdd0(toVector(task.initial_state().qdd()));
  s.from_robot(task.initial_state().from_robot());
  for (const auto& g : task.end_effectors()) {
    wire::EndEffectorGoal_ w;
    w.name(g.name());
    w.position(toWire(g.position()));
    w.position_weight(toWire(g.position_weight()));
    w.has_orientation(g.has_orientation());
    w.orientation(toWire(g.orientation()));
    w.orientation_weight(toWire(g.orientation_weight()));
    s.end_effectors().push_back(w);
  }
  s.base_x(task.base().x());
  s.base_y(task.base().y());
  s.base_weight_x(task.base().weight_x());
  s.base_weight_y(task.base().weight_y());
  s.momentum_rate_linear_weight(toWire(task.balance().momentum_rate_linear()));
  s.momentum_rate_angular_weight(toWire(task.balance().momentum_rate_angular()));
  s.com_over_contact_weight(task.balance().com_over_contact());
  s.joint_acceleration_weight(toVector(task.joint_acceleration_weight()));
  s.friction_coefficient(task.friction_coefficient());
  s.terminal_weight(task.terminal_weight());
  s.joint_jerk_weight(task.joint_jerk_weight());
  s.hessian(static_cast<uint8_t>(task.solver().hessian()));
  s.time_budget(task.solver().time_budget());
  s.max_iterations(task.solver().max_iterations());
  s.tolerance(task.solver().tolerance());
  s.warm_start(task.solver().warm_start());
  s.discretization(static_cast<uint8_t>(task.solver().discretization()));
  s.linear_solver(static_cast<uint8_t>(task.solver().linear_solver()));
  s.warm_start_shift(task.solver().warm_start_shift());
  s.start_time(task.start_time());
  for (const auto& c : task.mass_changes()) {
    wire::MassChange_ w;
    w.link(c.link());
    w.added_mass(c.added_mass());
    w.x(c.x());
    w.y(c.y());
    w.z(c.z());
    s.mass_changes().push_back(w);
  }
  s.actuator_limits(static_cast<uint8_t>(task.actuator_limits()));
  s.self_collision(static_cast<uint8_t>(task.self_collision()));
  return s;
}

task::Task fromWire(const wire::TaskSpec_& s) {
  task::Task t;
  t.set_name(s.name());
  t.set_intervals(s.intervals());
  t.set_dt(s.dt());
  fill(s.q0(), t.mutable_initial_state()->mutable_q());
  fill(s.qd0(), t.mutable_initial_state()->mutable_qd());
  fill(s.qdd0(), t.mutable_initial_state()->mutable_qdd());
  t.mutable_initial_state()->set_from_robot(s.from_robot());
  for (const auto& w : s.end_effectors()) {
    auto* g = t.add_end_effectors();
    g->set_name(w.name());
    fromWire(w.position(), g->mutable_position());
    fromWire(w.position_weight(), g->mutable_position_weight());
    if (w.has_orientation()) {
      fromWire(w.orientation(), g->mutable_orientation());
      fromWire(w.orientation_weight(), g->mutable_orientation_weight());
    }
  }
  t.mutable_base()->set_x(s.base_x());
  t.mutable_base()->set_y(s.base_y());
  t.mutable_base()->set_weight_x(s.base_weight_x());
  t.mutable_base()->set_weight_y(s.base_weight_y());
  fromWire(s.momentum_rate_linear_weight(), t.mutable_balance()->mutable_momentum_rate_linear());
  fromWire(s.momentum_rate_angular_weight(), t.mutable_balance()->mutable_momentum_rate_angular());
  t.mutable_balance()->set_com_over_contact(s.com_over_contact_weight());
  fill(s.joint_acceleration_weight(), t.mutable_joint_acceleration_weight());
  t.set_friction_coefficient(s.friction_coefficient());
  t.set_terminal_weight(s.terminal_weight());
  t.set_joint_jerk_weight(s.joint_jerk_weight());
  // The enums go through as numbers, unknown ones too: validation (planner/task_validation.hpp)
  // rejects them by name, as it does a task file's, instead of a silent default here.
  t.mutable_solver()->set_hessian(static_cast<task::SolverOptions::Hessian>(s.hessian()));
  t.mutable_solver()->set_time_budget(s.time_budget());
  t.mutable_solver()->set_max_iterations(s.max_iterations());
  t.mutable_solver()->set_tolerance(s.tolerance());
  t.mutable_solver()->set_warm_start(s.warm_start());
  t.set_actuator_limits(static_cast<task::Task::ActuatorLimits>(s.actuator_limits()));
  t.set_self_collision(static_cast<task::Task::SelfCollision>(s.self_collision()));
  t.mutable_solver()->set_discretization(static_cast<task::SolverOptions::Discretization>(s.discretization()));
  t.mutable_solver()->set_linear_solver(static_cast<task::SolverOptions::LinearSolver>(s.linear_solver()));
  t.mutable_solver()->set_warm_start_shift(s.warm_start_shift());
  t.set_start_time(s.start_time());
  for (const auto& w : s.mass_changes()) {
    auto* c = t.add_mass_changes();
    c->set_link(w.link());
    c->set_added_mass(w.added_mass());
    c->set_x(w.x());
    c->set_y(w.y());
    c->set_z(w.z());
  }
  return t;
}

wire::PlanResult_ toWire(const plan::Plan& p) {
  wire::PlanResult_ r;
  r.status(static_cast<uint8_t>(p.statistics().status()));
  r.message(p.statistics().message());
  r.warnings({p.warnings().begin(), p.warnings().end()});
  r.task_name(p.task_name());
  r.request_id(p.request_id());
  r.start_time(p.start_time());
  r.daemon_id(p.daemon_id());
  r.joint_names({p.joint_names().begin(), p.joint_names().end()});
  r.end_effector_names({p.end_effector_names().begin(), p.end_effector_names().end()});
  r.dt(p.dt());
  for (const auto& k : p.knots()) {
    wire::Knot_ w;
    w.t(k.t());
    w.q(toVector(k.q()));
    w.qd(toVector(k.qd()));
    w.qdd(toVector(k.qdd()));
    w.qdd_mid(toVector(k.qdd_mid()));
    w.com(toWire(k.com()));
    w.com_velocity(toWire(k.com_velocity()));
    w.com_acceleration(toWire(k.com_acceleration()));
    w.contact_force(toWire(k.contact_force()));
    w.contact_torque_z(k.contact_torque_z());
    w.linear_momentum(toWire(k.momentum().linear()));
    w.angular_momentum(toWire(k.momentum().angular()));
    w.linear_momentum_rate(toWire(k.momentum_rate().linear()));
    w.angular_momentum_rate(toWire(k.momentum_rate().angular()));
    for (const auto& pose : k.end_effectors()) {
      w.end_effector_positions().push_back(toWire(pose.position()));
      w.end_effector_orientations().push_back(toWire(pose.orientation()));
    }
    w.actuator_inputs(toVector(k.actuator_inputs()));
    r.knots().push_back(std::move(w));
  }
  const auto& s = p.statistics();
  auto& ws = r.statistics();
  ws.ipopt_status(s.ipopt_status());
  ws.iterations(s.iterations());
  ws.wall_time(s.wall_time());
  ws.cpu_time(s.cpu_time());
  ws.objective(s.objective());
  ws.constraint_violation(s.constraint_violation());
  ws.function_evaluation_time(s.function_evaluation_time());
  ws.solver_time(s.solver_time());
  ws.warm_started(s.warm_started());
  ws.dynamic_consistency(s.dynamic_consistency());
  ws.queue_time(s.queue_time());
  ws.linear_solver_time(s.linear_solver_time());
  ws.reference_dynamic_consistency(s.reference_dynamic_consistency());
  ws.hessian_evaluation_time(s.hessian_evaluation_time());
  const auto& g = p.goal_errors();
  auto& wg = r.goal_errors();
  for (const auto& e : g.end_effectors()) {
    wg.end_effector_names().push_back(e.name());
    wg.position_errors().push_back(e.position_error());
    wg.orientation_errors().push_back(e.orientation_error());
  }
  wg.base_position_error(g.base_position_error());
  wg.final_com_offset(g.final_com_offset());
  wg.final_momentum_norm(g.final_momentum_norm());
  wg.final_momentum_rate_norm(g.final_momentum_rate_norm());
  wg.ball_travel(g.ball_travel());
  wg.final_max_velocity(g.final_max_velocity());
  r.actuator_check().max_ratio(p.actuator_check().max_ratio());
  r.actuator_check().worst_input(p.actuator_check().worst_input());
  r.actuator_check().worst_knot(p.actuator_check().worst_knot());
  r.collision_check().min_distance(p.collision_check().min_distance());
  r.collision_check().closest_pair(p.collision_check().closest_pair());
  r.collision_check().closest_time(p.collision_check().closest_time());
  return r;
}

plan::Plan fromWire(const wire::PlanResult_& r) {
  plan::Plan p;
  p.set_task_name(r.task_name());
  for (const auto& w : r.warnings()) p.add_warnings(w);
  p.set_request_id(r.request_id());
  p.set_start_time(r.start_time());
  p.set_daemon_id(r.daemon_id());
  for (const auto& n : r.joint_names()) p.add_joint_names(n);
  for (const auto& n : r.end_effector_names()) p.add_end_effector_names(n);
  p.set_dt(r.dt());
  for (const auto& w : r.knots()) {
    auto* k = p.add_knots();
    k->set_t(w.t());
    fill(w.q(), k->mutable_q());
    fill(w.qd(), k->mutable_qd());
    fill(w.qdd(), k->mutable_qdd());
    fill(w.qdd_mid(), k->mutable_qdd_mid());
    fromWire(w.com(), k->mutable_com());
    fromWire(w.com_velocity(), k->mutable_com_velocity());
    fromWire(w.com_acceleration(), k->mutable_com_acceleration());
    fromWire(w.contact_force(), k->mutable_contact_force());
    k->set_contact_torque_z(w.contact_torque_z());
    fromWire(w.linear_momentum(), k->mutable_momentum()->mutable_linear());
    fromWire(w.angular_momentum(), k->mutable_momentum()->mutable_angular());
    fromWire(w.linear_momentum_rate(), k->mutable_momentum_rate()->mutable_linear());
    fromWire(w.angular_momentum_rate(), k->mutable_momentum_rate()->mutable_angular());
    for (size_t e = 0; e < w.end_effector_positions().size() && e < w.end_effector_orientations().size(); ++e) {
      auto* pose = k->add_end_effectors();
      fromWire(w.end_effector_positions()[e], pose->mutable_position());
      fromWire(w.end_effector_orientations()[e], pose->mutable_orientation());
    }
    fill(w.actuator_inputs(), k->mutable_actuator_inputs());
  }
  auto* s = p.mutable_statistics();
  const int status = r.status();
  s->set_status(plan::Status_IsValid(status) ? static_cast<plan::Status>(status) : plan::STATUS_UNSPECIFIED);
  s->set_message(r.message());
  const auto& ws = r.statistics();
  s->set_ipopt_status(ws.ipopt_status());
  s->set_iterations(ws.iterations());
  s->set_wall_time(ws.wall_time());
  s->set_cpu_time(ws.cpu_time());
  s->set_objective(ws.objective());
  s->set_constraint_violation(ws.constraint_violation());
  s->set_function_evaluation_time(ws.function_evaluation_time());
  s->set_solver_time(ws.solver_time());
  s->set_warm_started(ws.warm_started());
  s->set_dynamic_consistency(ws.dynamic_consistency());
  s->set_queue_time(ws.queue_time());
  s->set_linear_solver_time(ws.linear_solver_time());
  s->set_reference_dynamic_consistency(ws.reference_dynamic_consistency());
  s->set_hessian_evaluation_time(ws.hessian_evaluation_time());
  const auto& wg = r.goal_errors();
  auto* g = p.mutable_goal_errors();
  for (size_t e = 0; e < wg.end_effector_names().size(); ++e) {
    auto* out = g->add_end_effectors();
    out->set_name(wg.end_effector_names()[e]);
    if (e < wg.position_errors().size()) out->set_position_error(wg.position_errors()[e]);
    if (e < wg.orientation_errors().size()) out->set_orientation_error(wg.orientation_errors()[e]);
  }
  g->set_base_position_error(wg.base_position_error());
  g->set_final_com_offset(wg.final_com_offset());
  g->set_final_momentum_norm(wg.final_momentum_norm());
  g->set_final_momentum_rate_norm(wg.final_momentum_rate_norm());
  g->set_ball_travel(wg.ball_travel());
  g->set_final_max_velocity(wg.final_max_velocity());
  p.mutable_actuator_check()->set_max_ratio(r.actuator_check().max_ratio());
  p.mutable_actuator_check()->set_worst_input(r.actuator_check().worst_input());
  p.mutable_actuator_check()->set_worst_knot(r.actuator_check().worst_knot());
  p.mutable_collision_check()->set_min_distance(r.collision_check().min_distance());
  p.mutable_collision_check()->set_closest_pair(r.collision_check().closest_pair());
  p.mutable_collision_check()->set_closest_time(r.collision_check().closest_time());
  return p;
}

}  // namespace momentum::transport
