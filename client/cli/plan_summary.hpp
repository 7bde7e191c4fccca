#pragma once
#include <string>

#include "momentum/plan.pb.h"

namespace momentum::cli {

// One line: status, iterations, time, final goal errors.
std::string planSummary(const plan::Plan& plan);

}  // namespace momentum::cli
