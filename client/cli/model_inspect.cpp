// `momentum model inspect`: prints the model at one state.
#include <google/protobuf/text_format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/geometry_proto.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/model/model_loader.hpp"
#include "momentum/model_inspection.pb.h"

namespace momentum::cli {
namespace {

VectorX toVector(const std::vector<double>& values, int n, const std::string& flag) {
  if (static_cast<int>(values.size()) != n) {
    throw UsageError(flag + " needs " + std::to_string(n) + " numbers, got " + std::to_string(values.size()));
  }
  return Eigen::Map<const VectorX>(values.data(), n);
}

struct InspectOptions {
  std::string config_path = defaultModelConfigPath();
  std::vector<double> q_values, qd_values;
  bool json = false;
};

int modelInspect(const InspectOptions& o) {
  const Model model = loadModel(o.config_path);
  const int n = model.nq();
  const VectorX q = o.q_values.empty() ? VectorX::Zero(n) : toVector(o.q_values, n, "--q");
  const VectorX qd = o.qd_values.empty() ? VectorX::Zero(n) : toVector(o.qd_values, n, "--qd");

  Data data(model);
  computeCentroidal(model, data, q, qd);

  model::ModelInspection out;
  out.set_model_config(o.config_path);
  for (const auto& name : model.jointNames()) out.add_joint_names(name);
  for (int k = 0; k < n; ++k) {
    out.add_q(q[k]);
    out.add_qd(qd[k]);
  }
  out.set_total_mass(data.mass);
  toProto(data.com, out.mutable_center_of_mass());
  toProto(data.momentum.head<3>(), out.mutable_linear_momentum());
  toProto(data.momentum.tail<3>(), out.mutable_angular_momentum_about_com());
  for (const auto& ee : model.end_effectors) {
    auto* pose = out.add_end_effectors();
    pose->set_name(ee.name);
    pose->set_frame(model.frames[static_cast<size_t>(ee.frame)].name);
    toProto(data.frame_pose[static_cast<size_t>(ee.frame)].translation(), pose->mutable_position());
    toProto(frameQuaternion(data, ee.frame), pose->mutable_orientation());
  }
  const Limits& lim = model.limits;
  for (int k = 0; k < n; ++k) {
    auto* l = out.add_joint_limits();
    l->set_joint(model.joints[static_cast<size_t>(k)].name);
    if (std::isfinite(lim.q_lower[k])) l->set_lower(lim.q_lower[k]);
    if (std::isfinite(lim.q_upper[k])) l->set_upper(lim.q_upper[k]);
    if (std::isfinite(lim.qd_max[k])) l->set_velocity(lim.qd_max[k]);
    if (std::isfinite(lim.qdd_max[k])) l->set_acceleration(lim.qdd_max[k]);
    if (std::isfinite(lim.effort_max[k])) l->set_effort(lim.effort_max[k]);
  }
  if (o.json) {
    std::cout << toJson(out);
  } else {
    std::string text;
    google::protobuf::TextFormat::PrintToString(out, &text);
    std::cout << text;
  }
  return 0;
}

}  // namespace

void addModelCommand(CLI::App& app, int& exit_code) {
  CLI::App* model = app.add_subcommand("model", "the robot model");
  model->require_subcommand(1);
  auto o = std::make_shared<InspectOptions>();
  CLI::App* cmd = model->add_subcommand(
      "inspect", "the model at a state: joints, mass, COM, centroidal momentum, end-effector poses, limits");
  cmd->add_option("--model", o->config_path, "the robot's model config")->capture_default_str();
  cmd->add_option("--q", o->q_values, "the 19 coordinates (m, rad; spaces or commas between them); default 0")
      ->delimiter(',')
      ->check(number());
  cmd->add_option("--qd", o->qd_values, "their 19 rates (m/s, rad/s); default 0")->delimiter(',')->check(number());
  cmd->add_flag("--json", o->json, "JSON instead of protobuf text");
  setExamples(*cmd,
              {"momentum model inspect --json", "momentum model inspect --q 0.5,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0"});
  cmd->callback([o, &exit_code] { exit_code = modelInspect(*o); });
}

}  // namespace momentum::cli
