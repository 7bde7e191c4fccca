#pragma once
// The cubic Hermite curve through two knots' (q, q̇), interval length h, at s = (t − t_k) / h in
// [0, 1]: the trajectory the controller tracks between a plan's knots (controller/plan_reference),
// and the curve the planner's physics checks evaluate (planner/plan_report). One piece of code for
// both, so that the check is of the reference that is executed. Allocates nothing.
#include "momentum/spatial/spatial.hpp"

namespace momentum {

template <class Q0, class Qd0, class Q1, class Qd1, class Q, class Qd>
void cubicHermite(double s, double h, const Q0& q0, const Qd0& qd0, const Q1& q1, const Qd1& qd1, Q& q, Qd& qd) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  q = h00 * q0 + (h10 * h) * qd0 + h01 * q1 + (h11 * h) * qd1;
  qd = (d00 / h) * q0 + d10 * qd0 + (d01 / h) * q1 + d11 * qd1;
}

// Its second derivative in time.
template <class Q0, class Qd0, class Q1, class Qd1, class Qdd>
void cubicHermiteAcceleration(double s, double h, const Q0& q0, const Qd0& qd0, const Q1& q1, const Qd1& qd1,
                              Qdd& qdd) {
  const double a00 = 12 * s - 6, a10 = 6 * s - 4, a01 = -12 * s + 6, a11 = 6 * s - 2;
  qdd = (a00 / (h * h)) * q0 + (a10 / h) * qd0 + (a01 / (h * h)) * q1 + (a11 / h) * qd1;
}

// The Hermite–Simpson scheme's curve: the quartic through the same (q, q̇) at both ends with q̈ =
// qdd_mid at the midpoint, the cubic Hermite plus c s²(1 − s)², c = h (q̇1 − q̇0) − h² q̈_mid (s²(1 − s)²
// and its slope vanish at both ends, its second derivative is −1 at s = ½). The plan's q̈ is quadratic
// over the interval, so its q is this quartic: the planner's checks and the controller draw it.
template <class Q0, class Qd0, class Q1, class Qd1, class Qm, class Q, class Qd>
void quarticHermite(double s, double h, const Q0& q0, const Qd0& qd0, const Q1& q1, const Qd1& qd1, const Qm& qdd_mid,
                    Q& q, Qd& qd) {
  cubicHermite(s, h, q0, qd0, q1, qd1, q, qd);
  const double bubble = s * s * (1 - s) * (1 - s), slope = 2 * s - 6 * s * s + 4 * s * s * s;
  q += bubble * (h * (qd1 - qd0) - (h * h) * qdd_mid);
  qd += slope * ((qd1 - qd0) - h * qdd_mid);
}

template <class Q0, class Qd0, class Q1, class Qd1, class Qm, class Qdd>
void quarticHermiteAcceleration(double s, double h, const Q0& q0, const Qd0& qd0, const Q1& q1, const Qd1& qd1,
                                const Qm& qdd_mid, Qdd& qdd) {
  cubicHermiteAcceleration(s, h, q0, qd0, q1, qd1, qdd);
  const double curvature = 2 - 12 * s + 12 * s * s;
  qdd += curvature * ((qd1 - qd0) / h - qdd_mid);
}

}  // namespace momentum
