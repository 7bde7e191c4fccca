// `momentum-controller serve`: executes the plans that momentumd publishes on
// rt/momentum/joint_trajectory on the simulated robot, each from its receipt (header.stamp zero) or
// from its stamp; a newer plan preempts the running one (the references blend, nothing jumps);
// between plans the robot balances in place. Publishes rt/joint_states (sensor_msgs/JointState), the
// tf tree (rt/tf; rt/tf_static once)
// and rt/momentum/tracking_report at report_rate, and rt/momentum/tracking_summary per plan.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "dart_plant.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/controller/closed_loop.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/transport/dds_node.hpp"
#include "momentum/transport/latched_writer.hpp"
#include "momentum/transport/request_checks.hpp"
#include "momentum/transport/ros_tf.hpp"
#include "momentum/transport/take_each.hpp"
#include "momentum_msgs.h"
#include "sensor_msgs.h"
#include "summary_text.hpp"
#include "trajectory_msgs.h"

namespace momentum::controller::app {

namespace {

std::atomic<bool> g_stop{false};

// A JointTrajectory over the planner's coordinates as a plan (the efforts of the lean angles,
// which have no actuator, are dropped). Throws std::invalid_argument naming what is wrong.
plan::Plan planOf(const trajectory_msgs::msg::dds_::JointTrajectory_& t, const Model& model) {
  const auto names = model.jointNames();
  if (t.joint_names() != names) {
    throw std::invalid_argument("joint_names are not the model's 19 coordinates in order (ball_x ... JRA7)");
  }
  plan::Plan p;
  p.set_task_name("joint_trajectory");
  for (const auto& n : names) p.add_joint_names(n);
  for (const auto& point : t.points()) {
    auto* k = p.add_knots();
    k->set_t(point.time_from_start().sec() + point.time_from_start().nanosec() * 1e-9);
    for (double v : point.positions()) k->add_q(v);
    for (double v : point.velocities()) k->add_qd(v);
    if (point.effort().size() == names.size()) {
      for (int i = 0; i < model.nu(); ++i)
        k->add_actuator_inputs(point.effort()[static_cast<size_t>(Model::coordinateOf(i))]);
    }
  }
  return p;
}

// Receives trajectories on a DDS thread and hands the newest to the control loop.
class TrajectoryInbox : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit TrajectoryInbox(const Model& model) : model_(model) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    using Trajectory = trajectory_msgs::msg::dds_::JointTrajectory_;
    transport::takeEach<Trajectory>(reader, [&](const Trajectory& t) {
      try {
        auto reference = std::make_unique<PlanReference>(planOf(t, model_), model_.nq(), model_.nu());
        const double stamp = t.header().stamp().sec() + t.header().stamp().nanosec() * 1e-9;
        std::lock_guard<std::mutex> lock(mutex_);
        newest_ = std::move(reference);
        stamp_ = stamp;
        ++received_;
      } catch (const std::exception& e) {
        spdlog::warn("joint trajectory rejected: {}", transport::logSafe(e.what()));
      }
    });
  }
  // The newest unclaimed trajectory (nullptr if none) and its stamp (s since the epoch, 0: now).
  std::unique_ptr<PlanReference> take(double* stamp) {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || !newest_) return nullptr;
    *stamp = stamp_;
    return std::move(newest_);
  }

 private:
  const Model& model_;
  std::mutex mutex_;
  std::unique_ptr<PlanReference> newest_;
  double stamp_ = 0.0;
  unsigned long received_ = 0;
};

transport::RosStamp rosNow() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  return {static_cast<int32_t>(ns / 1000000000LL), static_cast<uint32_t>(ns % 1000000000LL)};
}

// The newest robot state and tracking figures, published from its own thread at report_rate so
// that the control loop never allocates or blocks on DDS.
class StatePublisher {
 public:
  StatePublisher(transport::DdsNode& node, const Model& model, double rate)
      : model_(model),
        names_(model.jointNames()),
        robot_states_(node.writer(transport::Channel::kRobotState)),
        joint_states_(node.writer(transport::Channel::kJointStates)),
        tf_(node.writer(transport::Channel::kTf)),
        reports_(node.writer(transport::Channel::kTrackingReport)),
        period_(1.0 / rate),
        q_(VectorX::Zero(model.nq())),
        qd_(VectorX::Zero(model.nq())),
        u_(VectorX::Zero(model.nu())),
        kinematics_(model) {
    sample_.end_effector_errors.assign(model.end_effectors.size(), 0.0);
    // The transforms across fixed joints, once (transient-local: kept for later readers).
    forwardKinematics(model_, kinematics_, model_.neutral_pose);
    tf2_msgs::msg::dds_::TFMessage_ fixed;
    transport::fillTransforms(model_, kinematics_, true, rosNow(), &fixed);
    static_tf_.emplace(node.writer(transport::Channel::kTfStatic), std::move(fixed));
    thread_ = std::thread([this] { loop(); });
  }
  ~StatePublisher() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  // From the control loop: copies into preallocated storage (no allocation).
  void update(const VectorX& q, const VectorX& qd, const VectorX& u, const TrackingSample& s, bool tracking) {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // the publisher is reading; the next tick's state will do
    q_ = q;
    qd_ = qd;
    u_ = u;
    sample_ = s;  // same-size vector assignment reuses the storage: no allocation
    tracking_ = tracking;
    fresh_ = true;
  }

 private:
  void loop() {
    // The planner's 19 coordinates for momentumd, and the URDF's joints (the arms; the base is the
    // tf from world to the body) as robot_state_publisher and RViz take them.
    sensor_msgs::msg::dds_::JointState_ state, joints;
    state.name(names_);
    state.header().frame_id("world");
    joints.name({names_.begin() + kBaseDofs, names_.end()});
    tf2_msgs::msg::dds_::TFMessage_ transforms;
    momentum_msgs::msg::dds_::TrackingReport_ report;
    for (const auto& e : model_.end_effectors) report.end_effector_names().push_back(e.name);
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::duration<double>(period_), [&] { return stop_; })) {
      static_tf_->poll();
      if (!fresh_) continue;
      fresh_ = false;
      state.position(std::vector<double>(q_.data(), q_.data() + q_.size()));
      state.velocity(std::vector<double>(qd_.data(), qd_.data() + qd_.size()));
      std::vector<double> effort(names_.size(), 0.0);
      for (int i = 0; i < model_.nu(); ++i) effort[static_cast<size_t>(Model::coordinateOf(i))] = u_[i];
      state.effort(std::move(effort));
      const transport::RosStamp stamp = rosNow();
      state.header().stamp().sec(stamp.sec);
      state.header().stamp().nanosec(stamp.nanosec);
      joints.header().stamp(state.header().stamp());
      joints.position({state.position().begin() + kBaseDofs, state.position().end()});
      joints.velocity({state.velocity().begin() + kBaseDofs, state.velocity().end()});
      joints.effort({state.effort().begin() + kBaseDofs, state.effort().end()});
      forwardKinematics(model_, kinematics_, q_);
      transport::fillTransforms(model_, kinematics_, false, stamp, &transforms);
      report.t(sample_.t);
      report.end_effector_errors(sample_.end_effector_errors);
      report.lean(sample_.lean);
      report.lean_x(sample_.lean_x);
      report.lean_y(sample_.lean_y);
      report.ball_x(sample_.ball_x);
      report.ball_y(sample_.ball_y);
      report.linear_momentum(sample_.linear_momentum);
      report.angular_momentum(sample_.angular_momentum);
      const bool tracking = tracking_;
      lock.unlock();
      robot_states_->write(&state);
      joint_states_->write(&joints);
      tf_->write(&transforms);
      if (tracking) reports_->write(&report);
      lock.lock();
    }
  }

  const Model& model_;
  std::vector<std::string> names_;
  eprosima::fastdds::dds::DataWriter* robot_states_;
  eprosima::fastdds::dds::DataWriter* joint_states_;
  eprosima::fastdds::dds::DataWriter* tf_;
  std::optional<transport::LatchedWriter<tf2_msgs::msg::dds_::TFMessage_>> static_tf_;
  eprosima::fastdds::dds::DataWriter* reports_;
  double period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, fresh_ = false, tracking_ = false;
  VectorX q_, qd_, u_;
  Data kinematics_;  // the publisher thread's, for the tf tree
  TrackingSample sample_;
  std::thread thread_;
};

void publishSummary(eprosima::fastdds::dds::DataWriter* writer, const TrackingSummary& s, bool preempted) {
  momentum_msgs::msg::dds_::TrackingSummary_ m;
  m.task_name("joint_trajectory");
  m.end_effector_names(s.end_effector_names);
  m.rms_errors(s.rms_error);
  m.max_errors(s.max_error);
  m.final_errors(s.final_error);
  m.max_lean(s.max_lean);
  m.final_ball_x(s.final_ball_x);
  m.final_ball_y(s.final_ball_y);
  m.final_linear_momentum(s.final_linear_momentum);
  m.final_angular_momentum(s.final_angular_momentum);
  m.duration(s.duration);
  m.fallen(s.fallen);
  m.preempted(preempted);
  writer->write(&m);
}

struct ServeOptions {
  CommonFlags flags;
  double duration = 0.0;  // plant seconds; 0: until SIGTERM / SIGINT
  bool reset_each_plan = false;
};

int serve(const ServeOptions& serve_options) {
  const CommonOptions o = commonOptions(serve_options.flags, 1.0);
  const double duration = serve_options.duration;
  const bool reset_each_plan = serve_options.reset_each_plan;
  struct sigaction action {};
  action.sa_handler = [](int) { g_stop = true; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);

  const Model model = loadModel(o.config.model());
  DartPlant plant(model, modelUrdfPath(o.config.model()), o.config.simulation());
  TrackingController controller(model, o.config);
  controller.hold(model.neutral_pose);
  TrackingMonitor monitor(model, endEffectorLinks(model));
  transport::DdsNode node(o.config.domain(), o.config.fastdds_profile(), "momentum_controller");
  TrajectoryInbox inbox(model);
  auto* summaries = node.writer(transport::Channel::kTrackingSummary);
  StatePublisher publisher(node, model, o.config.report_rate());
  node.reader(transport::Channel::kJointTrajectory, &inbox);
  spdlog::info("momentum-controller ready: domain {}, {} Hz, simulated plant (DART), real-time factor {}",
               o.config.domain(), o.config.rate(), o.realtime_factor);

  ClosedLoopOptions options = loopOptions(o);
  int plans = 0;
  options.on_sample = [&](const TrackingSample& sample, const Plant& p, const VectorX& u, bool tracking) {
    publisher.update(p.q(), p.qd(), u, sample, tracking);
  };
  options.on_plan_end = [&](const TrackingSummary& s, bool preempted) {
    publishSummary(summaries, s, preempted);
    if (preempted) {
      spdlog::info("plan {} preempted", plans);
    } else {
      spdlog::info("{}", summaryText("plan " + std::to_string(plans), s));
    }
  };
  if (reset_each_plan) {
    // Simulation only: put the robot at rest at the plan's first knot, as each of the paper's
    // experiments starts (the plant's clock restarts, so the loop's clocks do too).
    options.on_plan_start = [&](const PlanReference& next) {
      VectorX q0(model.nq()), qd0(model.nq()), u0(model.nu());
      next.sample(0.0, q0, qd0, u0);
      plant.reset(q0, VectorX::Zero(model.nq()));
      controller.reset();
      controller.hold(q0);
    };
  }
  ClosedLoop loop(plant, controller, monitor, options);
  bool fallen = false;
  double elapsed = 0.0;  // plant seconds, over resets
  while (!g_stop.load() && (duration <= 0.0 || elapsed < duration)) {
    double stamp = 0.0;
    if (auto next = inbox.take(&stamp)) {
      // Start on receipt, or at the stamp (wall clock) when it is later.
      const double wall_now =
          std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
      loop.schedule(std::move(next),
                    plant.time() + std::max(0.0, stamp - wall_now) * std::max(o.realtime_factor, 1e-9));
    }
    const int started = loop.plansStarted();
    if (!loop.tick()) {
      spdlog::error("the robot fell; stopping");
      fallen = true;
      break;
    }
    if (loop.plansStarted() != started) {
      plans = loop.plansStarted();
      spdlog::info("plan {} started", plans);
    }
    elapsed += 1.0 / o.config.rate();
  }
  summaries->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  spdlog::info("momentum-controller stopped after {:.1f} s: {} plans, {}", elapsed, loop.plansStarted(),
               fallen ? "fell" : "balanced");
  return fallen ? cli::kExitPlanNotOk : cli::kExitOk;
}

}  // namespace

void addServeCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* cmd =
      app.add_subcommand("serve",
                         "execute the plans momentumd publishes (DDS) on the simulated robot, in real time by default; "
                         "publishes joint states, tf and tracking reports");
  cmd->add_option("--duration", o->duration, "plant seconds to run (0: until SIGTERM or SIGINT)")
      ->check(cli::nonNegative())
      ->capture_default_str();
  cmd->add_flag("--reset-each-plan", o->reset_each_plan,
                "simulation only: put the robot at rest at each plan's first knot, as the paper's experiments start");
  addCommonOptions(*cmd, o->flags);
  cli::setExamples(*cmd, {"momentum-controller serve --domain 7"});
  cmd->callback([o, &exit_code] { exit_code = serve(*o); });
}

}  // namespace momentum::controller::app
