// `momentum report PLAN [--tracking LOG] [--model CONFIG] -o plan.html`: one self-contained HTML file
// (every script and style inlined; it opens with no network) with the plan's plots (end effectors
// against goals, momentum, ball, lean and yaw, joints against limits, contact force and friction
// margin, solve statistics) and a three.js replay; a controller tracking log is overlaid.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/plan.pb.h"
#include "momentum/planner/task_validation.hpp"
#include "momentum/tracking_log.pb.h"
#include "report_mcap.hpp"
#include "report_scene.hpp"

namespace momentum::cli {

namespace {

// A tiny JSON writer: numbers (non-finite as null), strings, arrays.
class Json {
 public:
  Json() { out_ << std::setprecision(6); }
  Json& raw(const std::string& s) {
    out_ << s;
    return *this;
  }
  Json& num(double v) {
    if (std::isfinite(v)) {
      out_ << v;
    } else {
      out_ << "null";
    }
    return *this;
  }
  Json& str(const std::string& s) {
    out_ << '"';
    for (char c : s) {
      if (c == '"' || c == '\\') {
        out_ << '\\' << c;
      } else if (c == '<') {
        out_ << "\\u003c";  // never "</script>" inside the page
      } else if (static_cast<unsigned char>(c) < 0x20) {
        out_ << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c) << std::dec
             << std::setfill(' ');
      } else {
        out_ << c;
      }
    }
    out_ << '"';
    return *this;
  }
  template <class Range, class F>
  Json& array(const Range& r, F each) {
    out_ << '[';
    bool first = true;
    for (const auto& x : r) {
      if (!first) out_ << ',';
      first = false;
      each(x);
    }
    out_ << ']';
    return *this;
  }
  Json& key(const std::string& k) {
    str(k);
    out_ << ':';
    return *this;
  }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

VectorX toVector(const google::protobuf::RepeatedField<double>& r, int n, const std::string& what) {
  if (r.size() != n)
    throw std::runtime_error(what + " has " + std::to_string(r.size()) + " values, expected " + std::to_string(n));
  return Eigen::Map<const VectorX>(r.data(), n);
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

bool hasOrientationGoal(const task::EndEffectorGoal& g) {
  const auto& w = g.orientation_weight();
  return g.has_orientation() && (w.x() > 0.0 || w.y() > 0.0 || w.z() > 0.0);
}

// The rotation angle between two orientations (deg).
double orientationErrorDeg(const geometry::Quaternion& a, const geometry::Quaternion& b) {
  const Eigen::Quaterniond qa(a.w(), a.x(), a.y(), a.z()), qb(b.w(), b.x(), b.y(), b.z());
  return qa.normalized().angularDistance(qb.normalized()) * 180.0 / M_PI;
}

// The time range every plot shares: the plan's, or the executed motion's when longer.
double duration(const plan::Plan& plan, const controller::TrackingLog* log) {
  double end = plan.knots_size() > 0 ? plan.knots(plan.knots_size() - 1).t() : 0.0;
  if (log != nullptr && log->samples_size() > 0) end = std::max(end, log->samples(log->samples_size() - 1).t());
  return end;
}

// What the report's warnings box says: every figure of the plan (and of its execution) outside
// what the robot can do or what the plan promises. The bounds are the acceptance figures of
// issue 13: torques within their limits, at rest at the end, the self-collision margin, 2 N m of
// balance residual on the tracked reference, 2 cm of tracking error.
std::vector<std::string> planWarnings(const Model& model, const plan::Plan& plan, const controller::TrackingLog* log) {
  constexpr double kBalanceResidual = 2.0;  // N m
  constexpr double kFinalVelocity = 1e-6;   // rad/s, m/s
  constexpr double kTrackingError = 0.02;   // m
  std::vector<std::string> out;
  std::ostringstream w;
  w.precision(3);
  auto add = [&] {
    out.push_back(w.str());
    w.str("");
  };
  const auto& s = plan.statistics();
  for (const auto& warning : plan.warnings()) out.push_back("The planner warns: " + warning + ".");
  if (s.status() != plan::OK) {
    w << "The plan's status is " << plan::Status_Name(s.status()) << (s.message().empty() ? "" : ": ") << s.message();
    add();
  }
  if (plan.actuator_check().max_ratio() > 1.0 + 1e-6) {
    w << "It asks " << plan.actuator_check().max_ratio() << "x the limit of " << plan.actuator_check().worst_input()
      << ": the robot cannot execute it as planned.";
    add();
  }
  const auto& c = plan.collision_check();
  if (!c.closest_pair().empty() && c.min_distance() < model.collision_margin - 1e-4) {
    w << c.closest_pair() << (c.min_distance() < 0 ? " overlap by " : " come within ")
      << 100.0 * std::abs(c.min_distance()) << " cm at t = " << c.closest_time() << " s (margin "
      << 100.0 * model.collision_margin << " cm).";
    add();
  }
  if (s.reference_dynamic_consistency() > kBalanceResidual) {
    w << "The balance residual on the trajectory the controller tracks is " << s.reference_dynamic_consistency()
      << " N m (over " << kBalanceResidual << " N m): the motion does not balance as drawn.";
    add();
  }
  if (plan.goal_errors().final_max_velocity() > kFinalVelocity) {
    w << "The robot still moves at the last knot: max |q̇| " << plan.goal_errors().final_max_velocity() << ".";
    add();
  }
  if (log != nullptr) {
    double worst = 0.0;
    for (const auto& sample : log->samples()) {
      for (double e : sample.end_effector_errors()) worst = std::max(worst, e);
    }
    if (worst > kTrackingError) {
      w << "Executed, an end effector strays " << 100.0 * worst << " cm from the plan (over " << 100.0 * kTrackingError
        << " cm).";
      add();
    }
  }
  return out;
}

std::string reportData(const Model& model, const std::string& urdf_xml, const plan::Plan& plan,
                       const controller::TrackingLog* log) {
  const int n = model.nq();
  Data data(model);
  const auto shapes = visualShapes(model, urdf_xml);
  const auto bones = armBones(model, urdf_xml);
  std::vector<VectorX> q;
  for (int k = 0; k < plan.knots_size(); ++k)
    q.push_back(toVector(plan.knots(k).q(), n, "knot " + std::to_string(k) + " q"));
  const auto& knots = plan.knots();
  const double mu = applyTaskDefaults(plan.task()).friction_coefficient();
  auto vec3 = [](Json& j, const geometry::Vec3& v) {
    j.raw("[").num(v.x()).raw(",").num(v.y()).raw(",").num(v.z()).raw("]");
  };
  Json j;
  j.raw("{").key("task").str(plan.task_name()).raw(",");
  j.key("t").array(knots, [&](const plan::Knot& k) { j.num(k.t()); }).raw(",");
  j.key("end_effectors").array(plan.end_effector_names(), [&](const std::string& s) { j.str(s); }).raw(",");
  j.key("goals").array(plan.task().end_effectors(), [&](const task::EndEffectorGoal& g) {
    j.raw("{").key("name").str(g.name()).raw(",").key("position");
    vec3(j, g.position());
    j.raw(",").key("orientation");
    if (hasOrientationGoal(g)) {
      const auto& o = g.orientation();
      j.raw("[").num(o.x()).raw(",").num(o.y()).raw(",").num(o.z()).raw(",").num(o.w()).raw("]");
    } else {
      j.raw("null");
    }
    j.raw("}");
  });
  j.raw(",").key("duration").num(duration(plan, log));
  j.raw(",").key("weight").num(model.total_mass * 9.81);
  j.raw(",").key("warnings").array(planWarnings(model, plan, log), [&](const std::string& w) { j.str(w); });
  j.raw(",").key("base_goal");
  const auto& base = plan.task().base();
  if (plan.task().has_base() && (base.weight_x() > 0.0 || base.weight_y() > 0.0)) {
    j.raw("[").num(plan.task().base().x()).raw(",").num(plan.task().base().y()).raw("]");
  } else {
    j.raw("null");
  }
  j.raw(",").key("series").raw("{");
  std::vector<int> ee_indices(static_cast<size_t>(plan.end_effector_names_size()));
  for (size_t e = 0; e < ee_indices.size(); ++e) ee_indices[e] = static_cast<int>(e);
  j.key("end_effectors").array(ee_indices, [&](int e) {
    j.array(knots, [&](const plan::Knot& k) {
      if (e < k.end_effectors_size()) {
        vec3(j, k.end_effectors(e).position());
      } else {
        j.raw("[null,null,null]");
      }
    });
  });
  j.raw(",").key("linear_momentum").array(knots, [&](const plan::Knot& k) { vec3(j, k.momentum().linear()); });
  j.raw(",").key("angular_momentum").array(knots, [&](const plan::Knot& k) { vec3(j, k.momentum().angular()); });
  j.raw(",").key("contact_force").array(knots, [&](const plan::Knot& k) { vec3(j, k.contact_force()); });
  j.raw(",").key("friction_margin").array(knots, [&](const plan::Knot& k) {
    const auto& f = k.contact_force();
    j.num(mu * f.z() - std::hypot(f.x(), f.y()));
  });
  j.raw(",").key("com").array(knots, [&](const plan::Knot& k) { vec3(j, k.com()); });
  // Per end effector: the angle to its orientation goal (deg) at each knot; null without one.
  j.raw(",").key("orientation_errors").array(ee_indices, [&](int e) {
    const task::EndEffectorGoal* goal = nullptr;
    for (const auto& g : plan.task().end_effectors()) {
      if (g.name() == plan.end_effector_names(e) && hasOrientationGoal(g)) goal = &g;
    }
    if (goal == nullptr) {
      j.raw("null");
      return;
    }
    j.array(knots, [&](const plan::Knot& k) {
      j.num(e < k.end_effectors_size() ? orientationErrorDeg(k.end_effectors(e).orientation(), goal->orientation())
                                       : kInfinity);
    });
  });
  auto coordinate = [&](const char* name, int index, bool velocity) {
    j.raw(",").key(name).array(knots, [&](const plan::Knot& k) { j.num(velocity ? k.qd(index) : k.q(index)); });
  };
  j.raw(",").key("ball").raw("{").key("x").array(knots, [&](const plan::Knot& k) { j.num(k.q(kBallX)); });
  coordinate("y", kBallY, false);
  coordinate("vx", kBallX, true);
  coordinate("vy", kBallY, true);
  j.raw("}");
  coordinate("lean_x", kLeanX, false);
  coordinate("lean_y", kLeanY, false);
  coordinate("yaw", kYaw, false);
  j.raw("},");
  // Arm joints as fractions of their ranges, split at the middle of the arm coordinates.
  const int per_arm = (n - kBaseDofs) / 2;
  const std::vector<std::string> arm_names = {"left", "right"};
  const auto joint_names = model.jointNames();
  j.key("arms").array(arm_names, [&](const std::string& arm) {
    const int first = kBaseDofs + (arm == "left" ? 0 : per_arm);
    std::vector<int> joints(static_cast<size_t>(per_arm));
    for (int i = 0; i < per_arm; ++i) joints[static_cast<size_t>(i)] = first + i;
    j.raw("{").key("name").str(arm).raw(",").key("joints").array(joints, [&](int c) {
      const double lo = model.limits.q_lower[c], hi = model.limits.q_upper[c];
      j.raw("{")
          .key("name")
          .str(joint_names[static_cast<size_t>(c)])
          .raw(",")
          .key("fraction")
          .array(q, [&](const VectorX& v) { j.num((v[c] - lo) / (hi - lo)); });
      j.raw("}");
    });
    j.raw("}");
  });
  // Actuator inputs (from the full model's inverse dynamics, in the plan) as fractions of their
  // limits: the base's (ball drive, yaw motor) and each arm's.
  struct InputGroup {
    std::string name;
    int first, count;
  };
  const std::vector<InputGroup> groups = {
      {"base", 0, 3}, {"left arm", 3, per_arm}, {"right arm", 3 + per_arm, per_arm}};
  const std::vector<std::string> base_inputs = {"ball drive f_x", "ball drive f_y", "yaw motor"};
  j.raw(",").key("actuators").array(groups, [&](const InputGroup& g) {
    std::vector<int> inputs(static_cast<size_t>(g.count));
    for (int i = 0; i < g.count; ++i) inputs[static_cast<size_t>(i)] = g.first + i;
    j.raw("{").key("name").str(g.name).raw(",").key("inputs").array(inputs, [&](int u) {
      const int c = Model::coordinateOf(u);
      const double limit = model.limits.effort_max[c];
      j.raw("{")
          .key("name")
          .str(u < 3 ? base_inputs[static_cast<size_t>(u)] : joint_names[static_cast<size_t>(c)])
          .raw(",")
          .key("fraction")
          .array(knots, [&](const plan::Knot& k) {
            j.num(u < k.actuator_inputs_size() ? k.actuator_inputs(u) / limit : 0.0);
          });
      j.raw("}");
    });
    j.raw("}");
  });
  const auto& s = plan.statistics();
  j.raw(",").key("statistics").raw("{");
  j.key("status").str(plan::Status_Name(s.status())).raw(",").key("ipopt status").str(s.ipopt_status()).raw(",");
  j.key("iterations").num(s.iterations()).raw(",").key("wall time (s)").num(s.wall_time()).raw(",");
  j.key("CPU time (s)").num(s.cpu_time()).raw(",").key("objective").num(s.objective()).raw(",");
  j.key("constraint violation").num(s.constraint_violation()).raw(",");
  j.key("dynamic consistency (N m)").num(s.dynamic_consistency()).raw(",");
  for (const auto& e : plan.goal_errors().end_effectors()) {
    j.key(e.name() + " position error (m)").num(e.position_error()).raw(",");
  }
  j.key("base position error (m)").num(plan.goal_errors().base_position_error()).raw(",");
  j.key("max |actuator input| / limit").num(plan.actuator_check().max_ratio()).raw(",");
  j.key("final max |joint velocity| (rad/s, m/s)").num(plan.goal_errors().final_max_velocity()).raw(",");
  j.key("balance residual on the tracked reference (N m)").num(s.reference_dynamic_consistency()).raw(",");
  j.key("min self-collision distance (m)").num(plan.collision_check().min_distance()).raw(",");
  j.key("closest collision pair").str(plan.collision_check().closest_pair()).raw(",");
  j.key("worst input").str(plan.actuator_check().worst_input());
  j.raw("},").key("scene").raw("{").key("visuals").array(shapes, [&](const VisualShape& v) {
    j.raw("{").key("link").str(v.link).raw(",").key("type").str(v.type).raw(",").key("size");
    j.array(v.size, [&](double x) { j.num(x); }).raw(",").key("rgba").array(v.rgba, [&](double x) { j.num(x); });
    j.raw("}");
  });
  j.raw(",").key("bones").array(
      bones, [&](const Bone& b) { j.raw("{").key("link").str(b.link).raw(",").key("radius").num(b.radius).raw("}"); });
  // Per configuration: the visual shapes' poses ("frames") and the bones' end points ("bone_frames").
  auto frames = [&](const std::vector<VectorX>& configurations) {
    std::vector<std::vector<std::array<double, 7>>> shape_frames;
    std::vector<std::vector<std::array<double, 6>>> bone_frames;
    for (const VectorX& c : configurations) {
      shape_frames.push_back(shapePoses(model, data, shapes, c));
      bone_frames.push_back(bonePoses(data, bones));
    }
    j.raw(",").key("frames").array(shape_frames, [&](const auto& f) {
      j.array(f, [&](const std::array<double, 7>& p) { j.array(p, [&](double x) { j.num(x); }); });
    });
    j.raw(",").key("bone_frames").array(bone_frames, [&](const auto& f) {
      j.array(f, [&](const std::array<double, 6>& p) { j.array(p, [&](double x) { j.num(x); }); });
    });
  };
  frames(q);
  j.raw("},").key("tracking");
  if (log != nullptr && log->samples_size() > 1) {
    std::vector<VectorX> executed;
    for (const auto& sample : log->samples()) executed.push_back(toVector(sample.q(), n, "tracking sample q"));
    j.raw("{").key("t").array(log->samples(), [&](const controller::TrackingLogSample& x) { j.num(x.t()); });
    j.raw(",").key("end_effectors").array(model.end_effectors, [&](const EndEffector& e) {
      j.array(executed, [&](const VectorX& c) {
        forwardKinematics(model, data, c);
        const Vector3 p = data.frame_pose[static_cast<size_t>(e.frame)].translation();
        j.raw("[").num(p.x()).raw(",").num(p.y()).raw(",").num(p.z()).raw("]");
      });
    });
    frames(executed);
    // The plans that took over (a re-planned run), each from its start to the next one's: the
    // sequence of references the robot was given, one curve per end effector with a gap (null) at
    // each switch.
    if (log->replans_size() > 0) {
      std::vector<double> times;
      std::vector<std::vector<std::optional<Vector3>>> points(model.end_effectors.size());
      for (int r = 0; r < log->replans_size(); ++r) {
        const auto& replan = log->replans(r);
        // None past the run's end (a plan stamped after it never took over).
        const double run_end = log->samples(log->samples_size() - 1).t();
        const double end = r + 1 < log->replans_size() ? std::min(log->replans(r + 1).start(), run_end) : run_end;
        if (replan.start() > end) break;
        for (const auto& knot : replan.knots()) {
          const double t = replan.start() + knot.t();
          if (t > end + 1e-9) break;
          forwardKinematics(model, data, toVector(knot.q(), n, "re-plan knot q"));
          times.push_back(t);
          for (size_t e = 0; e < points.size(); ++e) {
            points[e].push_back(data.frame_pose[static_cast<size_t>(model.end_effectors[e].frame)].translation());
          }
        }
        times.push_back(times.empty() ? replan.start() : times.back());
        for (auto& p : points) p.push_back(std::nullopt);
      }
      j.raw(",").key("replans").raw("{").key("count").num(log->replans_size()).raw(",").key("t");
      j.array(times, [&](double t) { j.num(t); });
      j.raw(",").key("end_effectors").array(points, [&](const std::vector<std::optional<Vector3>>& path) {
        j.array(path, [&](const std::optional<Vector3>& p) {
          if (p) {
            j.raw("[").num(p->x()).raw(",").num(p->y()).raw(",").num(p->z()).raw("]");
          } else {
            j.raw("null");
          }
        });
      });
      j.raw("}");
    }
    j.raw("}");
  } else {
    j.raw("null");
  }
  j.raw(",").key("mcap").raw(mcapRecordsJson(plan, log));
  j.raw("}");
  return j.text();
}

struct ReportOptions {
  std::string plan_path, tracking_path, output, model_path = defaultModelConfigPath();
};

int report(ReportOptions o) {
  const std::string &plan_path = o.plan_path, &tracking_path = o.tracking_path, &model_path = o.model_path;
  std::string& output = o.output;
  if (output.empty()) output = std::filesystem::path(plan_path).replace_extension(".html").string();
  plan::Plan plan;
  readMessage(plan_path, &plan);
  if (plan.knots_size() < 2)
    throw std::runtime_error(plan_path + ": the plan has no trajectory to report (status " +
                             plan::Status_Name(plan.statistics().status()) + ")");
  controller::TrackingLog log;
  if (!tracking_path.empty()) readMessage(tracking_path, &log);
  const Model model = loadModel(model_path);
  const std::string urdf_xml = readFile(modelUrdfPath(model_path));
  const std::string script = readFile(installedDataFile("report/viewer.js", MOMENTUM_REPORT_VIEWER));
  std::string page =
      readFile(installedDataFile("report/template.html", std::string(MOMENTUM_REPORT_DIR) + "/src/template.html"));
  std::ostringstream summary;
  summary << plan::Status_Name(plan.statistics().status()) << ", " << plan.knots_size() << " knots, "
          << plan.statistics().iterations() << " iterations, " << std::fixed << std::setprecision(0)
          << plan.statistics().wall_time() * 1e3 << " ms"
          << (tracking_path.empty() ? "" : "; with the executed motion");
  std::string title;
  for (char c : plan.task_name())
    title += c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
  page = replaceAll(page, "@TITLE@", title);
  page = replaceAll(page, "@SUMMARY@", summary.str());
  page = replaceAll(page, "@DATA@", reportData(model, urdf_xml, plan, tracking_path.empty() ? nullptr : &log));
  page = replaceAll(page, "@SCRIPT@", replaceAll(script, "</script", "<\\/script"));
  std::ofstream(output) << page;
  std::cout << "report: " << output << "\n";
  return kExitOk;
}

}  // namespace

void addReportCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "one self-contained HTML file: the plan's plots and a 3D replay (with the executed motion)");
  cmd->add_option("PLAN", o->plan_path, "the plan (.json, .pbtxt or .pb)")->required();
  cmd->add_option("--tracking", o->tracking_path, "momentum-controller run --log's file: draws the executed motion");
  cmd->add_option("--model", o->model_path, "the robot's model config")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "the page (default: PLAN with .html)");
  setExamples(*cmd, {"momentum report out/reach_single.json --tracking out/reach_single.tracking.json -o reach.html"});
  cmd->callback([o, &exit_code] { exit_code = report(*o); });
}

}  // namespace momentum::cli
