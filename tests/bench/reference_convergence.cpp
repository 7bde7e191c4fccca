// How the balance residual on the trajectory the controller tracks converges as dt halves (issue 13):
// each experiment over its own horizon at dt, dt/2, dt/4, the worst horizontal angular-momentum
// residual about the contact (the full model's ḣ on the cubic Hermite of q, q̇, at the plan report's
// kBalanceSamples: knots, midpoints and quarter points) in the first 0.3 s, in between and in the last 0.3 s, and the
// plans' largest jerk (q̈ steps over dt: the cubic's third derivative) there. With --profile, also the residual over dt²
// at the first and last eight midpoints: where it converges pointwise. Prints; asserts nothing.
// Usage: reference_convergence [EXPERIMENT] [--profile] [--discretization CUBIC|HERMITE_SIMPSON|BACKWARD_EULER]
#include <cstdio>
#include <string>

#include "momentum/algorithms/cubic_hermite.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/planner/plan_report.hpp"
#include "momentum/planner/planner.hpp"

namespace momentum {
namespace {

struct Region {
  double residual = 0.0, jerk = 0.0;
};

constexpr double kEdge = 0.3;  // s at each end

void measure(const Model& model, const plan::Plan& plan, bool profile, Region regions[3]) {
  Data data(model);
  const int nq = model.nq();
  const double dt = plan.dt(), horizon = dt * (plan.knots_size() - 1);
  VectorX q(nq), qd(nq), qdd(nq);
  for (int k = 1; k < plan.knots_size(); ++k) {
    const auto& a = plan.knots(k - 1);
    const auto& b = plan.knots(k);
    const Eigen::Map<const VectorX> q0(a.q().data(), nq), qd0(a.qd().data(), nq), q1(b.q().data(), nq),
        qd1(b.qd().data(), nq), qdd0(a.qdd().data(), nq), qdd1(b.qdd().data(), nq);
    const bool simpson = b.qdd_mid_size() == nq;  // the Hermite–Simpson scheme's curve
    const double t_mid = (k - 0.5) * dt;
    Region& r = regions[t_mid < kEdge ? 0 : (t_mid > horizon - kEdge ? 2 : 1)];
    if (simpson) {
      // q̈ quadratic through qdd0, the midpoint's and qdd1: its jerk at the interval's two ends.
      const Eigen::Map<const VectorX> mid(b.qdd_mid().data(), nq);
      r.jerk = std::max(r.jerk, ((4 * mid - 3 * qdd0 - qdd1) / dt).cwiseAbs().maxCoeff());
      r.jerk = std::max(r.jerk, ((qdd0 - 4 * mid + 3 * qdd1) / dt).cwiseAbs().maxCoeff());
    } else {
      r.jerk = std::max(r.jerk, ((qdd1 - qdd0) / dt).cwiseAbs().maxCoeff());
    }
    for (const double s : kBalanceSamples) {
      if (simpson) {
        const Eigen::Map<const VectorX> mid(b.qdd_mid().data(), nq);
        quarticHermite(s, dt, q0, qd0, q1, qd1, mid, q, qd);
        quarticHermiteAcceleration(s, dt, q0, qd0, q1, qd1, mid, qdd);
      } else {
        cubicHermite(s, dt, q0, qd0, q1, qd1, q, qd);
        cubicHermiteAcceleration(s, dt, q0, qd0, q1, qd1, qdd);
      }
      const Eigen::Vector2d residual = balanceResidualAboutContact(model, data, q, qd, qdd);
      r.residual = std::max(r.residual, residual.cwiseAbs().maxCoeff());
      if (profile && s == 0.5 && (k <= 8 || k >= plan.knots_size() - 8)) {
        std::printf("    t %.4f s: residual / dt² x %9.3f, y %9.3f N m/s²\n", t_mid, residual[0] / (dt * dt),
                    residual[1] / (dt * dt));
      }
    }
  }
}

}  // namespace
}  // namespace momentum

int main(int argc, char** argv) {
  using namespace momentum;
  const Model model = loadModel(defaultModelConfigPath());
  std::string only;
  bool profile = false;
  auto discretization = task::SolverOptions::DISCRETIZATION_DEFAULT;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--profile") {
      profile = true;
    } else if (arg == "--discretization" && i + 1 < argc) {
      if (!task::SolverOptions::Discretization_Parse(argv[++i], &discretization)) {
        std::fprintf(stderr, "reference_convergence: no discretization %s\n", argv[i]);
        return 2;
      }
    } else {
      only = arg;
    }
  }
  std::printf("%-13s %6s %5s %6s | residual N m: first %.1f s, between, last | max jerk rad/s^3 (same)\n", "experiment",
              "dt", "iter", "status", kEdge);
  for (const char* name : {"reach_single", "reach_double", "base_goal"}) {
    if (!only.empty() && only != name) continue;
    task::Task task;
    readMessage(configDir() + "/tasks/" + name + ".pbtxt", &task);
    task.mutable_solver()->set_time_budget(600.0);
    if (discretization != task::SolverOptions::DISCRETIZATION_DEFAULT)
      task.mutable_solver()->set_discretization(discretization);
    const double horizon = task.dt() * task.intervals();
    for (int refine = 1; refine <= 4; refine *= 2) {
      task::Task t = task;
      t.set_intervals(task.intervals() * refine);
      t.set_dt(horizon / t.intervals());
      Planner planner(model);
      const plan::Plan plan = planner.plan(t);
      Region regions[3];
      measure(model, plan, profile, regions);
      std::printf("%-13s %6.4f %5d %6s | %9.3e %9.3e %9.3e | %8.2f %8.2f %8.2f\n", name, t.dt(),
                  plan.statistics().iterations(), plan::Status_Name(plan.statistics().status()).c_str(),
                  regions[0].residual, regions[1].residual, regions[2].residual, regions[0].jerk, regions[1].jerk,
                  regions[2].jerk);
      std::fflush(stdout);
    }
  }
}
