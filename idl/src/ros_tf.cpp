#include "momentum/transport/ros_tf.hpp"

namespace momentum::transport {

geometry_msgs::msg::dds_::Transform_ toRosTransform(const Vector3& translation, const Eigen::Quaterniond& rotation) {
  geometry_msgs::msg::dds_::Transform_ t;
  t.translation().x(translation.x());
  t.translation().y(translation.y());
  t.translation().z(translation.z());
  t.rotation().x(rotation.x());
  t.rotation().y(rotation.y());
  t.rotation().z(rotation.z());
  t.rotation().w(rotation.w());
  return t;
}

void fillTransforms(const Model& model, const Data& data, bool fixed_joints, RosStamp stamp,
                    tf2_msgs::msg::dds_::TFMessage_* out) {
  size_t n = 0;
  for (size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& frame = model.frames[f];
    const int parent = frame.parent_link.empty() ? -1 : model.frameIndex(frame.parent_link);
    // Across a fixed joint both links ride on one body of the model.
    const bool fixed = parent >= 0 && model.frames[static_cast<size_t>(parent)].body == frame.body;
    if (fixed != fixed_joints) continue;
    const Eigen::Isometry3d relative =
        parent < 0 ? data.frame_pose[f] : data.frame_pose[static_cast<size_t>(parent)].inverse() * data.frame_pose[f];
    if (out->transforms().size() <= n) out->transforms().emplace_back();
    auto& t = out->transforms()[n++];
    t.header().stamp().sec(stamp.sec);
    t.header().stamp().nanosec(stamp.nanosec);
    t.header().frame_id(parent < 0 ? "world" : frame.parent_link);
    t.child_frame_id(frame.name);
    t.transform(toRosTransform(relative.translation(), Eigen::Quaterniond(relative.linear())));
  }
  out->transforms().resize(n);
}

}  // namespace momentum::transport
