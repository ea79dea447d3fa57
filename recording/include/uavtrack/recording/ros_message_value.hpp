#pragma once
// One serialized ROS 1 message walked with its schema: a tree of values that point into the
// message's bytes. Arrays of fixed-size elements stay one span (a cloud's points are read in place,
// never expanded); messages, strings and arrays of variable-size elements are expanded.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/recording/ros_message_definition.hpp"

namespace uavtrack::recording {

struct MsgValue {
  const MsgField* field = nullptr;  // its declaration (null for the message itself)
  const MsgType* type = nullptr;    // the message type of a message value, or of array elements
  Builtin builtin = Builtin::none;  // the builtin of a scalar, or of array elements
  bool is_array = false;
  std::uint32_t count = 0;              // array elements
  std::span<const std::uint8_t> bytes;  // scalar, string characters, or the array's elements
  std::size_t element_size = 0;         // fixed-size arrays: bytes per element; 0 otherwise
  std::vector<MsgValue> children;       // message fields, or expanded elements

  const MsgValue* get(std::string_view name) const;
  // Scalars of any numeric builtin, converted.
  double number() const;
  std::int64_t integer() const;
  std::string text() const;  // a string value
  // A time or duration as ns (sec * 1e9 + nsec).
  std::int64_t time_ns() const;
};

// The numeric builtin at p (little-endian, as ROS 1 serializes) as a double; 0 for others.
double builtin_number(const std::uint8_t* p, Builtin b);

// Walks `bytes` as one message of schema.root. false with error saying the field and byte offset
// where the message ends early.
bool decode_message(const MsgSchema& schema, std::span<const std::uint8_t> bytes, MsgValue& out,
                    std::string& error);

}  // namespace uavtrack::recording
