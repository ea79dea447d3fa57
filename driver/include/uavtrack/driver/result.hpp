#pragma once
// Why a decode or an encode failed, and a minimal value-or-reason result type.

#include <string_view>
#include <utility>
#include <variant>

namespace uavtrack::driver {

// Reasons a received byte sequence is rejected.
enum class DecodeError {
  truncated,               // fewer bytes than the structure needs
  bad_sof,                 // first byte of a control frame is not 0xAA
  bad_version,             // protocol version byte is not the expected one
  bad_header_crc,          // CRC16 over the control-frame header does not check
  bad_frame_crc,           // CRC32 over the whole control frame does not check
  length_mismatch,         // length field or datagram size inconsistent with the layout
  unknown_type,            // cmd_type or data_type outside the known range
  unknown_command,         // (cmd_type, cmd_set, cmd_id) names no command we know
  unexpected_command,      // a valid frame, but not the command the caller asked for
  bad_payload_size,        // command payload size does not match the command
  bad_value,               // a field holds a value outside its documented range
  unknown_timestamp_type,  // timestamp type byte is reserved or unknown
  bad_timestamp,           // timestamp bytes do not form a representable time
  wrong_data_type,         // a known data type, but not one this decoder handles
  output_too_small,        // the caller's output span cannot hold the decoded points
};

// Reasons an encode into a caller buffer is refused.
enum class EncodeError {
  buffer_too_small,    // the output buffer cannot hold the encoded bytes
  payload_too_large,   // the frame would exceed the protocol's maximum length
  bad_point_count,     // point count is zero, too large, or not whole records
  value_out_of_range,  // a value cannot be represented in its wire field
  wrong_data_type,     // the header's data type does not fit this encoder
  bad_time,            // a time cannot be represented in the requested timestamp type
};

std::string_view to_string(DecodeError error);
std::string_view to_string(EncodeError error);

// Either a value or the reason there is none.
template <class T, class E = DecodeError>
class Result {
 public:
  Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT implicit
  Result(E error) : state_(std::in_place_index<1>, error) {}             // NOLINT implicit

  [[nodiscard]] bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  // Precondition: has_value(). Throws std::bad_variant_access otherwise.
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  // Precondition: !has_value(). Throws std::bad_variant_access otherwise.
  [[nodiscard]] E error() const { return std::get<1>(state_); }

 private:
  std::variant<T, E> state_;
};

}  // namespace uavtrack::driver
