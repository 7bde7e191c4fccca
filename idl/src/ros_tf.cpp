#include "momentum/transport/ros_tf.hpp"

namespace momentum::transport {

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
    const Vector3 p = relative.translation();
    const Eigen::Quaterniond r(relative.linear());
    t.transform().translation().x(p.x());
    t.transform().translation().y(p.y());
    t.transform().translation().z(p.z());
    t.transform().rotation().x(r.x());
    t.transform().rotation().y(r.y());
    t.transform().rotation().z(r.z());
    t.transform().rotation().w(r.w());
  }
  out->transforms().resize(n);
}

}  // namespace momentum::transport
