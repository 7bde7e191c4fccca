// `momentum-controller replan TASK_FILE [--rate HZ] [--offline] [--daemon] [--wall-clock] [options]`:
// the task planned, then executed on the simulated robot while it is re-planned from the robot's
// measured state at a fixed rate (replan_loop.hpp), by a planner in this process or by momentumd,
// in lock-step with it or with the plant at real time. Prints whether the robot fell, its largest
// lean, the end-effector (and ball) errors against the goals, the re-planning rate achieved, the
// solve times and the delays; --offline runs the same with the first plan alone (tracking only).
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/transport/request_checks.hpp"
#include "replan_loop.hpp"

namespace momentum::controller::app {

namespace {

struct ReplanOptions {
  CommonFlags flags;
  std::string task_path;
  ReplanSettings settings;
  bool offline = false;
  bool daemon = false;
  bool live = false;
  double wait_for_daemon = 30.0;  // s
  std::string loop_id, first_plan_path, log_path;
  std::vector<std::string> move_goals, base_goal_changes;
};

// The items of a comma-separated value from the `first`, as numbers.
std::vector<double> numbers(const std::string& text, const char* flag, size_t first) {
  std::vector<double> out;
  const std::vector<std::string> items = splitList(text);
  for (size_t i = first; i < items.size(); ++i) out.push_back(listNumber(items[i], text, flag));
  return out;
}

std::vector<GoalChange> goalChanges(const ReplanOptions& o) {
  std::vector<GoalChange> changes;
  for (const auto& text : o.move_goals) {
    const std::string name = text.substr(0, text.find(','));
    const std::vector<double> v = numbers(text, "--move-goal", 1);
    if (name.empty() || v.size() != 5 || !(v[4] > 0.0)) {
      throw cli::UsageError("--move-goal needs NAME,START,DX,DY,DZ,SPEED (SPEED > 0), got '" + text + "'");
    }
    changes.push_back({name, v[0], Vector3(v[1], v[2], v[3]), v[4]});
  }
  for (const auto& text : o.base_goal_changes) {
    const std::vector<double> v = numbers(text, "--move-base-goal", 0);
    if (v.size() != 3) throw cli::UsageError("--move-base-goal needs START,DX,DY, got '" + text + "'");
    changes.push_back({"", v[0], Vector3(v[1], v[2], 0.0), 0.0});
  }
  return changes;
}

int replan(ReplanOptions& o) {
  const CommonOptions common = commonOptions(o.flags, 0.0);
  task::Task task;
  readMessage(o.task_path, &task);
  const Model model = loadModel(common.config.model());
  o.settings.replan = !o.offline;
  o.settings.goal_changes = goalChanges(o);
  if (o.live) o.settings.live = &std::cerr;
  std::unique_ptr<client::LoopGoalInbox> steering;
  if (!o.loop_id.empty()) {
    if (const std::string problem = transport::idProblem(o.loop_id, "--loop-id"); !problem.empty()) {
      throw cli::UsageError(problem);
    }
    steering =
        std::make_unique<client::LoopGoalInbox>(common.config.domain(), common.config.fastdds_profile(), o.loop_id);
    o.settings.steering = steering.get();
    o.settings.steering_log = &std::cerr;
    std::cerr << "re-planning loop " << o.loop_id << " on domain " << common.config.domain()
              << ": steer it with momentum loop-goal / loop-cancel" << std::endl;
  }
  const std::unique_ptr<ReplanPlanner> planner =
      o.daemon ? daemonPlanner(common.config.domain(), common.config.fastdds_profile(),
                               modelIdentity(common.config.model()).hash,
                               std::chrono::milliseconds(static_cast<long>(o.wait_for_daemon * 1e3)))
               : inProcessPlanner(model);
  TrackingLog record;
  if (!o.log_path.empty()) o.settings.record = &record;
  const ReplanResult r = runReplanLoop(model, modelUrdfPath(common.config.model()), common.config, loopOptions(common),
                                       task, o.settings, *planner);
  std::cout << replanSummary(r, o.settings) << "\n";
  if (!o.log_path.empty()) writeMessage(o.log_path, record);
  if (!o.first_plan_path.empty()) writeMessage(o.first_plan_path, r.first_plan);
  return r.fallen ? cli::kExitPlanNotOk : cli::kExitOk;
}

}  // namespace

void addReplanCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replan",
      "plan a task and execute it on the simulated robot while re-planning it from the measured state at a fixed "
      "rate, in this process or in momentumd, in lock-step or at real time (exit 3 if the robot falls)");
  cmd->add_option("TASK_FILE", o->task_path, "the task (.pbtxt, .json or .pb)")->required();
  ReplanSettings& s = o->settings;
  cmd->add_option("--rate", s.rate, "re-plans per second of plant time")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
  cmd->add_flag("--offline", o->offline, "execute the first plan only, without re-planning (for comparison)");
  cmd->add_flag("--daemon", o->daemon,
                "solve every plan in momentumd (on the config's or --domain's DDS domain) instead of in this process");
  cmd->add_option("--wait-for-daemon", o->wait_for_daemon, "s to wait for a momentumd to answer (with --daemon)")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  cmd->add_flag("--wall-clock", s.wall_clock,
                "run the plant at real time while each re-plan is solved, its solve and transport real delay "
                "(default: lock-step, simulated time waiting for the planner)");
  cmd->add_option("-o,--output", o->first_plan_path, "write the first plan here (the PLAN of momentum report)");
  cmd->add_option("--log", o->log_path,
                  "write what was executed and every plan that took over here (momentum report --tracking)");
  cmd->add_flag("--live", o->live, "print a status line to stderr every second of plant time");
  cmd->add_option("--loop-id", o->loop_id,
                  "take new goals and a cancel for this id from other processes (momentum loop-goal, loop-cancel; "
                  "rt/momentum/loop_goal on the config's or --domain's DDS domain)");
  cmd->add_flag("--shift,!--no-shift", s.shift, "warm starts advanced along time (default) or as solved");
  cmd->add_flag("--estimate-mass,!--no-estimate-mass", s.estimate_mass,
                "re-plan with the payloads in the hands and the body's COM estimated from the robot's motion "
                "(default), or with the task's masses only");
  cmd->add_option("--start", s.start,
                  "where each re-plan starts: the executing plan's state at its stamp plus the measured deviation "
                  "of the base when it is off the plan by more than the feedback corrects (deviated, the default), "
                  "of the base always (base), of every coordinate (robot), or of none (plan)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, ReplanStart>{{"base", ReplanStart::kMeasuredBase},
                                                                             {"deviated", ReplanStart::kDeviatedBase},
                                                                             {"robot", ReplanStart::kMeasured},
                                                                             {"plan", ReplanStart::kPlan}}));
  cmd->add_option("--intervals", s.intervals, "every plan's intervals over the task's horizon (default: the task's)")
      ->check(CLI::Range(4, 400));
  cmd->add_option("--shrink-to", s.shrink_to,
                  "a shrinking horizon: every re-plan ends at the task's end, but at least this many s after its "
                  "start (0: receding, the task's horizon from every re-plan)")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--solve-time", s.solve_time,
                  "take every solve to last this long (s) instead of its measured time: a run that does not "
                  "depend on the machine's speed")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--hold-after", s.hold_after,
                  "s without a new plan taking over after which the robot balances in place (0: never)")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_flag("--budget,!--no-budget", s.budget,
                "give each re-plan 85 % of the period as its CPU budget (the default): one that would come late "
                "stops as TIMEOUT (not used), and the next starts warm from where it stopped; or the task's budget");
  cmd->add_option(
         "--model-change-lead", s.model_change_lead,
         "s: after a large change of the mass estimate the re-plan is solved cold and takes over this long after "
         "it is asked for (at least a period), with 85 % of it as its budget")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  cmd->add_option("--duration", s.duration, "s of plant time (default: the task's horizon plus the settle time)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--move-goal", o->move_goals,
                  "an end effector's goal moves while the robot runs: NAME,START,DX,DY,DZ,SPEED (s, m, m/s); "
                  "repeatable");
  cmd->add_option("--move-base-goal", o->base_goal_changes, "the base goal jumps: START,DX,DY (s, m); repeatable");
  addCommonOptions(*cmd, o->flags);
  cli::setExamples(*cmd,
                   {"momentum-controller replan config/tasks/reach_single.pbtxt --push 1.0,0.2,150,0,0",
                    "momentum-controller replan config/tasks/reach_single.pbtxt --offline --push 1.0,0.2,150,0,0",
                    "momentum-controller replan config/tasks/reach_single.pbtxt --move-goal right,0.5,0,0.3,0,0.5",
                    "momentum-controller replan config/tasks/base_goal.pbtxt --move-base-goal 1.0,0.3,0",
                    "momentum-controller replan config/tasks/reach_single.pbtxt --daemon --wall-clock --rate 10",
                    "momentum-controller replan config/tasks/reach_single.pbtxt --daemon --wall-clock --loop-id arm1 "
                    "--duration 20"});
  cmd->callback([o, &exit_code] { exit_code = replan(*o); });
}

}  // namespace momentum::controller::app
