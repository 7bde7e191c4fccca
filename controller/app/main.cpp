// momentum-controller: the 500 Hz tracking controller with its simulated plant (DART).
//   momentum-controller run PLAN_FILE [--log F]     execute one plan in the simulator, print the figures
//   momentum-controller serve [options]             execute the plans momentumd publishes (DDS)
//   momentum-controller design-gains [--model M]    the LQR balance gains and arm gains, as config text
//   momentum-controller bench [options]             controller tick time and the simulation's speed
// options: --config FILE (default config/controller.pbtxt) --plant sim --realtime-factor F
//          --torque-limits --noise POS_STD,VEL_STD --push START,DURATION,FX,FY,FZ[,LINK]
//          --domain D --profile XML
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const std::string usage =
      "usage: momentum-controller run PLAN_FILE [--log FILE] | serve [--duration S] [--reset-each-plan] | design-gains "
      "| bench\n"
      "       [options]\n"
      "options: --config FILE --plant sim --realtime-factor F --torque-limits --noise POS,VEL\n"
      "         --push START,DURATION,FX,FY,FZ[,LINK] --domain D --profile XML\n";
  if (args.empty()) {
    std::cerr << usage;
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (args[0] == "run") return momentum::controller::app::run(rest);
    if (args[0] == "serve") return momentum::controller::app::serve(rest);
    if (args[0] == "design-gains") return momentum::controller::app::designGains(rest);
    if (args[0] == "bench") return momentum::controller::app::bench(rest);
    if (args[0] == "--help" || args[0] == "-h") {
      std::cout << usage;
      return 0;
    }
    if (args[0] == "--version") {
      std::cout << "momentum-controller " << MOMENTUM_VERSION << "\n";
      return 0;
    }
    std::cerr << "momentum-controller: unknown command '" << args[0] << "'\n" << usage;
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "momentum-controller: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "momentum-controller: " << e.what() << "\n";
    return 1;
  }
}
