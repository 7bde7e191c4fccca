#include "momentum/nlp/lagrangian_hessian.hpp"

#include <algorithm>
#include <cmath>

#include "momentum/algorithms/weighted_inverse_dynamics.hpp"
#include "momentum/nlp/cost_terms.hpp"

namespace momentum {

namespace {

// A row swept row by row (the self-collision distances) whose multiplier is below this adds no
// curvature: an inequality away from its bound has a multiplier of about μ / slack (1e-7 to 1e-10
// in a warm re-plan, where active ones are 1e-4 to 1e-2), which tends to zero at the solution, so
// leaving its curvature out changes the Hessian by less than the iterates' own error and saves
// the row's distances along every direction (a third of the Hessian's time in base_goal).
constexpr double kNegligibleMultiplier = 1e-6;

bool negligible(double lambda) { return std::abs(lambda) < kNegligibleMultiplier; }

}  // namespace

LagrangianHessian::Workspace::Workspace(const Model& model)
    : kinematics(model),
      q(VectorX::Zero(model.nq())),
      plus(static_cast<size_t>(3 * model.nq()), 0.0),
      at_x(static_cast<size_t>(3 * model.nq()), 0.0),
      hessian(MatrixX::Zero(3 * model.nq(), model.nq())),
      dynamics(model),
      torque_weights(VectorX::Zero(model.nq())),
      dynamics_plus(static_cast<size_t>(3 * model.nq()), 0.0),
      dynamics_at_x(static_cast<size_t>(3 * model.nq()), 0.0),
      dynamics_hessian(MatrixX::Zero(3 * model.nq(), model.nq())),
      velocity_hessian(MatrixX::Zero(model.nq(), model.nq())),
      midpoint(model),
      midpoint_plus(static_cast<size_t>(3 * model.nq()), 0.0),
      midpoint_at_x(static_cast<size_t>(3 * model.nq()), 0.0),
      midpoint_hessian(MatrixX::Zero(3 * model.nq(), model.nq())),
      midpoint_position(MatrixX::Zero(model.nq(), model.nq())),
      midpoint_velocity(MatrixX::Zero(model.nq(), model.nq())),
      midpoint_local(MatrixX::Zero(MidpointWeights::kInputs * model.nq(), MidpointWeights::kInputs * model.nq())) {}

LagrangianHessian::LagrangianHessian(const Model& model, const VariableLayout& layout, const ConstraintSet& constraints,
                                     KnotEvaluator& eval)
    : model_(model), layout_(layout), constraints_(constraints), eval_(eval) {
  for (const auto& term : constraints.terms()) {
    if (term->kinematic() && term->sweptRowByRow()) {
      row_by_row_rows_ += term->rows();
      row_by_row_max_ = std::max(row_by_row_max_, term->rows());
    }
  }
  if (layout.quarticIntervals() && std::any_of(constraints.terms().begin(), constraints.terms().end(),
                                               [](const auto& t) { return t->atMidpoint(); })) {
    midpoint_entries_ = midpointLocal() * (midpointLocal() + 1) / 2;
  }
  Workspace prototype(model);
  prototype.row_gradients = MatrixX::Zero(3 * model.nq(), row_by_row_rows_);
  prototype.row_lambda.assign(static_cast<size_t>(row_by_row_max_), 0.0);
  prototype.baseline.assign(static_cast<size_t>(3 * model.nq()), 0.0);
  work_.assign(2, prototype);
  const int n = layout.perKnot();
  slot_.assign(static_cast<size_t>(n * n), -1);
  // The kinematic curvature: (q, q) and (q̇, q), where the kinematic gradients live, and for rows
  // through the momentum rate (q̈, q) and (q̇, q̇).
  const int q = layout.q(0), qd = layout.qd(0), qdd = layout.qdd(0);
  for (int i = 0; i < layout.nq(); ++i) {
    for (int j = 0; j <= i; ++j) add(q + i, q + j);
    for (int j = 0; j < layout.nq(); ++j) add(qd + i, q + j);
  }
  // The joint-jerk cost's entries within a knot (JointJerkCost; those across knots follow the blocks).
  for (int i = 0; i < layout.nq(); ++i) {
    add(qdd + i, qdd + i);
    if (!layout.quarticIntervals()) continue;
    add(qd + i, qd + i);
    add(qdd + i, qd + i);
  }
  if (constraints.throughAcceleration()) {
    for (int i = 0; i < layout.nq(); ++i) {
      for (int j = 0; j < layout.nq(); ++j) add(qdd + i, q + j);
      for (int j = 0; j <= i; ++j) add(qd + i, qd + j);
    }
  }
  // Every cost term's Gauss-Newton entries, and the constraint terms' own curvature, collected
  // from the terms at knot 0 (the same entries at every knot).
  CostSum every(layout);
  every.setTerms(makeEveryCostTerm(model, layout), 1.0, 1.0);
  CostSum::Data data = every.createData();
  const std::vector<double> x(static_cast<size_t>(layout.size()), 0.0);
  const std::vector<double> lambda(static_cast<size_t>(constraints.rows().knotRows()), 1.0);
  every.addGaussNewton(x.data(), eval, 0, 1.0, true, data, [&](int i, int j, double) { add(i, j); });
  const TermContext c{model, layout, x.data(), eval};
  for (const auto& term : constraints.terms()) {
    if (term->perInterval()) continue;  // linear: no curvature
    term->addHessian(c, 0, lambda.data() + term->block().offset, [&](int i, int j, double) { add(i, j); });
  }
}

void LagrangianHessian::add(int i, int j) {
  if (i < j) std::swap(i, j);
  int& s = slot_[static_cast<size_t>(i * layout_.perKnot() + j)];
  if (s < 0) {
    s = per_knot_++;
    rows_.push_back(i);
    cols_.push_back(j);
  }
}

void LagrangianHessian::structure(int* rows, int* cols) const {
  for (int k = 0; k < layout_.knots(); ++k) {
    const int base = layout_.knot(k);
    for (int s = 0; s < per_knot_; ++s) {
      rows[k * per_knot_ + s] = base + rows_[static_cast<size_t>(s)];
      cols[k * per_knot_ + s] = base + cols_[static_cast<size_t>(s)];
    }
  }
  const int first = per_knot_ * layout_.knots();
  const int steps = (layout_.knots() - 1) * layout_.nq();
  for (int g = 0; g < couplingGroups(); ++g) {
    for (int k = 1; k < layout_.knots(); ++k) {
      for (int j = 0; j < layout_.nq(); ++j) {
        const int e = first + g * steps + (k - 1) * layout_.nq() + j;
        rows[e] = couplingInput(kCouplings[g].row, k) + j;
        cols[e] = couplingInput(kCouplings[g].col, k) + j;
      }
    }
  }
  int e = first + couplings();
  for (int k = 1; k < layout_.knots() && midpoint_entries_ > 0; ++k) {
    for (int r = 0; r < midpointLocal(); ++r) {
      for (int c = 0; c <= r; ++c, ++e) {
        rows[e] = std::max(midpointGlobal(k, r), midpointGlobal(k, c));
        cols[e] = std::min(midpointGlobal(k, r), midpointGlobal(k, c));
      }
    }
  }
}

int LagrangianHessian::midpointGlobal(int k, int local) const {
  const int nq = layout_.nq(), j = local % nq;
  switch (local / nq) {
    case 0:
      return layout_.q(k - 1) + j;
    case 1:
      return layout_.qd(k - 1) + j;
    case 2:
      return layout_.qdd(k - 1) + j;
    case 3:
      return layout_.qd(k) + j;
    default:
      return layout_.qdd(k) + j;
  }
}

void LagrangianHessian::midpointBlock(int k, Workspace& work, double* out) const {
  // The midpoint rows' λ-weighted gradient over the midpoint's (q, q̇, q̈), differenced forward along
  // q (as the knots' kinematic rows are), the (q̇, q̇) block from the (q̈, q) one, then mapped onto
  // (q0, q̇0, q̈0, q̇1, q̈1) through the midpoint's weights (knot_evaluator.hpp): z = T x, T^T H T.
  const int nq = layout_.nq();
  constexpr double kStep = 1e-7;
  const MidpointKinematics& at_x = eval_.midpoint(k);
  auto gradient = [&](const MidpointKinematics& m, double* grad) {
    std::fill(grad, grad + 3 * nq, 0.0);
    for (const auto& term : constraints_.terms()) {
      if (term->atMidpoint()) term->midpointGradient(m, lambda_ + constraints_.rows().row(term->block(), k), grad);
    }
  };
  gradient(at_x, work.midpoint_at_x.data());
  MidpointKinematics& m = work.midpoint;
  m.qd = at_x.qd;
  m.qdd = at_x.qdd;
  for (int j = 0; j < nq; ++j) {
    m.q = at_x.q;
    m.q[j] += kStep;
    computeCentroidal(model_, m.data, m.q, m.qd);  // the rate needs no d(A q̇)/dq
    computeMomentumRate(model_, m.data, m.q, m.qd, m.qdd, m.momentum_rate);
    gradient(m, work.midpoint_plus.data());
    for (int i = 0; i < 3 * nq; ++i) {
      const auto iu = static_cast<size_t>(i);
      work.midpoint_hessian(i, j) = (work.midpoint_plus[iu] - work.midpoint_at_x[iu]) / kStep;
    }
  }
  const MatrixX& h = work.midpoint_hessian;
  work.midpoint_velocity.setZero();
  for (const auto& term : constraints_.terms()) {
    if (!term->atMidpoint()) continue;
    term->midpointVelocityHessian(at_x, lambda_ + constraints_.rows().row(term->block(), k), h.bottomRows(nq),
                                  work.midpoint_velocity);
  }
  const MidpointWeights w(eval_.intervalLength());
  const auto& t = w.t;  // ∂z/∂X, z = (q_m, q̇_m, q̈_m), X = (q0, q̇0, q̈0, q̇1, q̈1)
  work.midpoint_position = h.topRows(nq);
  work.midpoint_position += h.topRows(nq).transpose();
  work.midpoint_position *= 0.5;
  const MatrixX& position = work.midpoint_position;
  const auto velocity_position = h.middleRows(nq, nq), acceleration_position = h.bottomRows(nq);
  const MatrixX& velocity = work.midpoint_velocity;
  // The lower blocks (a ≥ b) of Tᵀ H_m T, H_m's (z, zw) blocks weighted by t[z][a] t[zw][b]; the
  // (q̈, q̇) and (q̈, q̈) blocks are zero (the rows are linear in q̈).
  MatrixX& local = work.midpoint_local;
  for (int a = 0; a < MidpointWeights::kInputs; ++a) {
    for (int b = 0; b <= a; ++b) {
      auto block = local.block(a * nq, b * nq, nq, nq);
      block.noalias() = (t[0][a] * t[0][b]) * position + (t[1][a] * t[1][b]) * velocity;
      block.noalias() += (t[1][a] * t[0][b]) * velocity_position + (t[0][a] * t[1][b]) * velocity_position.transpose();
      block.noalias() +=
          (t[2][a] * t[0][b]) * acceleration_position + (t[0][a] * t[2][b]) * acceleration_position.transpose();
    }
  }
  int e = 0;
  for (int r = 0; r < midpointLocal(); ++r) {
    for (int c = 0; c <= r; ++c) out[e++] = local(r, c);
  }
}

int LagrangianHessian::couplingInput(int input, int k) const {
  switch (input) {
    case JointJerkCost::kQd0:
      return layout_.qd(k - 1);
    case JointJerkCost::kQdd0:
      return layout_.qdd(k - 1);
    case JointJerkCost::kQd1:
      return layout_.qd(k);
    default:
      return layout_.qdd(k);
  }
}

void LagrangianHessian::addJerk(const JointJerkCost& jerk, double sigma, double* values) const {
  double* coupling = values + per_knot_ * layout_.knots();
  const int steps = (layout_.knots() - 1) * layout_.nq();
  for (int g = 0; g < couplingGroups(); ++g) {
    const double v = jerk.active() ? sigma * jerk.hessian(kCouplings[g].row, kCouplings[g].col) : 0.0;
    std::fill(coupling + g * steps, coupling + (g + 1) * steps, v);
  }
  if (!jerk.active()) return;
  // Within each knot: its q̈ (and with quartic intervals q̇) as the end of interval k and the start
  // of interval k + 1 (one of them at the horizon's ends).
  const int qd = layout_.qd(0) - layout_.knot(0), qdd = layout_.qdd(0) - layout_.knot(0);
  const bool velocities = jerk.throughVelocities();
  using J = JointJerkCost;
  for (int k = 0; k < layout_.knots(); ++k) {
    const bool ends = k > 0, starts = k + 1 < layout_.knots();
    auto both = [&](int end_a, int end_b, int start_a, int start_b) {
      return sigma * ((ends ? jerk.hessian(end_a, end_b) : 0.0) + (starts ? jerk.hessian(start_a, start_b) : 0.0));
    };
    const double aa = both(J::kQdd1, J::kQdd1, J::kQdd0, J::kQdd0);
    const double vv = velocities ? both(J::kQd1, J::kQd1, J::kQd0, J::kQd0) : 0.0;
    const double av = velocities ? both(J::kQdd1, J::kQd1, J::kQdd0, J::kQd0) : 0.0;
    double* block = values + k * per_knot_;
    for (int j = 0; j < layout_.nq(); ++j) {
      block[slot(qdd + j, qdd + j)] += aa;
      if (!velocities) continue;
      block[slot(qd + j, qd + j)] += vv;
      block[slot(qdd + j, qd + j)] += av;
    }
  }
}

void LagrangianHessian::setCost(const CostSum& cost, bool predictor) {
  for (auto& work : work_) (predictor ? work.predictor : work.cost) = cost.createData();
}

bool LagrangianHessian::values(const double* x, double sigma, const double* lambda, const CostSum& cost, bool predictor,
                               HessianMode mode, double* values) {
  x_ = x;
  lambda_ = lambda;
  sigma_ = sigma;
  cost_ = &cost;
  predictor_ = predictor;
  mode_ = mode;
  values_ = values;
  for (auto& work : work_) work.outside = 0;
  if (midpoint_entries_ > 0) {
    double* midpoints = values + per_knot_ * layout_.knots() + couplings();
    std::fill(midpoints, midpoints + (layout_.knots() - 1) * midpoint_entries_, 0.0);
  }
  eval_.parallelFor([](void* self, int begin, int end,
                       int thread) { static_cast<LagrangianHessian*>(self)->blocks(begin, end, thread); },
                    this);
  addJerk(cost.jerk(), sigma, values);
  return work_[0].outside == 0 && work_[1].outside == 0;
}

void LagrangianHessian::blocks(int begin, int end, int thread) {
  const bool exact = mode_ == HessianMode::kExact;
  Workspace& work = work_[static_cast<size_t>(thread)];
  for (int k = begin; k < end; ++k) {
    double* block = values_ + k * per_knot_;
    std::fill(block, block + per_knot_, 0.0);
    const int base = layout_.knot(k);
    auto add_local = [&](int i, int j, double v) {
      const int s = i >= 0 && j >= 0 && i < layout_.perKnot() && j < layout_.perKnot() ? slot(i, j) : -1;
      if (s < 0) {
        ++work.outside;
        return;
      }
      block[s] += v;
    };
    cost_->addGaussNewton(x_, eval_, k, sigma_, !exact, costData(work), add_local);
    if (lambda_ == nullptr) continue;
    if (exact) addKinematicHessian(k, work, block);
    if (exact && k > 0 && midpoint_entries_ > 0) {
      midpointBlock(k, work, values_ + per_knot_ * layout_.knots() + couplings() + (k - 1) * midpoint_entries_);
    }
    const TermContext c{model_, layout_, x_, eval_};
    for (const auto& term : constraints_.terms()) {
      if (term->perInterval()) continue;
      term->addHessian(c, k, lambda_ + constraints_.rows().row(term->block(), k),
                       [&](int i, int j, double v) { add_local(std::max(i, j) - base, std::min(i, j) - base, v); });
    }
  }
}

void LagrangianHessian::kinematicGradient(int k, const KnotKinematics& kk, Workspace& work, double* grad) const {
  // ∇ over (q, q̇, q̈) of the kinematic constraint rows' λᵀ g and of σ · the kinematic cost terms;
  // the rows through the inverse dynamics are dynamicsGradient's.
  std::fill(grad, grad + 3 * layout_.nq(), 0.0);
  for (const auto& term : constraints_.terms()) {
    if (term->kinematic() && !term->throughInverseDynamics() && !term->sweptRowByRow()) {
      term->addKinematicGradient(kk, lambda_ + constraints_.rows().row(term->block(), k), grad);
    }
  }
  cost_->addKinematicGradient(x_, kk, k, sigma_, costData(work), grad);
}

void LagrangianHessian::rowGradientsAtX(int k, const KnotKinematics& kk, Workspace& work) const {
  work.row_gradients.setZero();
  int column = 0;
  for (const auto& term : constraints_.terms()) {
    if (!term->kinematic() || !term->sweptRowByRow()) continue;
    const double* lambda = lambda_ + constraints_.rows().row(term->block(), k);
    for (int r = 0; r < term->rows(); ++r, ++column) {
      if (negligible(lambda[r])) continue;
      std::fill(work.row_lambda.begin(), work.row_lambda.end(), 0.0);
      work.row_lambda[static_cast<size_t>(r)] = lambda[r];
      term->addKinematicGradient(kk, work.row_lambda.data(), work.row_gradients.col(column).data());
    }
  }
}

void LagrangianHessian::addMovingRowGradients(int k, int direction, const KnotKinematics& kk, Workspace& work,
                                              double* grad) const {
  int column = 0;
  for (const auto& term : constraints_.terms()) {
    if (!term->kinematic() || !term->sweptRowByRow()) continue;
    const double* lambda = lambda_ + constraints_.rows().row(term->block(), k);
    bool any = false;
    for (int r = 0; r < term->rows(); ++r, ++column) {
      const bool moves = !negligible(lambda[r]) && term->rowMovesWith(r, direction);
      work.row_lambda[static_cast<size_t>(r)] = moves ? lambda[r] : 0.0;
      if (!moves) continue;
      any = true;
      const auto g = work.row_gradients.col(column);
      for (int i = 0; i < g.size(); ++i) work.baseline[static_cast<size_t>(i)] += g[i];
    }
    if (any) term->addKinematicGradient(kk, work.row_lambda.data(), grad);
  }
}

void LagrangianHessian::dynamicsGradient(int k, const Eigen::Ref<const VectorX>& q, const Data& kinematics,
                                         Workspace& work, double* grad) const {
  // ∇ over (q, q̇, q̈) of λᵀ g of the rows through the inverse dynamics, Σ_c w_c(q) τ_c: the
  // weighted inverse dynamics' gradient (w held) and the weights' own.
  const int nq = layout_.nq();
  work.torque_weights.setZero();
  for (const auto& term : constraints_.terms()) {
    if (term->throughInverseDynamics()) {
      term->addInverseDynamicsWeights(q, lambda_ + constraints_.rows().row(term->block(), k),
                                      work.torque_weights.data());
    }
  }
  const Eigen::Map<const VectorX> qd(x_ + layout_.qd(k), nq), qdd(x_ + layout_.qdd(k), nq);
  computeWeightedInverseDynamicsGradient(model_, kinematics, qd, qdd, work.torque_weights, work.dynamics);
  Eigen::Map<VectorX>(grad, nq) = work.dynamics.dq;
  Eigen::Map<VectorX>(grad + nq, nq) = work.dynamics.dqd;
  Eigen::Map<VectorX>(grad + 2 * nq, nq) = work.dynamics.dqdd;
  for (const auto& term : constraints_.terms()) {
    if (term->throughInverseDynamics()) {
      term->addInverseDynamicsWeightGradient(q, work.dynamics.tau, lambda_ + constraints_.rows().row(term->block(), k),
                                             grad);
    }
  }
}

void LagrangianHessian::addKinematicHessian(int k, Workspace& work, double* block) const {
  // Forward differences along each q_j of the analytic gradient, from the knot's kinematics at x
  // (already evaluated): half the kinematics evaluations of central differences, the same
  // iteration counts on the paper's experiments. The gradient is linear in q̇ except through the
  // momentum rate and the inverse dynamics, so one sweep over q gives the q-q, q̇-q and q̈-q blocks.
  // The kinematic rows' q̇-q̇ block follows from their q̈-q block B: with B_ij = λᵀ ∂A_i/∂q_j,
  // λᵀ Ȧ q̇ = q̇ᵀ B q̇ and λᵀ A q̈ has q̈-q block B. The inverse dynamics' comes analytically
  // (computeWeightedInverseDynamicsVelocityHessian): its weights may turn with q, which that rule
  // would take for curvature in q̇.
  const int nq = layout_.nq();
  constexpr double kStep = 1e-7;  // about √ε for joint angles of order one
  const Eigen::Map<const VectorX> qd(x_ + layout_.qd(k), nq);
  const Eigen::Map<const VectorX> qdd(x_ + layout_.qdd(k), nq);
  const bool rate = constraints_.throughAcceleration();
  const bool dynamics = constraints_.throughInverseDynamics();
  work.q = Eigen::Map<const VectorX>(x_ + layout_.q(k), nq);
  const KnotKinematics& at_x = eval_.knot(k);
  kinematicGradient(k, at_x, work, work.at_x.data());
  if (row_by_row_rows_ > 0) rowGradientsAtX(k, at_x, work);
  if (dynamics) {
    dynamicsGradient(k, work.q, at_x.data, work, work.dynamics_at_x.data());
    computeWeightedInverseDynamicsVelocityHessian(model_, at_x.data, work.dynamics, work.velocity_hessian);
  }
  const int rows = rate ? 3 * nq : 2 * nq;
  for (int j = 0; j < nq; ++j) {
    const double q0 = work.q[j];
    work.q[j] = q0 + kStep;
    if (rate) {
      evaluateKnotKinematics(model_, work.q, qd, qdd, work.kinematics);
    } else {
      evaluateKnotKinematics(model_, work.q, qd, work.kinematics);
    }
    kinematicGradient(k, work.kinematics, work, work.plus.data());
    work.baseline = work.at_x;
    if (row_by_row_rows_ > 0) addMovingRowGradients(k, j, work.kinematics, work, work.plus.data());
    if (dynamics) dynamicsGradient(k, work.q, work.kinematics.data, work, work.dynamics_plus.data());
    work.q[j] = q0;
    for (int i = 0; i < rows; ++i) {
      const auto iu = static_cast<size_t>(i);
      work.hessian(i, j) = (work.plus[iu] - work.baseline[iu]) / kStep;
      if (dynamics) work.dynamics_hessian(i, j) = (work.dynamics_plus[iu] - work.dynamics_at_x[iu]) / kStep;
    }
  }
  if (!dynamics) work.dynamics_hessian.setZero();
  const MatrixX& kin = work.hessian;
  const MatrixX& dyn = work.dynamics_hessian;
  const int q = layout_.q(0), qdot = layout_.qd(0), qddot = layout_.qdd(0);
  for (int i = 0; i < nq; ++i) {
    for (int j = 0; j <= i; ++j) {
      block[slot(q + i, q + j)] += 0.5 * (kin(i, j) + kin(j, i) + dyn(i, j) + dyn(j, i));
    }
    for (int j = 0; j < nq; ++j) block[slot(qdot + i, q + j)] += kin(nq + i, j) + dyn(nq + i, j);
  }
  if (!rate) return;
  for (int i = 0; i < nq; ++i) {
    for (int j = 0; j < nq; ++j) block[slot(qddot + i, q + j)] += kin(2 * nq + i, j) + dyn(2 * nq + i, j);
    for (int j = 0; j <= i; ++j) {
      double v = kin(2 * nq + i, j) + kin(2 * nq + j, i);
      if (dynamics) v += work.velocity_hessian(i, j);
      block[slot(qdot + i, qdot + j)] += v;
    }
  }
}

}  // namespace momentum
