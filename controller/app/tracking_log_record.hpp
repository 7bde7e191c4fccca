#pragma once
// Recording what was executed into a TrackingLog (`run --log`, `replan --log`), for `momentum
// report --tracking`. The offline tools' business: it allocates, at the report rate, outside the tick.
#include "momentum/controller/plant.hpp"
#include "momentum/controller/tracking_monitor.hpp"
#include "momentum/plan.pb.h"
#include "momentum/tracking_log.pb.h"

namespace momentum::controller::app {

// The measured state at time t (s since the log's start) and the monitor's errors.
inline void appendSample(TrackingLog& log, double t, const TrackingSample& sample, const Plant& plant) {
  auto* s = log.add_samples();
  s->set_t(t);
  for (int k = 0; k < plant.q().size(); ++k) s->add_q(plant.q()[k]);
  for (double e : sample.end_effector_errors) s->add_end_effector_errors(e);
  s->set_lean(sample.lean);
}

// A plan that took over at `start` (s since the log's start): its knots' t and q.
inline void appendReplan(TrackingLog& log, double start, const plan::Plan& plan) {
  auto* r = log.add_replans();
  r->set_start(start);
  for (const auto& knot : plan.knots()) {
    auto* k = r->add_knots();
    k->set_t(knot.t());
    *k->mutable_q() = knot.q();
  }
}

}  // namespace momentum::controller::app
