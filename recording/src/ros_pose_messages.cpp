#include "uavtrack/recording/ros_pose_messages.hpp"

#include <functional>

#include "uavtrack/recording/ros_message_value.hpp"

namespace uavtrack::recording {

namespace {

// The point and quaternion of a Pose-like value: (position, orientation) or (translation,
// rotation), each with x, y, z (and w).
bool pose_of(const MsgValue& v, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  const MsgValue* pos = v.get("position");
  const MsgValue* rot = v.get("orientation");
  if (pos == nullptr || rot == nullptr) {
    pos = v.get("translation");
    rot = v.get("rotation");
  }
  if (pos == nullptr || rot == nullptr) return false;
  const MsgValue *x = pos->get("x"), *y = pos->get("y"), *z = pos->get("z");
  const MsgValue *qx = rot->get("x"), *qy = rot->get("y"), *qz = rot->get("z"), *qw = rot->get("w");
  if (!x || !y || !z || !qx || !qy || !qz || !qw) return false;
  p = {x->number(), y->number(), z->number()};
  q = Eigen::Quaterniond(qw->number(), qx->number(), qy->number(), qz->number());
  return true;
}

// Depth first: the first value that is a pose.
const MsgValue* find_pose(const MsgValue& v) {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  if (!v.is_array && v.type != nullptr && pose_of(v, p, q)) return &v;
  if (v.is_array) return nullptr;
  for (const MsgValue& c : v.children)
    if (const MsgValue* f = find_pose(c)) return f;
  return nullptr;
}

bool type_has_pose(const MsgSchema& s, const MsgType& t, int depth) {
  if (depth > 8) return false;
  const auto has = [&](const char* a) {
    for (const MsgField& f : t.fields)
      if (f.name == a && f.array < 0 && f.builtin == Builtin::none) return true;
    return false;
  };
  if ((has("position") && has("orientation")) || (has("translation") && has("rotation")))
    return true;
  for (const MsgField& f : t.fields) {
    if (f.builtin != Builtin::none || f.array >= 0) continue;
    if (const MsgType* c = s.find(f.type_name); c != nullptr && type_has_pose(s, *c, depth + 1))
      return true;
  }
  return false;
}

}  // namespace

bool has_pose(const MsgSchema& schema) {
  const MsgType* root = schema.find(schema.root);
  return root != nullptr && type_has_pose(schema, *root, 0);
}

bool read_pose(const MsgSchema& schema, std::span<const std::uint8_t> message, StampedPose& out,
               std::string& error) {
  MsgValue v;
  if (!decode_message(schema, message, v, error)) return false;
  const MsgValue* pose = find_pose(v);
  if (pose == nullptr || !pose_of(*pose, out.position, out.orientation)) {
    error = schema.root + ": no pose (position and orientation) in the message";
    return false;
  }
  out.stamp_ns = 0;
  if (const MsgValue* h = v.get("header"))
    if (const MsgValue* st = h->get("stamp")) out.stamp_ns = st->time_ns();
  return true;
}

}  // namespace uavtrack::recording
