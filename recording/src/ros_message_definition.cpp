#include "uavtrack/recording/ros_message_definition.hpp"

#include <functional>
#include <sstream>

namespace uavtrack::recording {

const char* to_string(Builtin b) {
  switch (b) {
    case Builtin::bool_:
      return "bool";
    case Builtin::int8:
      return "int8";
    case Builtin::uint8:
      return "uint8";
    case Builtin::int16:
      return "int16";
    case Builtin::uint16:
      return "uint16";
    case Builtin::int32:
      return "int32";
    case Builtin::uint32:
      return "uint32";
    case Builtin::int64:
      return "int64";
    case Builtin::uint64:
      return "uint64";
    case Builtin::float32:
      return "float32";
    case Builtin::float64:
      return "float64";
    case Builtin::string:
      return "string";
    case Builtin::time:
      return "time";
    case Builtin::duration:
      return "duration";
    case Builtin::none:
      break;
  }
  return "message";
}

std::size_t builtin_size(Builtin b) {
  switch (b) {
    case Builtin::bool_:
    case Builtin::int8:
    case Builtin::uint8:
      return 1;
    case Builtin::int16:
    case Builtin::uint16:
      return 2;
    case Builtin::int32:
    case Builtin::uint32:
    case Builtin::float32:
      return 4;
    case Builtin::int64:
    case Builtin::uint64:
    case Builtin::float64:
    case Builtin::time:
    case Builtin::duration:
      return 8;
    case Builtin::string:
    case Builtin::none:
      break;
  }
  return 0;
}

const MsgType* MsgSchema::find(const std::string& name) const {
  const auto it = types.find(name);
  return it == types.end() ? nullptr : &it->second;
}

std::optional<std::size_t> MsgSchema::offset_of(const MsgType& type,
                                                const std::string& field) const {
  std::size_t at = 0;
  for (const MsgField& f : type.fields) {
    if (f.name == field) return at;
    std::size_t one = builtin_size(f.builtin);
    if (f.builtin == Builtin::none) {
      const MsgType* t = find(f.type_name);
      if (t == nullptr || !t->fixed_size) return std::nullopt;
      one = *t->fixed_size;
    }
    if (one == 0 || f.array == 0) return std::nullopt;
    at += one * static_cast<std::size_t>(f.array > 0 ? f.array : 1);
  }
  return std::nullopt;
}

namespace {

Builtin builtin_of(const std::string& t) {
  static const std::map<std::string, Builtin> kNames{
      {"bool", Builtin::bool_},       {"int8", Builtin::int8},     {"byte", Builtin::int8},
      {"char", Builtin::uint8},       {"uint8", Builtin::uint8},   {"int16", Builtin::int16},
      {"uint16", Builtin::uint16},    {"int32", Builtin::int32},   {"uint32", Builtin::uint32},
      {"int64", Builtin::int64},      {"uint64", Builtin::uint64}, {"float32", Builtin::float32},
      {"float64", Builtin::float64},  {"string", Builtin::string}, {"time", Builtin::time},
      {"duration", Builtin::duration}};
  const auto it = kNames.find(t);
  return it == kNames.end() ? Builtin::none : it->second;
}

std::string package_of(const std::string& full) {
  const auto slash = full.find('/');
  return slash == std::string::npos ? std::string{} : full.substr(0, slash);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// One field line "type name" or "type[N] name"; a constant ("type NAME=value") yields nothing.
std::optional<std::string> parse_field(const std::string& line, const std::string& package,
                                       std::optional<MsgField>& out) {
  out.reset();
  std::istringstream in(line);
  std::string type, name;
  in >> type >> name;
  if (type.empty() || name.empty()) return "expected 'TYPE NAME', found '" + line + "'";
  if (name.find('=') != std::string::npos || line.find('=') != std::string::npos)
    return std::nullopt;
  MsgField f;
  f.name = name;
  if (const auto open = type.find('['); open != std::string::npos) {
    const auto close = type.find(']', open);
    if (close == std::string::npos || close != type.size() - 1)
      return "bad array type '" + type + "'";
    const std::string n = type.substr(open + 1, close - open - 1);
    if (n.empty()) {
      f.array = 0;
    } else {
      try {
        f.array = std::stoi(n);
      } catch (...) {
        f.array = -2;
      }
      if (f.array <= 0) return "bad array length in '" + type + "'";
    }
    type = type.substr(0, open);
  }
  f.builtin = builtin_of(type);
  if (f.builtin == Builtin::none) {
    if (type == "Header")
      f.type_name = "std_msgs/Header";
    else if (type.find('/') == std::string::npos)
      f.type_name = package + "/" + type;
    else
      f.type_name = type;
  }
  out = std::move(f);
  return std::nullopt;
}

}  // namespace

ParsedSchema parse_message_definition(const std::string& root_type, const std::string& text) {
  ParsedSchema out;
  out.schema.root = root_type;
  std::string current = root_type;
  out.schema.types[current].name = current;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    std::string line = raw;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (line.empty()) continue;
    if (line.find_first_not_of('=') == std::string::npos) continue;  // section separator
    if (line.rfind("MSG:", 0) == 0) {
      current = trim(line.substr(4));
      if (current.empty()) {
        out.error = "line " + std::to_string(line_no) + ": 'MSG:' without a type name";
        return out;
      }
      out.schema.types[current].name = current;
      continue;
    }
    std::optional<MsgField> field;
    if (auto e = parse_field(line, package_of(current), field)) {
      out.error = "line " + std::to_string(line_no) + ": " + *e;
      return out;
    }
    if (field) out.schema.types[current].fields.push_back(std::move(*field));
  }
  // Every type used must be defined; fixed sizes are computed bottom-up (no recursion in ROS 1).
  std::map<std::string, int> state;  // 1 visiting, 2 done
  std::function<bool(MsgType&)> size_of = [&](MsgType& t) -> bool {
    if (state[t.name] == 2) return true;
    if (state[t.name] == 1) {
      out.error = "type " + t.name + " contains itself";
      return false;
    }
    state[t.name] = 1;
    std::size_t total = 0;
    bool fixed = true;
    for (const MsgField& f : t.fields) {
      std::size_t one = builtin_size(f.builtin);
      if (f.builtin == Builtin::none) {
        const auto it = out.schema.types.find(f.type_name);
        if (it == out.schema.types.end()) {
          out.error = t.name + "." + f.name + ": type " + f.type_name +
                      " is used but not defined in the connection's message definition";
          return false;
        }
        if (!size_of(it->second)) return false;
        one = it->second.fixed_size.value_or(0);
      }
      if (one == 0 || f.array == 0) fixed = false;
      total += one * static_cast<std::size_t>(f.array > 0 ? f.array : 1);
    }
    if (fixed) t.fixed_size = total;
    state[t.name] = 2;
    return true;
  };
  for (auto& [name, type] : out.schema.types)
    if (!size_of(type)) return out;
  return out;
}

}  // namespace uavtrack::recording
