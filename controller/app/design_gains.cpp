// `momentum-controller design-gains [--model M] [--rate HZ] [--arm-bandwidth W]`: the default gains,
// as controller-config text to paste into config/controller.pbtxt.
#include <google/protobuf/text_format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/controller/gain_design.hpp"
#include "momentum/model/model_loader.hpp"

namespace momentum::controller::app {

namespace {

struct DesignGainsOptions {
  std::string model_path = defaultModelConfigPath();
  double rate = 500.0, bandwidth = 60.0;
};

int designGains(const DesignGainsOptions& o) {
  const std::string& model_path = o.model_path;
  const double rate = o.rate, bandwidth = o.bandwidth;
  const Model model = loadModel(model_path);
  ControllerConfig c;
  *c.mutable_balance() = designBalanceGains(model, rate);
  c.mutable_balance()->set_yaw_kp(200);
  c.mutable_balance()->set_yaw_kd(40);
  c.mutable_balance()->set_integral_limit(0.05);
  c.mutable_balance()->set_feed_forward(true);
  c.mutable_arms()->set_bandwidth(bandwidth);
  c.mutable_arms()->set_damping(1.0);
  c.mutable_arms()->set_feed_forward(true);
  // The fixed-gain alternative at the neutral pose, for a controller without per-tick inertia.
  const ArmGains fixed = designArmGains(model, bandwidth);
  *c.mutable_arms()->mutable_kp() = fixed.kp();
  *c.mutable_arms()->mutable_kd() = fixed.kd();
  std::string text;
  google::protobuf::TextFormat::PrintToString(c, &text);
  std::cout << text;
  return cli::kExitOk;
}

}  // namespace

void addDesignGainsCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DesignGainsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "design-gains", "the LQR balance gains and the arm gains, as controller-config text for config/controller.pbtxt");
  cmd->add_option("--model", o->model_path, "the robot's model config")->capture_default_str();
  cmd->add_option("--rate", o->rate, "control rate, Hz")->check(cli::positive())->capture_default_str();
  cmd->add_option("--arm-bandwidth", o->bandwidth, "arm impedance bandwidth, rad/s")
      ->check(cli::positive())
      ->capture_default_str();
  cli::setExamples(*cmd, {"momentum-controller design-gains --rate 500"});
  cmd->callback([o, &exit_code] { exit_code = designGains(*o); });
}

}  // namespace momentum::controller::app
