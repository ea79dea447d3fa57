#include "uavtrack/driver/commands.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <variant>
#include <vector>

#include "test_bytes.hpp"
#include "uavtrack/driver/crc.hpp"

using namespace uavtrack::driver;
using test::hex;

namespace {

std::vector<std::uint8_t> encoded(const Message& m, std::uint16_t seq = 0) {
  std::array<std::uint8_t, kMaxMessageFrame> out{};
  const auto n = encode_message(out, seq, m);
  REQUIRE(n.has_value());
  return {out.begin(), out.begin() + *n};
}

Result<Message> decoded(const std::vector<std::uint8_t>& bytes) {
  const auto frame = decode_control_frame(bytes);
  REQUIRE(frame.has_value());
  return decode_message(*frame);
}

// A frame with arbitrary header fields and payload, CRCs valid.
std::vector<std::uint8_t> raw_frame(CmdType type, std::uint8_t set, std::uint8_t id,
                                    const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(protocol::kFrameOverhead + payload.size());
  REQUIRE(encode_control_frame(out, type, 7, set, id, payload).has_value());
  return out;
}

Extrinsics sample_extrinsics() { return {1.5F, -2.25F, 179.875F, 120, -4500, 2147483647}; }

// One non-default instance of every Message alternative, in variant order.
std::vector<Message> one_of_each() {
  BroadcastMessage broadcast;
  REQUIRE(broadcast.set_code("3WEDH7600101631"));
  broadcast.device_type = DeviceType::horizon;
  return {
      broadcast,
      HandshakeRequest{{192, 168, 1, 50}, 56001, 55501, 56002},
      HandshakeAck{1},
      QueryDeviceInfoRequest{},
      QueryDeviceInfoAck{0, {6, 4, 0, 0}},
      HeartbeatRequest{},
      HeartbeatAck{0, WorkState::power_saving, 0x01, 0xC0004201U},
      SamplingRequest{false},
      SamplingAck{1},
      CoordinateSystemRequest{CoordinateSystem::spherical},
      CoordinateSystemAck{0},
      DisconnectRequest{},
      DisconnectAck{0},
      AbnormalStatusMessage{0x80000031U},
      SetModeRequest{LidarMode::standby},
      SetModeAck{protocol::kRetSwitching},
      WriteExtrinsicsRequest{sample_extrinsics()},
      WriteExtrinsicsAck{0},
      ReadExtrinsicsRequest{},
      ReadExtrinsicsAck{0, sample_extrinsics()},
      SetReturnModeRequest{ReturnMode::triple},
      SetReturnModeAck{0},
      GetReturnModeRequest{},
      GetReturnModeAck{0, ReturnMode::strongest},
      SetImuRateRequest{ImuRate::hz200},
      SetImuRateAck{0},
      GetImuRateRequest{},
      GetImuRateAck{0, ImuRate::hz200},
      UtcSyncRequest{{24, 2, 29, 23, 3'599'999'999U}},
      UtcSyncAck{0},
  };
}

struct WireId {
  CmdType type;
  std::uint8_t set;
  std::uint8_t id;
  std::size_t payload;  // bytes after cmd_set/cmd_id
};

// The protocol sheet's tables (§1, §3.1, §3.2), in variant order.
const WireId kExpected[] = {
    {CmdType::msg, 0x00, 0x00, 19},  // broadcast
    {CmdType::cmd, 0x00, 0x01, 10},  // handshake
    {CmdType::ack, 0x00, 0x01, 1},   // handshake ACK
    {CmdType::cmd, 0x00, 0x02, 0},   // query device info
    {CmdType::ack, 0x00, 0x02, 5},   // query device info ACK
    {CmdType::cmd, 0x00, 0x03, 0},   // heartbeat
    {CmdType::ack, 0x00, 0x03, 7},   // heartbeat ACK
    {CmdType::cmd, 0x00, 0x04, 1},   // start/stop sampling
    {CmdType::ack, 0x00, 0x04, 1},   // start/stop sampling ACK
    {CmdType::cmd, 0x00, 0x05, 1},   // coordinate system
    {CmdType::ack, 0x00, 0x05, 1},   // coordinate system ACK
    {CmdType::cmd, 0x00, 0x06, 0},   // disconnect
    {CmdType::ack, 0x00, 0x06, 1},   // disconnect ACK
    {CmdType::msg, 0x00, 0x07, 4},   // abnormal status push
    {CmdType::cmd, 0x01, 0x00, 1},   // set mode
    {CmdType::ack, 0x01, 0x00, 1},   // set mode ACK
    {CmdType::cmd, 0x01, 0x01, 24},  // write extrinsics
    {CmdType::ack, 0x01, 0x01, 1},   // write extrinsics ACK
    {CmdType::cmd, 0x01, 0x02, 0},   // read extrinsics
    {CmdType::ack, 0x01, 0x02, 25},  // read extrinsics ACK
    {CmdType::cmd, 0x01, 0x06, 1},   // set return mode
    {CmdType::ack, 0x01, 0x06, 1},   // set return mode ACK
    {CmdType::cmd, 0x01, 0x07, 0},   // get return mode
    {CmdType::ack, 0x01, 0x07, 2},   // get return mode ACK
    {CmdType::cmd, 0x01, 0x08, 1},   // set IMU push rate
    {CmdType::ack, 0x01, 0x08, 1},   // set IMU push rate ACK
    {CmdType::cmd, 0x01, 0x09, 0},   // get IMU push rate
    {CmdType::ack, 0x01, 0x09, 2},   // get IMU push rate ACK
    {CmdType::cmd, 0x01, 0x0A, 8},   // UTC sync
    {CmdType::ack, 0x01, 0x0A, 1},   // UTC sync ACK
};
static_assert(std::size(kExpected) == std::variant_size_v<Message>);

}  // namespace

TEST_CASE("golden frames encode from typed commands byte for byte", "[driver][commands]") {
  const HandshakeRequest handshake{{192, 168, 1, 50}, 56001, 55501, 56001};
  CHECK(encoded(handshake, 0) ==
        hex("AA 01 19 00 00 00 00 DC 58 00 01 C0 A8 01 32 C1 DA CD D8 C1 DA BA E6 8D F2"));
  CHECK(encoded(handshake, 2) ==
        hex("AA 01 19 00 00 02 00 6C 6B 00 01 C0 A8 01 32 C1 DA CD D8 C1 DA 6E E9 3B E7"));
  CHECK(encoded(HandshakeAck{0}) == hex("AA 01 10 00 01 00 00 64 53 00 01 00 F1 34 3C 29"));
  CHECK(encoded(HeartbeatRequest{}) == hex("AA 01 0F 00 00 00 00 04 D7 00 03 38 BA 8D 0C"));
  CHECK(encoded(SamplingRequest{true}) == hex("AA 01 10 00 00 00 00 B8 09 00 04 01 22 8D 53 07"));
  CHECK(encoded(SetReturnModeRequest{ReturnMode::dual}) ==
        hex("AA 01 10 00 00 00 00 B8 09 01 06 02 2D D4 AE AD"));
}

TEST_CASE("golden frames decode to typed commands", "[driver][commands]") {
  const auto hs =
      decoded(hex("AA 01 19 00 00 02 00 6C 6B 00 01 C0 A8 01 32 C1 DA CD D8 C1 DA 6E E9 3B E7"));
  REQUIRE(hs);
  const auto& req = std::get<HandshakeRequest>(*hs);
  CHECK(req.host_ip == std::array<std::uint8_t, 4>{192, 168, 1, 50});
  CHECK(req.data_port == 56001);
  CHECK(req.cmd_port == 55501);
  CHECK(req.imu_port == 56001);

  const auto ack = decoded(hex("AA 01 10 00 01 00 00 64 53 00 01 00 F1 34 3C 29"));
  REQUIRE(ack);
  CHECK(std::get<HandshakeAck>(*ack).ret_code == protocol::kRetSuccess);

  const auto start = decoded(hex("AA 01 10 00 00 00 00 B8 09 00 04 01 22 8D 53 07"));
  REQUIRE(start);
  CHECK(std::get<SamplingRequest>(*start).start);

  const auto dual = decoded(hex("AA 01 10 00 00 00 00 B8 09 01 06 02 2D D4 AE AD"));
  REQUIRE(dual);
  CHECK(std::get<SetReturnModeRequest>(*dual).mode == ReturnMode::dual);

  const auto hb = decoded(hex("AA 01 0F 00 00 00 00 04 D7 00 03 38 BA 8D 0C"));
  REQUIRE(hb);
  CHECK(std::holds_alternative<HeartbeatRequest>(*hb));
}

TEST_CASE("every message sits at the set, id and size the protocol gives", "[driver][commands]") {
  const auto all = one_of_each();
  REQUIRE(all.size() == std::variant_size_v<Message>);
  for (std::size_t i = 0; i < all.size(); ++i) {
    CAPTURE(i);
    REQUIRE(all[i].index() == i);
    const auto bytes = encoded(all[i], static_cast<std::uint16_t>(1000 + i));
    const auto frame = decode_control_frame(bytes);
    REQUIRE(frame);
    CHECK(frame->cmd_type == kExpected[i].type);
    CHECK(frame->cmd_set == kExpected[i].set);
    CHECK(frame->cmd_id == kExpected[i].id);
    CHECK(frame->payload.size() == kExpected[i].payload);
    CHECK(frame->seq == 1000 + i);
  }
}

TEST_CASE("every message round-trips through bytes", "[driver][commands]") {
  for (const Message& m : one_of_each()) {
    CAPTURE(m.index());
    const auto back = decoded(encoded(m, 42));
    REQUIRE(back.has_value());
    CHECK(back->index() == m.index());
    CHECK(*back == m);
  }
}

TEST_CASE("decode_as reads the expected message and refuses others", "[driver][commands]") {
  const auto bytes = encoded(HeartbeatAck{0, WorkState::normal, 0, 0x00000200U});
  const auto frame = decode_control_frame(bytes);
  REQUIRE(frame);
  const auto hb = decode_as<HeartbeatAck>(*frame);
  REQUIRE(hb);
  CHECK(hb->work_state == WorkState::normal);
  CHECK(hb->ack_msg == 0x00000200U);
  CHECK_FALSE(hb->rain_fog_suppression());
  CHECK(decode_as<HeartbeatRequest>(*frame).error() == DecodeError::unexpected_command);
  CHECK(decode_as<HandshakeAck>(*frame).error() == DecodeError::unexpected_command);
  CHECK(decode_as<GetImuRateAck>(*frame).error() == DecodeError::unexpected_command);
}

TEST_CASE("an unknown command is reported as such", "[driver][commands]") {
  for (const auto& [type, set, id] :
       {std::tuple{CmdType::cmd, 0x01, 0x7F}, std::tuple{CmdType::cmd, 0x02, 0x00},
        std::tuple{CmdType::msg, 0x00, 0x03}, std::tuple{CmdType::cmd, 0x00, 0x07}}) {
    const auto bytes =
        raw_frame(type, static_cast<std::uint8_t>(set), static_cast<std::uint8_t>(id), {0x00});
    CHECK(decoded(bytes).error() == DecodeError::unknown_command);
  }
}

TEST_CASE("payloads of the wrong size are rejected", "[driver][commands]") {
  CHECK(decoded(raw_frame(CmdType::ack, 0x00, 0x03, {0, 1, 0, 0, 0, 0})).error() ==
        DecodeError::bad_payload_size);  // heartbeat ACK, 6 of 7 bytes
  CHECK(decoded(raw_frame(CmdType::cmd, 0x00, 0x03, {0x00})).error() ==
        DecodeError::bad_payload_size);  // heartbeat with a payload
  CHECK(decoded(raw_frame(CmdType::cmd, 0x00, 0x01, {192, 168, 1, 50, 0xC1, 0xDA, 0xCD, 0xD8}))
            .error() == DecodeError::bad_payload_size);  // 2019 handshake without imu_port
  CHECK(decoded(raw_frame(CmdType::ack, 0x01, 0x02, {0x01})).error() ==
        DecodeError::bad_payload_size);  // read extrinsics ACK with only ret_code
  CHECK(decoded(raw_frame(CmdType::msg, 0x00, 0x00, std::vector<std::uint8_t>(20))).error() ==
        DecodeError::bad_payload_size);
}

TEST_CASE("values the host sets are range-checked", "[driver][commands]") {
  auto check_bad = [](std::uint8_t set, std::uint8_t id, std::vector<std::uint8_t> payload) {
    CAPTURE(set, id);
    CHECK(decoded(raw_frame(CmdType::cmd, set, id, payload)).error() == DecodeError::bad_value);
  };
  check_bad(0x00, 0x04, {2});  // sampling: 0 or 1
  check_bad(0x00, 0x05, {2});  // coordinates: 0 or 1
  check_bad(0x01, 0x00, {0});  // mode: 1..3
  check_bad(0x01, 0x00, {4});
  check_bad(0x01, 0x06, {4});                                    // return mode: 0..3
  check_bad(0x01, 0x08, {2});                                    // IMU rate: 0 or 1
  check_bad(0x01, 0x0A, {24, 13, 1, 0, 0, 0, 0, 0});             // month 13
  check_bad(0x01, 0x0A, {23, 2, 29, 0, 0, 0, 0, 0});             // 2023-02-29
  check_bad(0x01, 0x0A, {24, 1, 1, 24, 0, 0, 0, 0});             // hour 24
  check_bad(0x01, 0x0A, {24, 1, 1, 0, 0x00, 0x5E, 0x95, 0xD6});  // 3'600'000'000 us

  // Sampling 0 is stop, and each enum's full range is accepted.
  CHECK_FALSE(std::get<SamplingRequest>(*decoded(raw_frame(CmdType::cmd, 0, 4, {0}))).start);
  for (std::uint8_t m = 1; m <= 3; ++m) {
    CHECK(static_cast<std::uint8_t>(
              std::get<SetModeRequest>(*decoded(raw_frame(CmdType::cmd, 1, 0, {m}))).mode) == m);
  }
}

TEST_CASE("states the device reports pass through unchecked", "[driver][commands]") {
  const auto hb = decoded(raw_frame(CmdType::ack, 0x00, 0x03, {0, 9, 0x03, 0x2A, 0, 0, 0}));
  REQUIRE(hb);
  const auto& ack = std::get<HeartbeatAck>(*hb);
  CHECK(static_cast<std::uint8_t>(ack.work_state) == 9);
  CHECK(ack.rain_fog_suppression());
  CHECK(ack.ack_msg == 42);
  const auto rm = decoded(raw_frame(CmdType::ack, 0x01, 0x07, {0, 7}));
  REQUIRE(rm);
  CHECK(static_cast<std::uint8_t>(std::get<GetReturnModeAck>(*rm).mode) == 7);
}

TEST_CASE("a handshake request sent with cmd_type ACK is still a request", "[driver][commands]") {
  const auto bytes = raw_frame(CmdType::ack, 0x00, 0x01, hex("C0 A8 01 32 C1 DA CD D8 C1 DA"));
  const auto m = decoded(bytes);
  REQUIRE(m);
  REQUIRE(std::holds_alternative<HandshakeRequest>(*m));
  CHECK(std::get<HandshakeRequest>(*m).cmd_port == 55501);
  // A one-byte ACK on the same set/id stays an ACK.
  CHECK(std::holds_alternative<HandshakeAck>(*decoded(raw_frame(CmdType::ack, 0, 1, {1}))));
  // And the request is sent as a CMD.
  CHECK(encoded(HandshakeRequest{})[4] == static_cast<std::uint8_t>(CmdType::cmd));
}

TEST_CASE("broadcast message: 34-byte frame, code up to 15 characters", "[driver][commands]") {
  BroadcastMessage b;
  CHECK(b.set_code("0TFDFCE00502151"));
  CHECK_FALSE(b.set_code("0TFDFCE005021512"));  // 16 characters
  CHECK(b.code() == "0TFDFCE00502151");
  const auto bytes = encoded(b);
  CHECK(bytes.size() == 34);
  CHECK(bytes[11] == '0');
  CHECK(bytes[26] == 0x00);  // NUL terminator at payload byte 15
  CHECK(bytes[27] == 3);     // Horizon

  // A payload without any NUL yields at most 15 characters.
  std::vector<std::uint8_t> payload(19, 'A');
  payload[16] = 3;
  const auto m = decoded(raw_frame(CmdType::msg, 0, 0, payload));
  REQUIRE(m);
  CHECK(std::get<BroadcastMessage>(*m).code() == "AAAAAAAAAAAAAAA");
  CHECK(std::get<BroadcastMessage>(*m).device_type == DeviceType::horizon);
}

TEST_CASE("extrinsics encode as three floats then three int32", "[driver][commands]") {
  const auto bytes = encoded(WriteExtrinsicsRequest{{1.0F, 0.0F, -2.0F, 1, -1, 1000}});
  REQUIRE(bytes.size() == 15 + 24);
  CHECK(std::vector<std::uint8_t>(bytes.begin() + 11, bytes.begin() + 35) ==
        hex("0000803F 00000000 000000C0 01000000 FFFFFFFF E8030000"));
}

TEST_CASE("UTC sync carries year-2000, month, day, hour and microseconds", "[driver][commands]") {
  const auto bytes = encoded(UtcSyncRequest{{21, 9, 15, 13, 1'234'567U}});
  CHECK(std::vector<std::uint8_t>(bytes.begin() + 11, bytes.begin() + 19) ==
        hex("15 09 0F 0D 87 D6 12 00"));
}

TEST_CASE("random valid frames never crash the message decoder", "[driver][commands]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> small(0, 0x0B);
  std::uniform_int_distribution<std::size_t> size(0, 30);
  int decoded_ok = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<std::uint8_t> payload(size(rng));
    for (auto& b : payload) b = static_cast<std::uint8_t>(byte(rng));
    const auto type = static_cast<CmdType>(trial % 3);
    const auto bytes = raw_frame(type, static_cast<std::uint8_t>(small(rng) % 3),
                                 static_cast<std::uint8_t>(small(rng)), payload);
    const auto m = decoded(bytes);
    if (m) {
      ++decoded_ok;
      // Whatever decodes re-encodes to the same bytes, except that an ACK-typed handshake
      // request is re-encoded as the CMD we send.
      const bool quirk = type == CmdType::ack && std::holds_alternative<HandshakeRequest>(*m);
      if (!quirk) CHECK(encoded(*m, 7) == bytes);
    } else {
      const auto e = m.error();
      CHECK((e == DecodeError::unknown_command || e == DecodeError::bad_payload_size ||
             e == DecodeError::bad_value));
    }
  }
  CHECK(decoded_ok > 0);
}
