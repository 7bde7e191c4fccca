#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "momentum/common/args.hpp"
#include "momentum/common/install_paths.hpp"
#include "momentum/controller/controller_config.hpp"

namespace momentum::controller::app {

namespace {

using cli::parseNumber;

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

std::string value(const std::vector<std::string>& args, size_t& i) { return cli::requireValue(args, i, args[i]); }

}  // namespace

CommonOptions defaultOptions(const std::vector<std::string>& args) {
  std::string path = configDir() + "/controller.pbtxt";
  for (size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--config") path = args[i + 1];
  }
  CommonOptions o;
  o.config = readControllerConfig(path);
  return o;
}

bool commonOption(const std::vector<std::string>& args, size_t& i, CommonOptions& o) {
  const std::string& a = args[i];
  auto* sim = o.config.mutable_simulation();
  if (a == "--config") {
    value(args, i);  // read by defaultOptions
  } else if (a == "--plant") {
    if (value(args, i) != "sim") throw std::invalid_argument("--plant: only 'sim' (DART) is built in");
  } else if (a == "--realtime-factor") {
    o.realtime_factor = parseNumber(value(args, i), a);
    if (o.realtime_factor < 0.0) throw std::invalid_argument("--realtime-factor must be >= 0 (0: as fast as possible)");
  } else if (a == "--torque-limits") {
    sim->set_torque_limits(true);
  } else if (a == "--noise") {
    const auto v = split(value(args, i));
    if (v.size() != 2) throw std::invalid_argument("--noise needs POS_STD,VEL_STD");
    sim->set_position_noise(parseNumber(v[0], a));
    sim->set_velocity_noise(parseNumber(v[1], a));
  } else if (a == "--push") {
    const auto v = split(value(args, i));
    if (v.size() != 5 && v.size() != 6) throw std::invalid_argument("--push needs START,DURATION,FX,FY,FZ[,LINK]");
    auto* p = sim->add_pushes();
    p->set_start(parseNumber(v[0], a));
    p->set_duration(parseNumber(v[1], a));
    p->set_x(parseNumber(v[2], a));
    p->set_y(parseNumber(v[3], a));
    p->set_z(parseNumber(v[4], a));
    p->set_link(v.size() == 6 ? v[5] : "Link_Body");
  } else if (a == "--domain") {
    o.config.set_domain(cli::parseInteger(value(args, i), a, 0, 232));
  } else if (a == "--profile") {
    o.config.set_fastdds_profile(value(args, i));
  } else {
    return false;
  }
  completeControllerConfig(o.config, "");
  return true;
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
