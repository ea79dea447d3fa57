#include "uavtrack/driver/commands.hpp"

#include <algorithm>
#include <optional>
#include <utility>

namespace uavtrack::driver {

namespace {

// A byte that must be one of a closed set of enum values.
template <class E>
std::optional<E> enum_in_range(std::uint8_t raw, std::uint8_t lo, std::uint8_t hi) {
  if (raw < lo || raw > hi) return std::nullopt;
  return static_cast<E>(raw);
}

void write_extrinsics(ByteWriter& w, const Extrinsics& e) {
  w.put(e.roll_deg);
  w.put(e.pitch_deg);
  w.put(e.yaw_deg);
  w.put(e.x_mm);
  w.put(e.y_mm);
  w.put(e.z_mm);
}

Extrinsics read_extrinsics(ByteReader& r) {
  Extrinsics e;
  e.roll_deg = r.get<float>();
  e.pitch_deg = r.get<float>();
  e.yaw_deg = r.get<float>();
  e.x_mm = r.get<std::int32_t>();
  e.y_mm = r.get<std::int32_t>();
  e.z_mm = r.get<std::int32_t>();
  return e;
}

template <class M>
Result<M> checked(M message, const ByteReader& r) {
  if (!r.ok()) return DecodeError::bad_payload_size;
  return message;
}

}  // namespace

// ---- BroadcastMessage -----------------------------------------------------------------------

std::string_view BroadcastMessage::code() const {
  const auto end = std::find(broadcast_code.begin(), broadcast_code.begin() + kMaxCodeLength, '\0');
  return {broadcast_code.data(), static_cast<std::size_t>(end - broadcast_code.begin())};
}

bool BroadcastMessage::set_code(std::string_view code) {
  if (code.size() > kMaxCodeLength) return false;
  broadcast_code.fill('\0');
  std::copy(code.begin(), code.end(), broadcast_code.begin());
  return true;
}

void BroadcastMessage::write(ByteWriter& w) const {
  std::array<std::uint8_t, 16> raw{};
  std::copy(broadcast_code.begin(), broadcast_code.end(), raw.begin());
  w.put_bytes(raw);
  w.put(static_cast<std::uint8_t>(device_type));
  w.put(reserved);
}

Result<BroadcastMessage> BroadcastMessage::read(ByteReader& r) {
  BroadcastMessage m;
  std::array<std::uint8_t, 16> raw{};
  r.get_bytes(raw);
  std::copy(raw.begin(), raw.end(), m.broadcast_code.begin());
  m.device_type = static_cast<DeviceType>(r.get<std::uint8_t>());
  m.reserved = r.get<std::uint16_t>();
  return checked(m, r);
}

// ---- General set ----------------------------------------------------------------------------

void HandshakeRequest::write(ByteWriter& w) const {
  w.put_bytes(host_ip);
  w.put(data_port);
  w.put(cmd_port);
  w.put(imu_port);
}

Result<HandshakeRequest> HandshakeRequest::read(ByteReader& r) {
  HandshakeRequest m;
  r.get_bytes(m.host_ip);
  m.data_port = r.get<std::uint16_t>();
  m.cmd_port = r.get<std::uint16_t>();
  m.imu_port = r.get<std::uint16_t>();
  return checked(m, r);
}

void QueryDeviceInfoAck::write(ByteWriter& w) const {
  w.put(ret_code);
  w.put_bytes(firmware);
}

Result<QueryDeviceInfoAck> QueryDeviceInfoAck::read(ByteReader& r) {
  QueryDeviceInfoAck m;
  m.ret_code = r.get<std::uint8_t>();
  r.get_bytes(m.firmware);
  return checked(m, r);
}

void HeartbeatAck::write(ByteWriter& w) const {
  w.put(ret_code);
  w.put(static_cast<std::uint8_t>(work_state));
  w.put(feature);
  w.put(ack_msg);
}

Result<HeartbeatAck> HeartbeatAck::read(ByteReader& r) {
  HeartbeatAck m;
  m.ret_code = r.get<std::uint8_t>();
  m.work_state = static_cast<WorkState>(r.get<std::uint8_t>());
  m.feature = r.get<std::uint8_t>();
  m.ack_msg = r.get<std::uint32_t>();
  return checked(m, r);
}

void SamplingRequest::write(ByteWriter& w) const { w.put<std::uint8_t>(start ? 1 : 0); }

Result<SamplingRequest> SamplingRequest::read(ByteReader& r) {
  const auto raw = r.get<std::uint8_t>();
  if (raw > 1) return DecodeError::bad_value;
  return checked(SamplingRequest{raw == 1}, r);
}

void CoordinateSystemRequest::write(ByteWriter& w) const {
  w.put(static_cast<std::uint8_t>(system));
}

Result<CoordinateSystemRequest> CoordinateSystemRequest::read(ByteReader& r) {
  const auto v = enum_in_range<CoordinateSystem>(r.get<std::uint8_t>(), 0, 1);
  if (!v) return DecodeError::bad_value;
  return checked(CoordinateSystemRequest{*v}, r);
}

void AbnormalStatusMessage::write(ByteWriter& w) const { w.put(status_code); }

Result<AbnormalStatusMessage> AbnormalStatusMessage::read(ByteReader& r) {
  return checked(AbnormalStatusMessage{r.get<std::uint32_t>()}, r);
}

// ---- LiDAR set ------------------------------------------------------------------------------

void SetModeRequest::write(ByteWriter& w) const { w.put(static_cast<std::uint8_t>(mode)); }

Result<SetModeRequest> SetModeRequest::read(ByteReader& r) {
  const auto v = enum_in_range<LidarMode>(r.get<std::uint8_t>(), 1, 3);
  if (!v) return DecodeError::bad_value;
  return checked(SetModeRequest{*v}, r);
}

void WriteExtrinsicsRequest::write(ByteWriter& w) const { write_extrinsics(w, extrinsics); }

Result<WriteExtrinsicsRequest> WriteExtrinsicsRequest::read(ByteReader& r) {
  return checked(WriteExtrinsicsRequest{read_extrinsics(r)}, r);
}

void ReadExtrinsicsAck::write(ByteWriter& w) const {
  w.put(ret_code);
  write_extrinsics(w, extrinsics);
}

Result<ReadExtrinsicsAck> ReadExtrinsicsAck::read(ByteReader& r) {
  ReadExtrinsicsAck m;
  m.ret_code = r.get<std::uint8_t>();
  m.extrinsics = read_extrinsics(r);
  return checked(m, r);
}

void SetReturnModeRequest::write(ByteWriter& w) const { w.put(static_cast<std::uint8_t>(mode)); }

Result<SetReturnModeRequest> SetReturnModeRequest::read(ByteReader& r) {
  const auto v = enum_in_range<ReturnMode>(r.get<std::uint8_t>(), 0, 3);
  if (!v) return DecodeError::bad_value;
  return checked(SetReturnModeRequest{*v}, r);
}

void GetReturnModeAck::write(ByteWriter& w) const {
  w.put(ret_code);
  w.put(static_cast<std::uint8_t>(mode));
}

Result<GetReturnModeAck> GetReturnModeAck::read(ByteReader& r) {
  GetReturnModeAck m;
  m.ret_code = r.get<std::uint8_t>();
  m.mode = static_cast<ReturnMode>(r.get<std::uint8_t>());
  return checked(m, r);
}

void SetImuRateRequest::write(ByteWriter& w) const { w.put(static_cast<std::uint8_t>(rate)); }

Result<SetImuRateRequest> SetImuRateRequest::read(ByteReader& r) {
  const auto v = enum_in_range<ImuRate>(r.get<std::uint8_t>(), 0, 1);
  if (!v) return DecodeError::bad_value;
  return checked(SetImuRateRequest{*v}, r);
}

void GetImuRateAck::write(ByteWriter& w) const {
  w.put(ret_code);
  w.put(static_cast<std::uint8_t>(rate));
}

Result<GetImuRateAck> GetImuRateAck::read(ByteReader& r) {
  GetImuRateAck m;
  m.ret_code = r.get<std::uint8_t>();
  m.rate = static_cast<ImuRate>(r.get<std::uint8_t>());
  return checked(m, r);
}

void UtcSyncRequest::write(ByteWriter& w) const {
  w.put(utc.year);
  w.put(utc.month);
  w.put(utc.day);
  w.put(utc.hour);
  w.put(utc.us_in_hour);
}

Result<UtcSyncRequest> UtcSyncRequest::read(ByteReader& r) {
  UtcSyncRequest m;
  m.utc.year = r.get<std::uint8_t>();
  m.utc.month = r.get<std::uint8_t>();
  m.utc.day = r.get<std::uint8_t>();
  m.utc.hour = r.get<std::uint8_t>();
  m.utc.us_in_hour = r.get<std::uint32_t>();
  if (!r.ok()) return DecodeError::bad_payload_size;
  if (!utc_to_unix_ns(m.utc)) return DecodeError::bad_value;
  return m;
}

// ---- Framing --------------------------------------------------------------------------------

namespace {

template <class M>
bool try_decode(const FrameView& frame, std::optional<Result<Message>>& out) {
  if (!frame_is<M>(frame)) return false;
  Result<M> decoded = decode_as<M>(frame);
  if (decoded) {
    out.emplace(Message{std::in_place_type<M>, std::move(decoded).value()});
  } else {
    out.emplace(decoded.error());
  }
  return true;
}

template <class... Ms>
Result<Message> decode_any(const FrameView& frame, std::variant<Ms...>* /*tag*/) {
  std::optional<Result<Message>> out;
  (try_decode<Ms>(frame, out) || ...);
  if (!out) return DecodeError::unknown_command;
  return std::move(*out);
}

template <class... Ms>
constexpr std::size_t max_payload(std::variant<Ms...>* /*tag*/) {
  return std::max({Ms::kPayloadSize...});
}
static_assert(max_payload(static_cast<Message*>(nullptr)) == kMaxMessagePayload);

}  // namespace

Result<Message> decode_message(const FrameView& frame) {
  return decode_any(frame, static_cast<Message*>(nullptr));
}

Result<std::size_t, EncodeError> encode_message(std::span<std::uint8_t> out, std::uint16_t seq,
                                                const Message& message) {
  return std::visit([&](const auto& m) { return encode_message(out, seq, m); }, message);
}

}  // namespace uavtrack::driver
