#pragma once
// The paper's three experiments as tasks, and goal offsets for warm re-plans and load tests.
#include <algorithm>
#include <string>
#include <vector>

#include "momentum/common/install_paths.hpp"
#include "momentum/common/quantile.hpp"
#include "momentum/common/text_proto.hpp"
#include "momentum/task.pb.h"

namespace momentum::cli {

inline const std::vector<std::string>& experimentNames() {
  static const std::vector<std::string> names = {"reach_single", "reach_double", "base_goal"};
  return names;
}

inline task::Task loadExperiment(const std::string& name) {
  task::Task task;
  readMessage(configDir() + "/tasks/" + name + ".pbtxt", &task);
  return task;
}

// Moves every end-effector goal by (dx, dy, dz) m; a task without one moves its ball goal by (dx, dy).
inline void shiftGoals(task::Task& task, double dx, double dy, double dz) {
  if (task.end_effectors_size() == 0) {
    task.mutable_base()->set_x(task.base().x() + dx);
    task.mutable_base()->set_y(task.base().y() + dy);
    return;
  }
  for (auto& e : *task.mutable_end_effectors()) {
    e.mutable_position()->set_x(e.position().x() + dx);
    e.mutable_position()->set_y(e.position().y() + dy);
    e.mutable_position()->set_z(e.position().z() + dz);
  }
}

using momentum::quantile;

}  // namespace momentum::cli
