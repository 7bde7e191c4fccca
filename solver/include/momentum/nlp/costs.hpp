#pragma once
// The cost of paper eq. (8) as weighted residuals (Crocoddyl's residual + quadratic activation):
// cost = Σ_k Σ_terms Σ_i w_i r_i(x_k)², each residual depending on a few variables of one knot.
// Gradients are exact; the Gauss-Newton Hessian 2 Jᵀ W J is exact for the terms that are linear in
// the variables and leaves out the curvature of the end-effector kinematics.
#include <vector>

#include "momentum/model/model.hpp"
#include "momentum/nlp/knot_evaluator.hpp"
#include "momentum/nlp/problem.hpp"

namespace momentum {

enum class ResidualKind {
  kEndEffectorPosition,     // p_EE(q) − p_goal
  kEndEffectorOrientation,  // 2 vec(Q_goal⁻¹ ⊗ Q_EE(q)), sign taken for the shorter rotation
  kBasePosition,            // (p_x, p_y) − p_S^d
  kMomentumRate,            // ḣ
  kComOverContact,          // (r_x − p_x, r_y − p_y)
  kJointAcceleration,       // q̈
};

struct Residual {
  ResidualKind kind;
  int objective = -1;      // index into PlanningProblem::end_effectors for end-effector terms
  std::vector<int> index;  // variables within the knot (offsets from VariableLayout::knot(k))
  VectorX weight;          // diagonal of Q
  // Per knot workspace, sized at construction.
  VectorX value;
  MatrixX jacobian;  // dim × index.size()
};

class TrajectoryCost {
 public:
  TrajectoryCost(const Model& model, const VariableLayout& layout, const PlanningProblem& problem);

  double value(const double* x, const KnotEvaluator& eval);
  void gradient(const double* x, const KnotEvaluator& eval, double* grad);
  // Adds 2 Jᵀ W J of every term of knot k, scaled, through add(local_i, local_j, value) for i >= j.
  // With include_kinematic = false the end-effector terms are left out (their second derivatives
  // come from the kinematic Hessian instead).
  // `workspace` is a copy of residuals() owned by the calling thread.
  template <class Add>
  void addGaussNewton(const double* x, const KnotEvaluator& eval, int k, double scale, bool include_kinematic,
                      std::vector<Residual>& workspace, Add&& add) const {
    evaluateKnot(x, eval, k, workspace);
    for (const Residual& r : workspace) {
      if (!include_kinematic && isKinematic(r.kind)) continue;
      const double knot_scale = scale * knotWeight(r.kind, k);
      const int n = static_cast<int>(r.index.size());
      // Terms with an identity Jacobian have a diagonal Hessian (and the pattern holds no more).
      const bool diagonal = r.kind == ResidualKind::kBasePosition || r.kind == ResidualKind::kMomentumRate ||
                            r.kind == ResidualKind::kJointAcceleration;
      for (int a = 0; a < n; ++a) {
        for (int b = diagonal ? a : 0; b <= a; ++b) {
          double v = 0.0;
          for (int i = 0; i < r.value.size(); ++i) v += r.weight[i] * r.jacobian(i, a) * r.jacobian(i, b);
          const int ia = r.index[static_cast<size_t>(a)], ib = r.index[static_cast<size_t>(b)];
          add(std::max(ia, ib), std::min(ia, ib), 2.0 * knot_scale * v);
        }
      }
    }
  }
  const std::vector<Residual>& residuals() const { return residuals_; }
  // Gradient with respect to q of the end-effector terms at one knot's kinematics, added to grad_q.
  // `workspace` is a copy of residuals() owned by the calling thread.
  void addKinematicGradient(const KnotKinematics& kk, int k, double scale, double* grad_q,
                            std::vector<Residual>& workspace) const;
  // Goal terms (end-effector pose, ball position) count terminal_weight times at the last knot.
  double knotWeight(ResidualKind kind, int k) const {
    const bool goal = kind == ResidualKind::kEndEffectorPosition || kind == ResidualKind::kEndEffectorOrientation ||
                      kind == ResidualKind::kBasePosition;
    return goal && k == layout_.knots() - 1 ? problem_.terminal_weight : 1.0;
  }
  static bool isKinematic(ResidualKind kind) {
    return kind == ResidualKind::kEndEffectorPosition || kind == ResidualKind::kEndEffectorOrientation;
  }
  void setProblem(const PlanningProblem& problem);

 private:
  void evaluateKnot(const double* x, const KnotEvaluator& eval, int k, std::vector<Residual>& out) const;
  void evaluateKinematic(Residual& r, const KnotKinematics& kk) const;

  const Model& model_;
  const VariableLayout& layout_;
  PlanningProblem problem_;
  std::vector<Residual> residuals_;
};

}  // namespace momentum
