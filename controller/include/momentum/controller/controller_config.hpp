#pragma once
// Reads config/controller.pbtxt: fills the defaults, resolves paths relative to the file and
// rejects bad values with a message naming the field.
#include <string>

#include "momentum/controller_config.pb.h"

namespace momentum::controller {

// Throws FileFormatError (momentum/common/text_proto.hpp) naming the field.
ControllerConfig readControllerConfig(const std::string& path);
// The same checks and defaults for a config built in code (path "" for messages).
void completeControllerConfig(ControllerConfig& config, const std::string& path);

}  // namespace momentum::controller
