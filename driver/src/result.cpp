#include "uavtrack/driver/result.hpp"

namespace uavtrack::driver {

std::string_view to_string(DecodeError error) {
  switch (error) {
    case DecodeError::truncated:
      return "truncated";
    case DecodeError::bad_sof:
      return "bad start-of-frame byte";
    case DecodeError::bad_version:
      return "bad protocol version";
    case DecodeError::bad_header_crc:
      return "bad header CRC16";
    case DecodeError::bad_frame_crc:
      return "bad frame CRC32";
    case DecodeError::length_mismatch:
      return "length mismatch";
    case DecodeError::unknown_type:
      return "unknown type";
    case DecodeError::unknown_command:
      return "unknown command";
    case DecodeError::unexpected_command:
      return "unexpected command";
    case DecodeError::bad_payload_size:
      return "bad payload size";
    case DecodeError::bad_value:
      return "field value out of range";
    case DecodeError::unknown_timestamp_type:
      return "unknown timestamp type";
    case DecodeError::bad_timestamp:
      return "bad timestamp";
    case DecodeError::wrong_data_type:
      return "wrong data type for this decoder";
    case DecodeError::output_too_small:
      return "output span too small";
  }
  return "unknown decode error";
}

std::string_view to_string(EncodeError error) {
  switch (error) {
    case EncodeError::buffer_too_small:
      return "output buffer too small";
    case EncodeError::payload_too_large:
      return "payload too large";
    case EncodeError::bad_point_count:
      return "bad point count";
    case EncodeError::value_out_of_range:
      return "value out of range for its wire field";
    case EncodeError::wrong_data_type:
      return "wrong data type for this encoder";
    case EncodeError::bad_time:
      return "time not representable in this timestamp type";
  }
  return "unknown encode error";
}

}  // namespace uavtrack::driver
