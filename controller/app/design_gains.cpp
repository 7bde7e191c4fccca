// `momentum-controller design-gains [--model M] [--rate HZ] [--arm-bandwidth W]`: the default gains,
// as controller-config text to paste into config/controller.pbtxt.
#include <google/protobuf/text_format.h>

#include <iostream>

#include "commands.hpp"
#include "momentum/common/args.hpp"
#include "momentum/controller/gain_design.hpp"
#include "momentum/model/model_loader.hpp"

namespace momentum::controller::app {

int designGains(const std::vector<std::string>& args) {
  std::string model_path = defaultModelConfigPath();
  double rate = 500.0, bandwidth = 60.0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--model") {
      model_path = cli::requireValue(args, i, flag);
    } else if (flag == "--rate") {
      rate = cli::parseNumber(cli::requireValue(args, i, flag), flag);
    } else if (flag == "--arm-bandwidth") {
      bandwidth = cli::parseNumber(cli::requireValue(args, i, flag), flag);
    } else {
      throw cli::UsageError("design-gains: unknown argument '" + flag + "'");
    }
  }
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
  return 0;
}

}  // namespace momentum::controller::app
