#include "solve_progress_line.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <future>

namespace momentum::cli {

plan::Plan solveWithProgressLine(Planner& planner, const task::Task& task) {
  if (isatty(STDERR_FILENO) == 0) return planner.plan(task);
  SolveProgress progress;
  auto result = std::async(std::launch::async, [&] { return planner.plan(task, nullptr, &progress); });
  const auto start = std::chrono::steady_clock::now();
  while (result.wait_for(std::chrono::milliseconds(200)) != std::future_status::ready) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r%s: iteration %d, objective %.4g, infeasibility %.2g, %.1f s   ", task.name().c_str(),
                 progress.iteration.load(), progress.objective.load(), progress.infeasibility.load(), elapsed);
  }
  std::fputs("\r\033[K", stderr);  // the line cleared: the summary follows on stdout
  return result.get();
}

}  // namespace momentum::cli
