#include "uavtrack/recording/ros_message_value.hpp"

#include "uavtrack/driver/byte_io.hpp"

namespace uavtrack::recording {

using driver::load_le;

const MsgValue* MsgValue::get(std::string_view name) const {
  if (is_array) return nullptr;
  for (const MsgValue& c : children)
    if (c.field != nullptr && c.field->name == name) return &c;
  return nullptr;
}

double builtin_number(const std::uint8_t* p, Builtin b) {
  switch (b) {
    case Builtin::float32:
      return load_le<float>(p);
    case Builtin::float64:
      return load_le<double>(p);
    case Builtin::bool_:
    case Builtin::uint8:
      return *p;
    case Builtin::int8:
      return static_cast<std::int8_t>(*p);
    case Builtin::int16:
      return load_le<std::int16_t>(p);
    case Builtin::uint16:
      return load_le<std::uint16_t>(p);
    case Builtin::int32:
      return load_le<std::int32_t>(p);
    case Builtin::uint32:
      return load_le<std::uint32_t>(p);
    case Builtin::int64:
      return static_cast<double>(load_le<std::int64_t>(p));
    case Builtin::uint64:
      return static_cast<double>(load_le<std::uint64_t>(p));
    default:
      return 0.0;
  }
}

double MsgValue::number() const {
  if (builtin == Builtin::time || builtin == Builtin::duration)
    return static_cast<double>(time_ns());
  return builtin_number(bytes.data(), builtin);
}

std::int64_t MsgValue::integer() const {
  const std::uint8_t* p = bytes.data();
  switch (builtin) {
    case Builtin::int64:
      return load_le<std::int64_t>(p);
    case Builtin::uint64:
      return static_cast<std::int64_t>(load_le<std::uint64_t>(p));
    case Builtin::time:
    case Builtin::duration:
      return time_ns();
    default:
      return static_cast<std::int64_t>(builtin_number(p, builtin));  // exact below 2^53
  }
}

std::string MsgValue::text() const {
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

std::int64_t MsgValue::time_ns() const {
  if (bytes.size() < 8) return 0;
  if (builtin == Builtin::duration)
    return std::int64_t{load_le<std::int32_t>(bytes.data())} * 1'000'000'000 +
           load_le<std::int32_t>(bytes.data() + 4);
  return std::int64_t{load_le<std::uint32_t>(bytes.data())} * 1'000'000'000 +
         load_le<std::uint32_t>(bytes.data() + 4);
}

namespace {

class Walker {
 public:
  Walker(const MsgSchema& s, std::span<const std::uint8_t> b) : s_(s), b_(b) {}

  bool message(const MsgType& t, MsgValue& out) {
    out.type = &t;
    const std::size_t start = at_;
    out.children.resize(t.fields.size());
    for (std::size_t i = 0; i < t.fields.size(); ++i)
      if (!field(t, t.fields[i], out.children[i])) return false;
    out.bytes = b_.subspan(start, at_ - start);
    return true;
  }

  std::string error;

 private:
  bool take(std::size_t n, std::span<const std::uint8_t>& out, const std::string& what) {
    if (n > b_.size() - at_) {
      error = what + " at byte " + std::to_string(at_) + ": needs " + std::to_string(n) +
              " bytes, the message has " + std::to_string(b_.size() - at_) + " left";
      return false;
    }
    out = b_.subspan(at_, n);
    at_ += n;
    return true;
  }

  bool length(std::uint32_t& n, const std::string& what) {
    std::span<const std::uint8_t> raw;
    if (!take(4, raw, what + " (length)")) return false;
    n = load_le<std::uint32_t>(raw.data());
    return true;
  }

  // One non-array value of the field's type.
  bool single(const MsgType& owner, const MsgField& f, MsgValue& out) {
    const std::string what = owner.name + "." + f.name;
    out.field = &f;
    out.builtin = f.builtin;
    if (f.builtin == Builtin::string) {
      std::uint32_t n = 0;
      return length(n, what) && take(n, out.bytes, what);
    }
    if (f.builtin != Builtin::none) return take(builtin_size(f.builtin), out.bytes, what);
    const MsgType* t = s_.find(f.type_name);
    if (t == nullptr) {
      error = what + ": undefined type " + f.type_name;
      return false;
    }
    const MsgField* keep = out.field;
    const bool ok = message(*t, out);
    out.field = keep;
    return ok;
  }

  bool field(const MsgType& owner, const MsgField& f, MsgValue& out) {
    if (f.array < 0) return single(owner, f, out);
    const std::string what = owner.name + "." + f.name;
    out.field = &f;
    out.is_array = true;
    out.builtin = f.builtin;
    std::uint32_t n = static_cast<std::uint32_t>(f.array);
    if (f.array == 0 && !length(n, what)) return false;
    out.count = n;
    std::size_t one = builtin_size(f.builtin);
    if (f.builtin == Builtin::none) {
      out.type = s_.find(f.type_name);
      if (out.type == nullptr) {
        error = what + ": undefined type " + f.type_name;
        return false;
      }
      one = out.type->fixed_size.value_or(0);
    }
    if (one > 0) {
      // Fixed-size elements: one span, read in place by the caller.
      out.element_size = one;
      if (n > (b_.size() - at_) / one) {
        error = what + " at byte " + std::to_string(at_) + ": " + std::to_string(n) +
                " elements of " + std::to_string(one) + " bytes, the message has " +
                std::to_string(b_.size() - at_) + " left";
        return false;
      }
      return take(std::size_t{n} * one, out.bytes, what);
    }
    const std::size_t start = at_;
    if (n > b_.size() - at_) {  // every element takes at least one byte
      error = what + " at byte " + std::to_string(at_) + ": " + std::to_string(n) +
              " elements, more than the bytes left";
      return false;
    }
    out.children.resize(n);
    for (std::uint32_t i = 0; i < n; ++i)
      if (!single(owner, f, out.children[i])) return false;
    out.bytes = b_.subspan(start, at_ - start);
    return true;
  }

  const MsgSchema& s_;
  std::span<const std::uint8_t> b_;
  std::size_t at_ = 0;
};

}  // namespace

bool decode_message(const MsgSchema& schema, std::span<const std::uint8_t> bytes, MsgValue& out,
                    std::string& error) {
  const MsgType* root = schema.find(schema.root);
  if (root == nullptr) {
    error = "no definition of " + schema.root;
    return false;
  }
  out = MsgValue{};
  Walker w(schema, bytes);
  if (!w.message(*root, out)) {
    error = w.error;
    return false;
  }
  return true;
}

}  // namespace uavtrack::recording
