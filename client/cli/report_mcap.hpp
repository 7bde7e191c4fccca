#pragma once
// A plan and its execution as the records of an MCAP file (what Foxglove opens), for the report's
// "Save as MCAP" button, which writes the file in the browser with @mcap/core. Messages are our own
// protobuf messages, serialized: the Plan once at its start on /momentum/plan, each Knot at its
// time on /momentum/plan/knots, each executed TrackingLogSample at its time on
// /momentum/execution, and for a re-planned run each plan that took over (ReplanRecord) at its
// start on /momentum/replans; each schema is the FileDescriptorSet (with its imports) that Foxglove decodes
// protobuf with, named by the message's full name.
#include <string>

#include "momentum/plan.pb.h"
#include "momentum/tracking_log.pb.h"

namespace momentum::cli {

// As JSON: {"start_ns": "<ns since the epoch of t = 0>", "schemas": [{"name", "data" (base64)}],
// "channels": [{"topic", "schema" (index)}], "messages": [[channel, t (s from the start), data (base64)]]}.
// start_ns is the plan's start_time, or 0 when it has none (Foxglove then shows times from 0).
std::string mcapRecordsJson(const plan::Plan& plan, const controller::TrackingLog* log);

}  // namespace momentum::cli
