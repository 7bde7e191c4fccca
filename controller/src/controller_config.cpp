#include "momentum/controller/controller_config.hpp"

#include <cmath>
#include <filesystem>

#include "momentum/common/text_proto.hpp"

namespace momentum::controller {

namespace {

void require(bool ok, const std::string& path, const std::string& message) {
  if (!ok) throw FileFormatError((path.empty() ? std::string("controller config") : path) + ": " + message);
}

void checkAxis(const AxisGains& g, const std::string& path, const std::string& name) {
  for (double v : {g.outer_kp(), g.outer_kd(), g.inner_kp(), g.inner_ki(), g.inner_kd()}) {
    require(std::isfinite(v), path, "balance." + name + " has a gain that is not finite");
  }
  require(g.inner_kp() != 0.0, path, "balance." + name + ".inner_kp must not be 0 (the lean loop must act)");
}

}  // namespace

void completeControllerConfig(ControllerConfig& c, const std::string& path) {
  if (c.rate() == 0.0) c.set_rate(500.0);
  require(c.rate() >= 50.0 && c.rate() <= 5000.0, path, "rate must be in [50, 5000] Hz");
  if (c.fall_lean() == 0.0) c.set_fall_lean(0.5);
  require(c.fall_lean() > 0.0 && c.fall_lean() < 1.5, path, "fall_lean must be in (0, 1.5) rad");
  if (c.settle_time() == 0.0) c.set_settle_time(2.0);
  require(c.settle_time() > 0.0 && c.settle_time() <= 60.0, path, "settle_time must be in (0, 60] s");
  if (c.report_rate() == 0.0) c.set_report_rate(50.0);
  require(c.report_rate() >= 50.0 && c.report_rate() <= c.rate(), path, "report_rate must be in [50, rate] Hz");
  require(c.domain() >= 0 && c.domain() <= 232, path, "domain must be in [0, 232]");
  checkAxis(c.balance().x(), path, "x");
  checkAxis(c.balance().y(), path, "y");
  require(std::isfinite(c.balance().yaw_kp()) && std::isfinite(c.balance().yaw_kd()), path,
          "balance.yaw_kp and yaw_kd must be finite");
  if (c.balance().integral_limit() == 0.0) c.mutable_balance()->set_integral_limit(0.05);
  require(c.balance().integral_limit() > 0.0, path, "balance.integral_limit must be > 0");
  const auto& arms = c.arms();
  require(arms.bandwidth() >= 0.0 && arms.bandwidth() <= 0.5 * 2.0 * M_PI * c.rate() / 10.0, path,
          "arms.bandwidth must be in [0, rate·π/10] rad/s");
  if (arms.bandwidth() == 0.0)
    require(arms.kp_size() > 0 && arms.kd_size() > 0, path, "arms: set bandwidth or kp and kd");
  require(arms.damping() >= 0.0 && arms.damping() <= 5.0, path, "arms.damping must be in [0, 5]");
  auto* sim = c.mutable_simulation();
  if (sim->step() == 0.0) sim->set_step(0.001);
  require(sim->step() > 0.0 && sim->step() <= 1.0 / c.rate(), path, "simulation.step must be in (0, 1/rate] s");
  require(sim->position_noise() >= 0.0 && sim->velocity_noise() >= 0.0, path, "simulation noise must be >= 0");
  for (int i = 0; i < sim->pushes_size(); ++i) {
    const auto& p = sim->pushes(i);
    require(p.duration() > 0.0 && p.start() >= 0.0 && !p.link().empty(), path,
            "simulation.pushes[" + std::to_string(i) + "] needs start >= 0, duration > 0 and a link");
  }
}

ControllerConfig readControllerConfig(const std::string& path) {
  ControllerConfig c;
  readMessage(path, &c);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return p.empty() || std::filesystem::path(p).is_absolute() ? p : (dir / p).string();
  };
  require(!c.model().empty(), path, "model is not set");
  c.set_model(resolve(c.model()));
  c.set_fastdds_profile(resolve(c.fastdds_profile()));
  completeControllerConfig(c, path);
  return c;
}

}  // namespace momentum::controller
