// `momentum model inspect`: prints the model at one state.
#include <google/protobuf/text_format.h>

#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "momentum/algorithms/centroidal.hpp"
#include "momentum/algorithms/kinematics.hpp"
#include "momentum/common/args.hpp"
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

}  // namespace

int modelInspect(const std::vector<std::string>& args) {
  std::string config_path = defaultModelConfigPath();
  std::vector<double> q_values, qd_values;
  bool have_q = false, have_qd = false, json = false;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--model") {
      config_path = requireValue(args, i, "--model");
    } else if (args[i] == "--q") {
      q_values = parseNumbers(args, i, "--q");
      have_q = true;
    } else if (args[i] == "--qd") {
      qd_values = parseNumbers(args, i, "--qd");
      have_qd = true;
    } else if (args[i] == "--json") {
      json = true;
    } else {
      throw UsageError("model inspect: unknown argument '" + args[i] + "'");
    }
  }
  const Model model = loadModel(config_path);
  const int n = model.nq();
  const VectorX q = have_q ? toVector(q_values, n, "--q") : VectorX::Zero(n);
  const VectorX qd = have_qd ? toVector(qd_values, n, "--qd") : VectorX::Zero(n);

  Data data(model);
  computeCentroidal(model, data, q, qd);

  model::ModelInspection out;
  out.set_model_config(config_path);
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
  if (json) {
    std::cout << toJson(out);
  } else {
    std::string text;
    google::protobuf::TextFormat::PrintToString(out, &text);
    std::cout << text;
  }
  return 0;
}

}  // namespace momentum::cli
