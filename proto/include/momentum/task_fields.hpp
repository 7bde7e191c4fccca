#pragma once
// Reading task fields whose meaning is more than their value: the one place that reads the
// deprecated `knots` (the number of intervals under its old name).
#include "momentum/task.pb.h"

namespace momentum::task {

// The horizon's number of intervals N: `intervals`, or the deprecated `knots` when only it is set.
inline int horizonIntervals(const Task& task) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  return task.intervals() != 0 ? task.intervals() : task.knots();
#pragma GCC diagnostic pop
}

// The deprecated `knots`, for the checks that name it.
inline int deprecatedKnots(const Task& task) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  return task.knots();
#pragma GCC diagnostic pop
}

inline void clearDeprecatedKnots(Task* task) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  task->clear_knots();
#pragma GCC diagnostic pop
}

}  // namespace momentum::task
