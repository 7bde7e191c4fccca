#pragma once
// Where a Momentum binary finds the data it ships with (task, model and daemon configs, the URDF,
// the Fast DDS profiles, the report viewer), so that an installed tree can be moved anywhere:
//   1. $MOMENTUM_CONFIG_DIR, when set (the config directory only);
//   2. beside the binary, as `cmake --install` lays it out: <prefix>/bin/<binary> and
//      <prefix>/share/momentum/{config,report};
//   3. the checkout it was built from (a binary run from its build tree).
#include <string>

namespace momentum {

// The config directory (holds momentumd.pbtxt, controller.pbtxt, ballbot/, tasks/, fastdds/).
std::string configDir();

// <prefix>/share/momentum/<relative> of an installed binary when it exists, else build_tree_path.
std::string installedDataFile(const std::string& relative, const std::string& build_tree_path);

}  // namespace momentum
