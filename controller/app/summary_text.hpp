#pragma once
// One line of tracking figures, as `run` prints and the tests read them.
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "momentum/controller/tracking_monitor.hpp"

namespace momentum::controller::app {

inline std::string summaryText(const std::string& name, const TrackingSummary& s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << name << ": " << (s.fallen ? "FALLEN" : "balanced") << ", max lean "
      << s.max_lean * 180.0 / M_PI << " deg, ball (" << std::setprecision(3) << s.final_ball_x << ", " << s.final_ball_y
      << ") m";
  for (size_t i = 0; i < s.rms_error.size(); ++i) {
    out << std::setprecision(2) << ", " << (i < s.end_effector_names.size() ? s.end_effector_names[i] : "ee") << " rms "
        << s.rms_error[i] * 100 << " max " << s.max_error[i] * 100 << " final " << s.final_error[i] * 100 << " cm";
  }
  out << std::setprecision(3) << ", |h| " << s.final_linear_momentum << " kg m/s, " << s.final_angular_momentum
      << " kg m^2/s after " << std::setprecision(2) << s.duration << " s";
  return out.str();
}

}  // namespace momentum::controller::app
