#include "momentum/transport/ros_markers.hpp"

#include "ros_plan_support.hpp"

namespace momentum::transport {
namespace {

namespace vm = visualization_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;

constexpr int kLineStrip = 4, kSphere = 2;  // Marker.type
constexpr int kAdd = 0, kDeleteAll = 3;     // Marker.action
constexpr double kLineWidth = 0.01;         // m
constexpr double kGoalDiameter = 0.05;      // m

gm::Point_ point(double x, double y, double z) {
  gm::Point_ p;
  p.x(x);
  p.y(y);
  p.z(z);
  return p;
}

vm::Marker_ marker(const plan::Plan& p, int id, int type, float r, float g, float b) {
  vm::Marker_ m;
  m.header().frame_id("world");
  m.header().stamp(stampOf(p));
  m.ns(kPlanMarkerNamespace);
  m.id(id);
  m.type(type);
  m.action(kAdd);
  m.pose().orientation().w(1.0);  // points are in the header's frame
  m.color().r(r);
  m.color().g(g);
  m.color().b(b);
  m.color().a(1.0f);
  if (type == kLineStrip) {
    m.scale().x(kLineWidth);
  } else {
    m.scale().x(kGoalDiameter);
    m.scale().y(kGoalDiameter);
    m.scale().z(kGoalDiameter);
  }
  return m;
}

// Distinct colours for the end effectors' paths and their goals.
constexpr float kPalette[][3] = {{0.9f, 0.3f, 0.1f}, {0.1f, 0.5f, 0.9f}, {0.2f, 0.7f, 0.3f}, {0.7f, 0.3f, 0.8f}};

}  // namespace

vm::MarkerArray_ toPlanMarkers(const plan::Plan& p, const Model& model) {
  requireModelsPlan(p, model);
  vm::MarkerArray_ out;
  vm::Marker_ clear;
  clear.header().frame_id("world");
  clear.ns(kPlanMarkerNamespace);
  clear.action(kDeleteAll);
  out.markers().push_back(std::move(clear));

  const int effectors = p.end_effector_names_size();
  for (int e = 0; e < effectors; ++e) {
    const float* c = kPalette[e % 4];
    vm::Marker_ path = marker(p, 1 + e, kLineStrip, c[0], c[1], c[2]);
    for (const auto& k : p.knots()) {
      if (k.end_effectors_size() != effectors) {
        throw std::invalid_argument("a knot of the plan does not have " + std::to_string(effectors) +
                                    " end-effector poses");
      }
      const auto& pos = k.end_effectors(e).position();
      path.points().push_back(point(pos.x(), pos.y(), pos.z()));
    }
    out.markers().push_back(std::move(path));
  }
  vm::Marker_ ball = marker(p, 20, kLineStrip, 0.5f, 0.5f, 0.5f);
  vm::Marker_ com = marker(p, 21, kLineStrip, 0.9f, 0.8f, 0.1f);
  for (const auto& k : p.knots()) {
    ball.points().push_back(point(k.q(0), k.q(1), model.ball_radius));
    com.points().push_back(point(k.com().x(), k.com().y(), k.com().z()));
  }
  out.markers().push_back(std::move(ball));
  out.markers().push_back(std::move(com));

  int id = 30;
  for (const auto& goal : p.task().end_effectors()) {
    int e = 0;
    while (e < effectors && p.end_effector_names(e) != goal.name()) ++e;
    const float* c = kPalette[e % 4];
    vm::Marker_ m = marker(p, id++, kSphere, c[0], c[1], c[2]);
    m.pose().position(point(goal.position().x(), goal.position().y(), goal.position().z()));
    out.markers().push_back(std::move(m));
  }
  const auto& base = p.task().base();
  if (base.weight_x() > 0.0 || base.weight_y() > 0.0) {  // a goal (defaults fill the message in)
    vm::Marker_ m = marker(p, id++, kSphere, 0.5f, 0.5f, 0.5f);
    m.pose().position(point(base.x(), base.y(), model.ball_radius));
    out.markers().push_back(std::move(m));
  }
  return out;
}

}  // namespace momentum::transport
