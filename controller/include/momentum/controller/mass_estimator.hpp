#pragma once
// What the robot carries, estimated from how it moves: the mass changes (mass_change.hpp) that
// explain the generalized forces the model's inverse dynamics misses. Every tick, the residual
// r = S(q) u − (M(q) q̈ + C(q, q̇) q̇ + G(q)) of the applied inputs u over all 19 coordinates is
// regressed on the parameters (a payload's mass at each end effector's link, the body's COM shift
// along its x and y), whose columns are the inverse dynamics' change per unit of each (it is
// linear in masses and first moments), by least squares with exponential forgetting.
//
// No differentiated velocity: q̇ and u pass the same first-order low-pass (`filter` s), and q̈ is
// the filtered q̇'s exact derivative, (q̇ − q̇_f) / filter. Differencing a measured q̇ over a 2 ms
// tick multiplies its noise by 700 (a 0.005 rad/s noise made a 10 cm COM estimate).
//
// A push is not a model error: once the estimate has had `settle` seconds, a tick whose residual
// the estimate explains worse than `outlier_ratio` times its running rms is left out (a push of
// 150 N on the body puts ~100 N m on the lean rows, a 2 cm COM shift ~12 N m), unless such ticks
// have lasted `persistent` seconds: that is no push. Without that, an estimate made early in fast
// motion locked out every later tick (base_goal with its COM 2 cm off: 2,488 of 2,976).
// observe() allocates nothing.
#include <string>
#include <vector>

#include "momentum/model/data.hpp"
#include "momentum/model/mass_change.hpp"

namespace momentum::controller {

struct MassEstimatorOptions {
  std::vector<std::string> payload_links;  // a payload's mass is estimated at each (e.g. toolL, toolR)
  std::string body_link;                   // its COM shift along x and y ("": none)
  double time_constant = 1.0;              // s: the forgetting of old ticks
  double filter = 0.05;                    // s: of the low-pass on q̇ and u
  double settle = 0.5;                     // s before outliers are left out
  double outlier_ratio = 4.0;
  double persistent = 0.5;  // s: ticks unexplained for longer are no push (a push lasts 0.2 s) and count
  // Ticks with a filtered q̈ beyond this (rad/s² or m/s², any coordinate) are left out: the filters'
  // lag errs most in fast motion (base_goal's goal jumping 0.5 m made 0.30 kg of an empty hand).
  double max_acceleration = 1.0;
};

class MassEstimator {
 public:
  MassEstimator(const Model& model, MassEstimatorOptions options);

  // One tick: the measured state at its start and the inputs applied in it.
  void observe(const VectorX& q, const VectorX& qd, const VectorX& u, double dt);

  // The estimate as mass changes (payload masses clamped at 0).
  std::vector<MassChange> changes() const;
  const VectorX& parameters() const { return theta_; }  // [payload masses (kg)..., COM x, y (m)]
  int observed() const { return observed_; }
  int leftOut() const { return left_out_; }  // as disturbances (outliers)
  int tooFast() const { return fast_; }      // for their acceleration

 private:
  const Model& model_;
  MassEstimatorOptions options_;
  std::vector<Model> unit_models_;  // the model with one unit of each parameter
  std::vector<double> units_;
  Data data_;
  MatrixX s_, y_, a_;
  VectorX r_, tau_, b_, theta_, unexplained_, qd_filtered_, qdd_filtered_, u_filtered_;
  Eigen::LDLT<MatrixX> ldlt_;
  double time_ = 0.0, mean_square_ = 0.0;
  double outliers_since_ = -1.0;  // s: when the current run of outliers began (< 0: none)
  int observed_ = 0, left_out_ = 0, fast_ = 0;
  bool started_ = false;
};

}  // namespace momentum::controller
