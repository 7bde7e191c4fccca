#include "momentum/nlp/constraints.hpp"

#include <algorithm>
#include <vector>

namespace momentum {

TrajectoryConstraints::TrajectoryConstraints(const Model& model, const VariableLayout& layout)
    : model_(model), layout_(layout) {
  // Count the Jacobian's entries by walking it once on a zero iterate.
  const std::vector<double> zero(static_cast<size_t>(layout.size()), 0.0);
  struct Counter {
    int* n;
    void operator()(int, int, double) const { ++*n; }
  };
  KnotEvaluator eval(model, layout.knots(), 1);
  walkJacobian(zero.data(), eval, Counter{&non_zeros_});
}

void TrajectoryConstraints::bounds(double* lower, double* upper) const {
  for (int i = 0; i < size(); ++i) {
    lower[i] = 0.0;
    upper[i] = 0.0;
  }
  for (int k = 0; k < layout_.knots(); ++k) upper[knotRow(k) + 18] = 2e19;  // friction: ≥ 0
}

void TrajectoryConstraints::rowScaling(const TypicalMagnitudes& typical, double* scaling) const {
  std::fill(scaling, scaling + size(), 1.0);
  const int nq = layout_.nq();
  for (int k = 0; k < layout_.knots(); ++k) {
    double* s = scaling + knotRow(k);
    for (int i = 0; i < 3; ++i) {
      s[i] = 1.0 / typical.force;      // (9) N
      s[3 + i] = 1.0 / typical.force;  // (10) linear, N
      s[6 + i] = 1.0 / typical.force;  // (10) angular, N m: the force at lever arms of about 1 m
      s[9 + i] = 1.0 / typical.linear_momentum;
      s[12 + i] = 1.0 / typical.angular_momentum;
    }
    s[18] = 1.0 / (typical.force * typical.force);  // friction cone, N²
  }
  for (int k = 1; k < layout_.knots(); ++k) {
    double* s = scaling + knotRow(layout_.knots()) + (k - 1) * intervalRows();
    for (int i = 0; i < 3; ++i) {
      s[2 * nq + i] = 1.0 / typical.linear_momentum;  // (14)
      s[2 * nq + 3 + i] = 1.0 / typical.angular_momentum;
    }
  }
}

void TrajectoryConstraints::values(const double* x, const KnotEvaluator& eval, double* g) const {
  const int nq = layout_.nq();
  const double m = model_.total_mass;
  const Vector3 gravity(0, 0, -model_.gravity);
  for (int k = 0; k < layout_.knots(); ++k) {
    const KnotKinematics& kk = eval.knot(k);
    const Eigen::Map<const Vector3> r(x + layout_.com(k)), rd(x + layout_.comVelocity(k)),
        rdd(x + layout_.comAcceleration(k)), force(x + layout_.force(k));
    const double tz = x[layout_.torqueZ(k)];
    const Eigen::Map<const Vector6> h(x + layout_.momentum(k)), hd(x + layout_.momentumRate(k));
    const Vector3 d = Vector3(x[layout_.q(k) + kBallX], x[layout_.q(k) + kBallY], 0.0) - r;
    double* gk = g + knotRow(k);
    Eigen::Map<Vector3>{gk} = m * rdd - force - m * gravity;
    Eigen::Map<Vector3>(gk + 3) = hd.head<3>() - force - m * gravity;
    Eigen::Map<Vector3>(gk + 6) = hd.tail<3>() - d.cross(force) - Vector3(0, 0, tz);
    Eigen::Map<Vector3>(gk + 9) = h.head<3>() - m * rd;
    Eigen::Map<Vector3>(gk + 12) = h.tail<3>() - kk.data.momentum.tail<3>();
    Eigen::Map<Vector3>(gk + 15) = r - kk.data.com;
    gk[18] = mu_ * mu_ * force.z() * force.z() - force.x() * force.x() - force.y() * force.y();
  }
  for (int k = 1; k < layout_.knots(); ++k) {
    double* gk = g + knotRow(layout_.knots()) + (k - 1) * intervalRows();
    for (int j = 0; j < nq; ++j) {
      gk[j] = x[layout_.q(k) + j] - x[layout_.q(k - 1) + j] - dt_ * x[layout_.qd(k) + j];
      gk[nq + j] = x[layout_.qd(k) + j] - x[layout_.qd(k - 1) + j] - dt_ * x[layout_.qdd(k) + j];
    }
    for (int j = 0; j < 6; ++j) {
      gk[2 * nq + j] =
          x[layout_.momentum(k) + j] - x[layout_.momentum(k - 1) + j] - dt_ * x[layout_.momentumRate(k) + j];
    }
    for (int j = 0; j < 3; ++j) {
      gk[2 * nq + 6 + j] = x[layout_.com(k) + j] - x[layout_.com(k - 1) + j] -
                           0.5 * dt_ * (x[layout_.comVelocity(k) + j] + x[layout_.comVelocity(k - 1) + j]);
    }
  }
}

template <class Emit>
void TrajectoryConstraints::walkJacobian(const double* x, const KnotEvaluator& eval, Emit&& emit) const {
  const int nq = layout_.nq();
  const double m = model_.total_mass;
  for (int k = 0; k < layout_.knots(); ++k) {
    const int row = knotRow(k);
    const KnotKinematics& kk = eval.knot(k);
    const int q = layout_.q(k), qd = layout_.qd(k), r = layout_.com(k), rd = layout_.comVelocity(k),
              rdd = layout_.comAcceleration(k), f = layout_.force(k), tz = layout_.torqueZ(k), h = layout_.momentum(k),
              hd = layout_.momentumRate(k);
    const Vector3 force(x[f], x[f + 1], x[f + 2]);
    const Vector3 d = Vector3(x[q + kBallX], x[q + kBallY], 0.0) - Vector3(x[r], x[r + 1], x[r + 2]);
    const Matrix3 fx = skew(force), dx = skew(d);
    for (int i = 0; i < 3; ++i) {
      emit(row + i, rdd + i, m);  // (9)
      emit(row + i, f + i, -1.0);
      emit(row + 3 + i, hd + i, 1.0);  // (10) linear
      emit(row + 3 + i, f + i, -1.0);
      emit(row + 6 + i, hd + 3 + i, 1.0);  // (10) angular
      emit(row + 6 + i, q + kBallX, fx(i, 0));
      emit(row + 6 + i, q + kBallY, fx(i, 1));
      for (int j = 0; j < 3; ++j) emit(row + 6 + i, r + j, -fx(i, j));
      for (int j = 0; j < 3; ++j) emit(row + 6 + i, f + j, -dx(i, j));
      if (i == 2) emit(row + 6 + i, tz, -1.0);
      emit(row + 9 + i, h + i, 1.0);  // (11) linear
      emit(row + 9 + i, rd + i, -m);
      emit(row + 12 + i, h + 3 + i, 1.0);  // (11) angular
      for (int j = 0; j < nq; ++j) emit(row + 12 + i, q + j, -kk.data.momentum_dq(3 + i, j));
      for (int j = 0; j < nq; ++j) emit(row + 12 + i, qd + j, -kk.data.centroidal_matrix(3 + i, j));
      emit(row + 15 + i, r + i, 1.0);  // (17)
      for (int j = 0; j < nq; ++j) emit(row + 15 + i, q + j, -kk.data.com_jacobian(i, j));
    }
    emit(row + 18, f, -2.0 * force.x());
    emit(row + 18, f + 1, -2.0 * force.y());
    emit(row + 18, f + 2, 2.0 * mu_ * mu_ * force.z());
  }
  for (int k = 1; k < layout_.knots(); ++k) {
    const int row = knotRow(layout_.knots()) + (k - 1) * intervalRows();
    for (int j = 0; j < nq; ++j) {
      emit(row + j, layout_.q(k) + j, 1.0);
      emit(row + j, layout_.q(k - 1) + j, -1.0);
      emit(row + j, layout_.qd(k) + j, -dt_);
      emit(row + nq + j, layout_.qd(k) + j, 1.0);
      emit(row + nq + j, layout_.qd(k - 1) + j, -1.0);
      emit(row + nq + j, layout_.qdd(k) + j, -dt_);
    }
    for (int j = 0; j < 6; ++j) {
      emit(row + 2 * nq + j, layout_.momentum(k) + j, 1.0);
      emit(row + 2 * nq + j, layout_.momentum(k - 1) + j, -1.0);
      emit(row + 2 * nq + j, layout_.momentumRate(k) + j, -dt_);
    }
    for (int j = 0; j < 3; ++j) {
      emit(row + 2 * nq + 6 + j, layout_.com(k) + j, 1.0);
      emit(row + 2 * nq + 6 + j, layout_.com(k - 1) + j, -1.0);
      emit(row + 2 * nq + 6 + j, layout_.comVelocity(k) + j, -0.5 * dt_);
      emit(row + 2 * nq + 6 + j, layout_.comVelocity(k - 1) + j, -0.5 * dt_);
    }
  }
}

void TrajectoryConstraints::jacobianStructure(int* rows, int* cols) const {
  const std::vector<double> zero(static_cast<size_t>(layout_.size()), 0.0);
  KnotEvaluator eval(model_, layout_.knots(), 1);
  int n = 0;
  walkJacobian(zero.data(), eval, [&](int row, int col, double) {
    rows[n] = row;
    cols[n] = col;
    ++n;
  });
}

void TrajectoryConstraints::jacobianValues(const double* x, const KnotEvaluator& eval, double* values) const {
  int n = 0;
  walkJacobian(x, eval, [&](int, int, double v) { values[n++] = v; });
}

}  // namespace momentum
