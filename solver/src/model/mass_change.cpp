#include "momentum/model/mass_change.hpp"

#include <cmath>
#include <stdexcept>

#include "momentum/model/mass_properties.hpp"

namespace momentum {

std::string massChangeError(const MassChange& change) {
  if (!(std::isfinite(change.added_mass) && change.added_mass >= 0.0 && change.added_mass <= kMaxAddedMass)) {
    return "added_mass must be in [0, 1000] kg";
  }
  if (!change.shift.allFinite() || change.shift.norm() > kMaxComShift)
    return "the COM shift (x, y, z) must be within 1 m";
  return "";
}

void applyMassChange(Model& model, const MassChange& change) {
  const std::string what = "mass change of '" + change.link + "': ";
  const int f = model.frameIndex(change.link);
  if (f < 0) throw std::invalid_argument(what + "the model has no such link");
  const Frame& frame = model.frames[static_cast<size_t>(f)];
  if (frame.body < model.body_index)
    throw std::invalid_argument(what + "the ball's mass is fixed by the rolling model");
  if (const std::string error = massChangeError(change); !error.empty()) throw std::invalid_argument(what + error);
  Body& body = model.bodies[static_cast<size_t>(frame.body)];
  const Vector3 moved = frame.link_com + frame.placement.linear() * change.shift;
  const double added = change.added_mass;
  // Added at its new place first, then removed from the old: the body's mass never passes through 0.
  addMass(body,
          {frame.link_mass + added, moved, 0.4 * added * kAddedMassRadius * kAddedMassRadius * Matrix3::Identity()});
  addMass(body, {-frame.link_mass, frame.link_com, Matrix3::Zero()});
  model.total_mass += added;
}

}  // namespace momentum
