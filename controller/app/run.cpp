// `momentum-controller run PLAN_FILE [--log FILE]`: the plan executed on the simulated robot from its
// first knot's state, then balancing for the settle time; prints the tracking figures and writes
// what was executed (for `momentum report --tracking`).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "dart_plant.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/tracking_log.pb.h"
#include "summary_text.hpp"

namespace momentum::controller::app {

int run(const std::vector<std::string>& args) {
  CommonOptions o = defaultOptions(args);
  std::string plan_path, log_path;
  for (size_t i = 0; i < args.size(); ++i) {
    if (commonOption(args, i, o)) continue;
    if (args[i] == "--log") {
      if (i + 1 >= args.size()) throw std::invalid_argument("--log needs a file");
      log_path = args[++i];
      continue;
    }
    if (!args[i].empty() && args[i][0] == '-') throw std::invalid_argument("run: unknown option '" + args[i] + "'");
    if (!plan_path.empty()) throw std::invalid_argument("run: more than one plan file");
    plan_path = args[i];
  }
  if (plan_path.empty()) throw std::invalid_argument("run: no plan file");
  plan::Plan plan;
  readMessage(plan_path, &plan);
  const Model model = loadModel(o.config.model());
  const PlanReference reference(plan, model.nq(), model.nu());
  DartPlant plant(model, modelUrdfPath(o.config.model()), o.config.simulation());
  VectorX q0(model.nq()), qd0(model.nq()), u0(model.nu());
  reference.sample(0.0, q0, qd0, u0);
  plant.reset(q0, qd0);
  TrackingController controller(model, o.config);
  controller.hold(q0);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  ClosedLoopOptions loop = loopOptions(o);
  TrackingLog log;
  log.set_task_name(plan.task_name());
  for (const auto& name : model.jointNames()) log.add_joint_names(name);
  if (!log_path.empty()) {
    // Recording is the offline tool's business: it allocates, at the report rate, outside the tick.
    loop.on_sample = [&log](const TrackingSample& sample, const Plant& p, const VectorX&, bool) {
      auto* s = log.add_samples();
      s->set_t(sample.t);
      for (int k = 0; k < p.q().size(); ++k) s->add_q(p.q()[k]);
      for (double e : sample.end_effector_errors) s->add_end_effector_errors(e);
      s->set_lean(sample.lean);
    };
  }
  const TrackingSummary s = executePlan(plant, controller, monitor, reference, loop);
  std::cout << summaryText(plan.task_name(), s) << "\n";
  if (!log_path.empty()) writeMessage(log_path, log);
  return s.fallen ? 3 : 0;
}

}  // namespace momentum::controller::app
