#include "uavtrack/recording/ros_point_messages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavtrack/driver/byte_io.hpp"

namespace uavtrack::recording {

using driver::load_le;

namespace {

const MsgField* field_named(const MsgType& t, const std::string& name) {
  for (const MsgField& f : t.fields)
    if (f.name == name) return &f;
  return nullptr;
}

// The element type of the custom message's `points` array, or null.
const MsgType* custom_point_type(const MsgSchema& s) {
  const MsgType* root = s.find(s.root);
  if (root == nullptr) return nullptr;
  const MsgField* points = field_named(*root, "points");
  const MsgField* timebase = field_named(*root, "timebase");
  if (points == nullptr || timebase == nullptr || points->array != 0 ||
      points->builtin != Builtin::none)
    return nullptr;
  return s.find(points->type_name);
}

bool is_number(Builtin b) {
  return b != Builtin::none && b != Builtin::string && b != Builtin::time && b != Builtin::duration;
}

// A numeric field of a point, as a double.
inline double number_at(const std::uint8_t* p, Builtin b) { return builtin_number(p, b); }

inline std::uint8_t byte_value(double v) {
  if (!(v > 0.0)) return 0;  // also NaN
  return v >= 255.0 ? 255 : static_cast<std::uint8_t>(std::lround(v));
}

// base + offset_ns, or false when the offset is not finite or the sum leaves int64: a corrupt
// or hostile time field must not overflow (the point is then dropped as invalid).
bool shifted_ns(std::int64_t base, double offset_ns, std::int64_t& out) {
  if (!(std::abs(offset_ns) < 9.0e18)) return false;
  return !__builtin_add_overflow(base, static_cast<std::int64_t>(std::llround(offset_ns)), &out);
}

void mark_invalid(core::Point& q) { q.x = q.y = q.z = std::numeric_limits<float>::quiet_NaN(); }

}  // namespace

PointMessageKind point_message_kind(const MsgSchema& schema) {
  const MsgType* root = schema.find(schema.root);
  if (root == nullptr) return PointMessageKind::none;
  if (const MsgType* p = custom_point_type(schema);
      p != nullptr && field_named(*p, "x") && field_named(*p, "y") && field_named(*p, "z"))
    return PointMessageKind::livox_custom;
  const MsgField* fields = field_named(*root, "fields");
  const MsgField* data = field_named(*root, "data");
  if (fields != nullptr && data != nullptr && fields->array == 0 && data->array == 0 &&
      field_named(*root, "point_step") && field_named(*root, "width"))
    return PointMessageKind::point_cloud2;
  return PointMessageKind::none;
}

std::string CustomPointLayout::describe() const {
  std::string s = std::to_string(point_size) + "-byte points with x, y, z";
  if (offset_time) s += ", offset_time";
  if (reflectivity) s += ", reflectivity";
  if (tag) s += ", tag";
  if (!offset_time) s += " (no per-point time)";
  if (has_timestep) s += "; timestep after timebase";
  return s;
}

std::optional<CustomPointLayout> custom_point_layout(const MsgSchema& schema, std::string& error) {
  const MsgType* p = custom_point_type(schema);
  if (p == nullptr) {
    error = schema.root + ": no 'timebase' and 'points[]' of a point type";
    return std::nullopt;
  }
  if (!p->fixed_size) {
    error = p->name + ": a point has no fixed size (a string or variable array in it)";
    return std::nullopt;
  }
  CustomPointLayout l;
  l.point_size = *p->fixed_size;
  const auto slot = [&](const char* name, bool required,
                        std::optional<PointFieldSlot>& out) -> bool {
    const MsgField* f = field_named(*p, name);
    if (f == nullptr) {
      if (required) error = p->name + ": no field '" + name + "'";
      return !required;
    }
    if (f->array >= 0 || !is_number(f->builtin)) {
      error = p->name + "." + name + ": expected a number, found " + to_string(f->builtin) +
              (f->array >= 0 ? " array" : "");
      return false;
    }
    out = PointFieldSlot{*schema.offset_of(*p, name), f->builtin};
    return true;
  };
  std::optional<PointFieldSlot> x, y, z;
  if (!slot("x", true, x) || !slot("y", true, y) || !slot("z", true, z) ||
      !slot("offset_time", false, l.offset_time) || !slot("reflectivity", false, l.reflectivity) ||
      !slot("tag", false, l.tag))
    return std::nullopt;
  l.x = *x;
  l.y = *y;
  l.z = *z;
  l.has_timestep = field_named(schema.root_type(), "timestep") != nullptr;
  return l;
}

bool read_custom_msg(const MsgSchema& schema, const CustomPointLayout& l,
                     std::span<const std::uint8_t> message, std::vector<core::Point>& out,
                     DecodedPoints& info, std::string& error) {
  MsgValue v;
  if (!decode_message(schema, message, v, error)) return false;
  const MsgValue* timebase = v.get("timebase");
  const MsgValue* points = v.get("points");
  if (timebase == nullptr || points == nullptr) {
    error = "no timebase or points";
    return false;
  }
  info.base_ns = timebase->integer();
  if (const MsgValue* h = v.get("header"))
    if (const MsgValue* st = h->get("stamp")) info.stamp_ns = st->time_ns();
  info.per_point_time = l.offset_time.has_value();
  info.time_note = info.per_point_time ? "timebase + offset_time" : "timebase only";
  const std::size_t n = points->count;
  const std::uint8_t* p = points->bytes.data();
  const std::size_t first = out.size();
  out.resize(first + n);
  core::Point* dst = out.data() + first;
  const bool fast = l.x.type == Builtin::float32 && l.y.type == Builtin::float32 &&
                    l.z.type == Builtin::float32 &&
                    (!l.offset_time || l.offset_time->type == Builtin::uint32) &&
                    (!l.reflectivity || l.reflectivity->type == Builtin::uint8) &&
                    (!l.tag || l.tag->type == Builtin::uint8);
  if (fast) {
    // The layouts livox_ros_driver writes: float32 coordinates, uint32 offset, uint8 bytes.
    for (std::size_t i = 0; i < n; ++i, p += l.point_size) {
      core::Point& q = dst[i];
      q.x = load_le<float>(p + l.x.offset);
      q.y = load_le<float>(p + l.y.offset);
      q.z = load_le<float>(p + l.z.offset);
      q.reflectivity = l.reflectivity ? p[l.reflectivity->offset] : 0;
      q.tag = l.tag ? p[l.tag->offset] : 0;
      const std::int64_t offset =
          l.offset_time ? std::int64_t{load_le<std::uint32_t>(p + l.offset_time->offset)} : 0;
      if (__builtin_add_overflow(info.base_ns, offset, &q.t_ns)) {
        q.t_ns = info.base_ns;
        mark_invalid(q);
      }
    }
    return true;
  }
  for (std::size_t i = 0; i < n; ++i, p += l.point_size) {
    core::Point& q = dst[i];
    q.x = static_cast<float>(number_at(p + l.x.offset, l.x.type));
    q.y = static_cast<float>(number_at(p + l.y.offset, l.y.type));
    q.z = static_cast<float>(number_at(p + l.z.offset, l.z.type));
    q.reflectivity = l.reflectivity
                         ? byte_value(number_at(p + l.reflectivity->offset, l.reflectivity->type))
                         : 0;
    q.tag = l.tag ? byte_value(number_at(p + l.tag->offset, l.tag->type)) : 0;
    const double offset =
        l.offset_time ? number_at(p + l.offset_time->offset, l.offset_time->type) : 0.0;
    if (!shifted_ns(info.base_ns, offset, q.t_ns)) {
      q.t_ns = info.base_ns;
      mark_invalid(q);
    }
  }
  return true;
}

namespace {

// PointField.datatype (sensor_msgs/PointField constants) to a builtin.
Builtin point_field_builtin(std::int64_t datatype) {
  switch (datatype) {
    case 1:
      return Builtin::int8;
    case 2:
      return Builtin::uint8;
    case 3:
      return Builtin::int16;
    case 4:
      return Builtin::uint16;
    case 5:
      return Builtin::int32;
    case 6:
      return Builtin::uint32;
    case 7:
      return Builtin::float32;
    case 8:
      return Builtin::float64;
    default:
      return Builtin::none;
  }
}

struct CloudField {
  std::string name;
  std::size_t offset = 0;
  Builtin type = Builtin::none;
};

}  // namespace

bool read_point_cloud2(const MsgSchema& schema, std::span<const std::uint8_t> message,
                       std::vector<core::Point>& out, DecodedPoints& info, std::string& error) {
  MsgValue v;
  if (!decode_message(schema, message, v, error)) return false;
  const MsgValue* fields = v.get("fields");
  const MsgValue* data = v.get("data");
  const MsgValue* step = v.get("point_step");
  const MsgValue* width = v.get("width");
  const MsgValue* height = v.get("height");
  if (fields == nullptr || data == nullptr || step == nullptr || width == nullptr) {
    error = "no fields, data, point_step or width";
    return false;
  }
  if (const MsgValue* h = v.get("header"))
    if (const MsgValue* st = h->get("stamp")) info.stamp_ns = st->time_ns();
  info.base_ns = info.stamp_ns;
  if (const MsgValue* big = v.get("is_bigendian"); big != nullptr && big->integer() != 0) {
    error = "a big-endian cloud (is_bigendian is set): not supported";
    return false;
  }
  std::vector<CloudField> declared;
  for (const MsgValue& f : fields->children) {
    const MsgValue* name = f.get("name");
    const MsgValue* offset = f.get("offset");
    const MsgValue* datatype = f.get("datatype");
    if (name == nullptr || offset == nullptr || datatype == nullptr) continue;
    declared.push_back({name->text(), static_cast<std::size_t>(offset->integer()),
                        point_field_builtin(datatype->integer())});
  }
  const auto find = [&](std::initializer_list<const char*> names) -> const CloudField* {
    for (const char* n : names)
      for (const CloudField& f : declared)
        if (f.name == n && f.type != Builtin::none) return &f;
    return nullptr;
  };
  const CloudField* x = find({"x"});
  const CloudField* y = find({"y"});
  const CloudField* z = find({"z"});
  if (x == nullptr || y == nullptr || z == nullptr) {
    error = "the cloud declares no numeric x, y and z fields";
    return false;
  }
  const CloudField* intensity = find({"intensity", "reflectivity"});
  const CloudField* tag = find({"tag"});
  const CloudField* time = find({"timestamp", "time", "t", "offset_time", "time_stamp"});
  const auto point_step = static_cast<std::size_t>(step->integer());
  const std::size_t count = static_cast<std::size_t>(width->integer()) *
                            static_cast<std::size_t>(height ? height->integer() : 1);
  std::size_t needed = 0;
  for (const CloudField* f : {x, y, z, intensity, tag, time})
    if (f != nullptr) needed = std::max(needed, f->offset + builtin_size(f->type));
  if (point_step < needed) {
    error = "point_step " + std::to_string(point_step) + " is shorter than the fields (" +
            std::to_string(needed) + " bytes)";
    return false;
  }
  if (count > 0 && data->bytes.size() / point_step < count) {
    error = "data holds " + std::to_string(data->bytes.size()) + " bytes, " +
            std::to_string(count) + " points of " + std::to_string(point_step) + " need more";
    return false;
  }
  // Per-point time: absolute (seconds or ns, within 10 s of the stamp) or relative to the stamp
  // (integers in ns, floats in seconds), decided on the first point.
  enum class TimeUse { none, absolute_s, absolute_ns, relative_s, relative_ns } use = TimeUse::none;
  const std::uint8_t* base = data->bytes.data();
  if (time != nullptr && count > 0) {
    const double t0 = number_at(base + time->offset, time->type);
    const double stamp = static_cast<double>(info.stamp_ns);
    const bool is_float = time->type == Builtin::float32 || time->type == Builtin::float64;
    // A cloud's first point lies within a second or so of its stamp.
    if (std::abs(t0 - stamp * 1e-9) < 10.0 && is_float)
      use = TimeUse::absolute_s;
    else if (std::abs(t0 - stamp) < 1e10)
      use = TimeUse::absolute_ns;
    else
      use = is_float && time->name != "offset_time" ? TimeUse::relative_s : TimeUse::relative_ns;
    static constexpr const char* kNotes[] = {"", "absolute seconds", "absolute ns",
                                             "seconds from the stamp", "ns from the stamp"};
    info.time_note = "field '" + time->name + "' (" + to_string(time->type) + ", " +
                     kNotes[static_cast<int>(use)] + ")";
  } else {
    info.time_note = "header.stamp only";
  }
  info.per_point_time = use != TimeUse::none;
  const std::size_t first = out.size();
  out.resize(first + count);
  const double stamp_s = static_cast<double>(info.stamp_ns) * 1e-9;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* p = base + i * point_step;
    core::Point& q = out[first + i];
    q.x = static_cast<float>(number_at(p + x->offset, x->type));
    q.y = static_cast<float>(number_at(p + y->offset, y->type));
    q.z = static_cast<float>(number_at(p + z->offset, z->type));
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) mark_invalid(q);
    q.reflectivity = intensity ? byte_value(number_at(p + intensity->offset, intensity->type)) : 0;
    q.tag = tag ? byte_value(number_at(p + tag->offset, tag->type)) : 0;
    q.t_ns = info.stamp_ns;
    if (use != TimeUse::none) {
      const double t = number_at(p + time->offset, time->type);
      bool ok = true;
      switch (use) {
        case TimeUse::absolute_s:
          // Split so that the whole seconds do not eat the float64's precision of the fraction.
          ok = shifted_ns(info.stamp_ns, (t - stamp_s) * 1e9, q.t_ns);
          break;
        case TimeUse::absolute_ns:
          ok = shifted_ns(0, t, q.t_ns);
          break;
        case TimeUse::relative_s:
          ok = shifted_ns(info.stamp_ns, t * 1e9, q.t_ns);
          break;
        case TimeUse::relative_ns:
          ok = shifted_ns(info.stamp_ns, t, q.t_ns);
          break;
        case TimeUse::none:
          break;
      }
      if (!ok) {
        q.t_ns = info.stamp_ns;
        mark_invalid(q);
      }
    }
  }
  return true;
}

}  // namespace uavtrack::recording
