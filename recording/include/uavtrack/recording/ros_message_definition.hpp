#pragma once
// ROS 1 message definitions as a bag's connection header stores them (the message's own text, then
// each type it uses after a line of '=' and "MSG: pkg/Type"), parsed into a schema: the layout of
// a message is read from the recording, never assumed at compile time.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace uavtrack::recording {

enum class Builtin {
  none,  // a message type (see MsgField::type_name)
  bool_,
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  int64,
  uint64,
  float32,
  float64,
  string,
  time,
  duration,
};
const char* to_string(Builtin b);
// Size on the wire of a fixed-size builtin; 0 for string and none.
std::size_t builtin_size(Builtin b);

struct MsgField {
  std::string name;
  Builtin builtin = Builtin::none;
  std::string type_name;  // builtin == none: the full name, e.g. "std_msgs/Header"
  // -1: a single value; 0: a variable-length array (uint32 count first); N > 0: N values.
  int array = -1;
};

struct MsgType {
  std::string name;  // "pkg/Type"
  std::vector<MsgField> fields;
  // Wire size when every field has a fixed size (no string, no variable array); else nullopt.
  std::optional<std::size_t> fixed_size;
};

struct MsgSchema {
  std::string root;  // the connection's type
  std::map<std::string, MsgType> types;
  const MsgType* find(const std::string& name) const;
  const MsgType& root_type() const { return types.at(root); }
  // Byte offset of a field within a fixed-size type, or nullopt.
  std::optional<std::size_t> offset_of(const MsgType& type, const std::string& field) const;
};

struct ParsedSchema {
  MsgSchema schema;
  std::string error;  // "line N: ..." or a type used and not defined
};
ParsedSchema parse_message_definition(const std::string& root_type, const std::string& text);

}  // namespace uavtrack::recording
