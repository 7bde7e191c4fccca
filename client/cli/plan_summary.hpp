#pragma once
#include <string>

#include "momentum/plan.pb.h"

namespace momentum::cli {

// One line: status, iterations, time, final goal errors and the plan's physics checks.
std::string planSummary(const plan::Plan& plan);
// The same figures as one JSON object (the plan without its knots and task, protobuf's JSON with
// the proto field names), for scripts: `momentum plan --json`, `momentum submit --json`.
std::string planSummaryJson(const plan::Plan& plan);

}  // namespace momentum::cli
