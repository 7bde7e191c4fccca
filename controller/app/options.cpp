#include <cmath>
#include <sstream>

#include "commands.hpp"
#include "momentum/common/command_line.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/controller/controller_config.hpp"

namespace momentum::controller::app {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

double listNumber(const std::string& text, const std::string& whole, const char* flag) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw cli::UsageError(std::string(flag) + ": '" + text + "' in '" + whole + "' is not a finite number");
  }
  return v;
}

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
  command.add_option("--mass-error", flags.mass_errors,
                     "model error on the plant only: LINK,ADDED_MASS[,X,Y,Z] (kg; the link's COM moved by X,Y,Z m "
                     "in its frame), e.g. toolR,3 or Link_Body,0,0.02,0,0; repeatable");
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
    const auto v = splitList(push);
    if (v.size() != 5 && v.size() != 6) {
      throw cli::UsageError("--push needs START,DURATION,FX,FY,FZ[,LINK], got '" + push + "'");
    }
    auto* p = sim->add_pushes();
    p->set_start(listNumber(v[0], push, "--push"));
    p->set_duration(listNumber(v[1], push, "--push"));
    p->set_x(listNumber(v[2], push, "--push"));
    p->set_y(listNumber(v[3], push, "--push"));
    p->set_z(listNumber(v[4], push, "--push"));
    p->set_link(v.size() == 6 ? v[5] : "Link_Body");
  }
  for (const auto& error : flags.mass_errors) {
    const auto v = splitList(error);
    if (v.size() != 2 && v.size() != 5) {
      throw cli::UsageError("--mass-error needs LINK,ADDED_MASS[,X,Y,Z], got '" + error + "'");
    }
    auto* e = sim->add_mass_errors();
    e->set_link(v[0]);
    e->set_added_mass(listNumber(v[1], error, "--mass-error"));
    if (v.size() == 5) {
      e->set_x(listNumber(v[2], error, "--mass-error"));
      e->set_y(listNumber(v[3], error, "--mass-error"));
      e->set_z(listNumber(v[4], error, "--mass-error"));
    }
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
