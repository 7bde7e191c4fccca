#pragma once
// Builds the plan message from an NLP solution: every knot's variables, end-effector poses,
// goal errors, the actuator inputs from full inverse dynamics and the dynamic-consistency figure.
#include "momentum/model/data.hpp"
#include "momentum/model/model.hpp"
#include "momentum/nlp/problem.hpp"
#include "momentum/nlp/variable_layout.hpp"
#include "momentum/plan.pb.h"

namespace momentum {

void fillPlan(const Model& model, const PlanningProblem& problem, const VariableLayout& layout, const double* x,
              plan::Plan* out);

// Max over knots 1..N of |[dk_c/dt + ċ × l − (r − c) × m g]_xy| for the full model's angular
// momentum k_c about the contact point c, with the plan's backward differences (N m).
double dynamicConsistency(const Model& model, const VariableLayout& layout, const double* x, double dt);

// Where in each interval (s = (t − t_k) / dt) the balance on the tracked trajectory is sampled: its
// ends and midpoint, where the schemes collocate it, and the quarter points between, where none does
// (with the Hermite–Simpson scheme the ends and midpoint alone would measure its constraints).
inline constexpr double kBalanceSamples[] = {0.0, 0.25, 0.5, 0.75, 1.0};

// The same balance on the trajectory the controller tracks, the cubic Hermite of (q, q̇) through
// the knots (algorithms/cubic_hermite.hpp), with its own q̈ and the full model's ḣ = A q̈ + Ȧ q̇:
// max over every interval's kBalanceSamples of |[ḣ_angular + (r − c) × (ḣ_linear − m g)]_xy| (N m).
double referenceDynamicConsistency(const Model& model, const VariableLayout& layout, const double* x, double dt);
// That balance's horizontal residual at one state (N m, x and y).
Eigen::Vector2d balanceResidualAboutContact(const Model& model, Data& data, const VectorX& q, const VectorX& qd,
                                            const VectorX& qdd);

// The smallest distance between the model's checked collision shapes (Model::collision_pairs) on
// the same tracked trajectory, at every knot and interval midpoint: which pair and when.
void fillCollisionCheck(const Model& model, const VariableLayout& layout, const double* x, double dt,
                        plan::CollisionCheck* out);

}  // namespace momentum
