#pragma once
// Turns a task file's message into a PlanningProblem, or names what is wrong with it.
#include <string>
#include <variant>

#include "momentum/model/model.hpp"
#include "momentum/nlp/problem.hpp"
#include "momentum/task.pb.h"

namespace momentum {

inline constexpr int kMinIntervals = 2;
inline constexpr int kMaxIntervals = 1000;
inline constexpr double kMaxWeight = 1e8;

// The task with every unset (zero) optional field given its default (TaskDefaults), and the
// deprecated `knots` moved to `intervals`; the warnings it gives are appended to `warnings`.
// Invalid values are left for validateTask to name.
task::Task applyTaskDefaults(task::Task task, std::vector<std::string>* warnings = nullptr);

// Either the problem, or a one-line reason the task is invalid (defaults applied first).
std::variant<PlanningProblem, std::string> validateTask(const Model& model, const task::Task& task);

}  // namespace momentum
