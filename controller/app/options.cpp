#include <cmath>
#include <sstream>

#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/controller/controller_config.hpp"

namespace momentum::controller::app {

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

double pushNumber(const std::string& text, const std::string& push) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw cli::UsageError("--push: '" + text + "' in '" + push + "' is not a finite number");
  }
  return v;
}

}  // namespace

void addCommonOptions(CLI::App& command, CommonFlags& flags) {
  flags.config_path = configDir() + "/controller.pbtxt";
  command.add_option("--config", flags.config_path, "the controller's config: gains, rates, the plant's options")
      ->capture_default_str();
  command.add_option("--plant", flags.plant, "the plant; only 'sim' (DART) is built in")
      ->check(CLI::IsMember({"sim"}))
      ->capture_default_str();
  command
      .add_option("--realtime-factor", flags.realtime_factor, "plant seconds per wall second (0: as fast as it goes)")
      ->check(cli::nonNegative());
  command.add_flag("--torque-limits,!--no-torque-limits", flags.torque_limits,
                   "clamp the plant's inputs to the URDF's efforts and the base limits (default: the config's)");
  command.add_option("--noise", flags.noise, "sensor noise: POS_STD,VEL_STD (m or rad, m/s or rad/s)")
      ->delimiter(',')
      ->expected(2)
      ->check(cli::nonNegative());
  command.add_option("--push", flags.pushes,
                     "a push on the plant: START,DURATION,FX,FY,FZ[,LINK] (s, s, N; default "
                     "link Link_Body); repeatable");
  command.add_option("--domain", flags.domain, "DDS domain, overrides the config's")->check(cli::wholeNumber(0, 232));
  command.add_option("--profile", flags.profile, "Fast DDS profile (XML), overrides the config's (\"\": none)")
      ->each([&flags](const std::string&) { flags.profile_given = true; });
}

CommonOptions commonOptions(const CommonFlags& flags, double default_realtime_factor) {
  CommonOptions o;
  o.config = readControllerConfig(flags.config_path);
  o.realtime_factor = flags.realtime_factor >= 0.0 ? flags.realtime_factor : default_realtime_factor;
  auto* sim = o.config.mutable_simulation();
  if (flags.torque_limits != 0) sim->set_torque_limits(flags.torque_limits > 0);
  if (flags.noise.size() == 2) {
    sim->set_position_noise(flags.noise[0]);
    sim->set_velocity_noise(flags.noise[1]);
  }
  for (const auto& push : flags.pushes) {
    const auto v = split(push);
    if (v.size() != 5 && v.size() != 6) {
      throw cli::UsageError("--push needs START,DURATION,FX,FY,FZ[,LINK], got '" + push + "'");
    }
    auto* p = sim->add_pushes();
    p->set_start(pushNumber(v[0], push));
    p->set_duration(pushNumber(v[1], push));
    p->set_x(pushNumber(v[2], push));
    p->set_y(pushNumber(v[3], push));
    p->set_z(pushNumber(v[4], push));
    p->set_link(v.size() == 6 ? v[5] : "Link_Body");
  }
  if (flags.domain >= 0) o.config.set_domain(flags.domain);
  if (flags.profile_given) o.config.set_fastdds_profile(flags.profile);
  completeControllerConfig(o.config, "");
  return o;
}

ClosedLoopOptions loopOptions(const CommonOptions& o) {
  ClosedLoopOptions loop;
  loop.rate = o.config.rate();
  loop.settle_time = o.config.settle_time();
  loop.fall_lean = o.config.fall_lean();
  loop.realtime_factor = o.realtime_factor;
  loop.report_period = 1.0 / o.config.report_rate();
  return loop;
}

}  // namespace momentum::controller::app
