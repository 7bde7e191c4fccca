#pragma once
// The Hessian of the Lagrangian σ f + λᵀ g: a block per knot (every row that couples two knots is
// linear), then the joint-jerk cost's entries between each knot's q̈ and its predecessor's (zero
// when the task has no jerk cost; the sparsity is the same either way). Its sparsity is collected from the terms: every
// entry any cost term (with every term a task can have) and constraint term can write, plus the (q, q) and (q̇, q)
// blocks the kinematic curvature fills. A write outside it is refused and counted, never put in another slot.
//
// Modes (problem.hpp): kExact differences the analytic gradient of the kinematic terms (costs and
// constraints through com(q), A(q) q̇ and the end-effector poses) along q, forward from the knot's
// kinematics at x, and adds the rest analytically; kGaussNewton leaves the kinematic curvature out.
#include <vector>

#include "momentum/algorithms/weighted_inverse_dynamics.hpp"
#include "momentum/nlp/constraint_set.hpp"
#include "momentum/nlp/cost_sum.hpp"

namespace momentum {

class LagrangianHessian {
 public:
  LagrangianHessian(const Model& model, const VariableLayout& layout, const ConstraintSet& constraints,
                    KnotEvaluator& eval);

  int nonZeros() const { return per_knot_ * layout_.knots() + couplings() + (layout_.knots() - 1) * midpoint_entries_; }
  // Entries in each knot's block (knot k's are [k · blockSize(), (k + 1) · blockSize())).
  int blockSize() const { return per_knot_; }
  void structure(int* rows, int* cols) const;
  // The per-thread data of `cost` (call when its terms change).
  void setCost(const CostSum& cost, bool predictor);
  // σ ∇²f + Σ λ_i ∇²g_i at x (the knots' kinematics already evaluated at x), with f = `cost` (the
  // problem's own, or the predictor's). lambda = nullptr: the cost alone. False if a term wrote an
  // entry outside the sparsity (the values are then incomplete).
  bool values(const double* x, double sigma, const double* lambda, const CostSum& cost, bool predictor,
              HessianMode mode, double* values);
  // Slot within a knot's block of local entry (i, j), i >= j, or -1 outside the sparsity.
  int slot(int i, int j) const { return slot_[static_cast<size_t>(i * layout_.perKnot() + j)]; }

 private:
  // The jerk cost's entries between neighbouring knots, after the knots' blocks, one group of nq
  // per interval each: q̈[k] with q̈[k−1], and with quartic intervals q̇[k] with q̇[k−1], q̇[k] with
  // q̈[k−1] and q̈[k] with q̇[k−1] as well (JointJerkCost's inputs, row of the later knot).
  struct Coupling {
    int row, col;
  };
  static constexpr Coupling kCouplings[4] = {{JointJerkCost::kQdd1, JointJerkCost::kQdd0},
                                             {JointJerkCost::kQd1, JointJerkCost::kQd0},
                                             {JointJerkCost::kQd1, JointJerkCost::kQdd0},
                                             {JointJerkCost::kQdd1, JointJerkCost::kQd0}};
  int couplingGroups() const { return layout_.quarticIntervals() ? 4 : 1; }
  int couplings() const { return (layout_.knots() - 1) * layout_.nq() * couplingGroups(); }
  int couplingInput(int input, int k) const;  // the variable offset of a JointJerkCost input in interval k
  void addJerk(const JointJerkCost& jerk, double sigma, double* values) const;
  // The rows at interval midpoints (ConstraintTerm::atMidpoint): per interval k a dense lower
  // triangle over the variables the midpoint is made of, (q, q̇, q̈) of knot k − 1 and (q̇, q̈) of
  // knot k (local order, MidpointWeights' inputs), after the couplings. Duplicates of the knots'
  // entries sum (Ipopt's rule).
  int midpointLocal() const { return MidpointWeights::kInputs * layout_.nq(); }
  int midpointGlobal(int k, int local) const;

  struct Workspace {
    explicit Workspace(const Model& model);
    KnotKinematics kinematics;
    VectorX q;
    std::vector<double> plus, at_x;  // the kinematic gradient over (q, q̇) at q + h e_j and at q
    MatrixX hessian;                 // 3 nq × nq: rows (q, q̇, q̈), columns q
    // The rows through the inverse dynamics: their weights on τ, gradients and differences, and
    // their (q̇, q̇) curvature.
    WeightedInverseDynamics dynamics;
    VectorX torque_weights;
    std::vector<double> dynamics_plus, dynamics_at_x;
    MatrixX dynamics_hessian;
    MatrixX velocity_hessian;
    // The rows swept one by one (ConstraintTerm::sweptRowByRow): each row's λ-weighted gradient at
    // x, the λ of the rows that move along the current q_j, and the baseline along it.
    MatrixX row_gradients;  // 3 nq × such rows
    std::vector<double> row_lambda;
    std::vector<double> baseline;
    // The midpoint rows' sweep: kinematics at q_m + h e_j, gradients, the (q, q̇, q̈) × q columns,
    // the (q̇, q̇) block and the curvature over the interval's variables.
    MidpointKinematics midpoint;
    std::vector<double> midpoint_plus, midpoint_at_x;
    MatrixX midpoint_hessian, midpoint_position, midpoint_velocity, midpoint_local;
    CostSum::Data cost, predictor;  // the two costs' term data
    int outside = 0;                // entries refused in this eval_h
  };
  void add(int i, int j);
  void blocks(int begin, int end, int thread);
  void kinematicGradient(int k, const KnotKinematics& kk, Workspace& work, double* grad) const;
  // The rows swept one by one: at x each row's gradient into work.row_gradients; along q_j
  // (direction >= 0) the gradient at `kk` of the rows that move along it, added to grad, and their
  // gradients at x added to work.baseline.
  void rowGradientsAtX(int k, const KnotKinematics& kk, Workspace& work) const;
  void addMovingRowGradients(int k, int direction, const KnotKinematics& kk, Workspace& work, double* grad) const;
  // `kinematics`: the knot's at q (its computeCentroidal state).
  void dynamicsGradient(int k, const Eigen::Ref<const VectorX>& q, const Data& kinematics, Workspace& work,
                        double* grad) const;
  void addKinematicHessian(int k, Workspace& work, double* block) const;
  void midpointBlock(int k, Workspace& work, double* out) const;
  CostSum::Data& costData(Workspace& work) const { return predictor_ ? work.predictor : work.cost; }

  const Model& model_;
  const VariableLayout& layout_;
  const ConstraintSet& constraints_;
  KnotEvaluator& eval_;
  std::vector<int> slot_;         // local (i, j), i >= j → slot within a knot's block, or −1
  std::vector<int> rows_, cols_;  // local, per slot
  int per_knot_ = 0;
  int midpoint_entries_ = 0;     // per interval
  int row_by_row_rows_ = 0;      // rows of the terms swept row by row, per knot
  int row_by_row_max_ = 0;       // the most rows of one such term
  std::vector<Workspace> work_;  // one per thread

  // The arguments of the values() call in progress, read by both threads.
  const double* x_ = nullptr;
  const double* lambda_ = nullptr;
  double sigma_ = 0.0;
  const CostSum* cost_ = nullptr;
  bool predictor_ = false;
  HessianMode mode_ = HessianMode::kExact;
  double* values_ = nullptr;
};

}  // namespace momentum
