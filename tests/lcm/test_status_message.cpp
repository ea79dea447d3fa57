#include <catch2/catch.hpp>
#include <uavtrack/track_command_t.hpp>
#include <uavtrack/track_state_t.hpp>

#include "lcm_publishers.hpp"
#include "lcm_test_support.hpp"
#include "status_message.hpp"
#include "uavtrack/driver/result.hpp"
#include "uavtrack/driver/status_code.hpp"

using namespace uavtrack::lcm_io;
using uavtrack::tracker_status_t;

TEST_CASE("the pipeline's counters fill the data-path and tracker fields") {
  uavtrack::pipeline::PipelineCounters c;
  c.decoder.packets = 1000;
  c.decoder.points = 96000;
  c.decoder.time.lost = 3;
  c.decoder.time.late = 6;
  c.decoder.time.duplicate = 5;
  c.decoder.time.future = 2;
  c.decoder.time.past = 1;
  c.decoder.time.unconfirmed = 3;
  c.decoder.time.restarts = 1;
  c.decoder.rejected = 7;
  c.decoder.rejected_by_reason[static_cast<std::size_t>(uavtrack::driver::DecodeError::truncated)] =
      5;
  c.decoder
      .rejected_by_reason[static_cast<std::size_t>(uavtrack::driver::DecodeError::bad_version)] = 2;
  c.decoder.last_timestamp_type = 3;
  c.ring_drops = 11;
  c.ring_high_water = 250;
  c.scans.scans = 400;
  c.scans.late_points = 9;
  c.tracker.scans_rejected = 1;
  c.tracker.gated_out = 4;
  c.tracker.tracks_started = 2;
  c.tracker.tracks_lost = 6;
  c.tracker.lost_no_points = 3;
  c.tracker.lost_background = 2;
  c.tracker.lost_diverged = 1;
  c.status = uavtrack::core::TrackStatus::tracking;

  StatusSnapshot s;
  fill_from_pipeline(c, 4096, s);
  CHECK(s.packets == 1000);
  CHECK(s.points == 96000);
  CHECK(s.lost_packets == 3);
  REQUIRE(s.rejects.size() == 2);
  CHECK(s.rejects[0].reason ==
        std::string(uavtrack::driver::to_string(uavtrack::driver::DecodeError::truncated)));
  CHECK(s.rejects[0].count == 5);
  CHECK(s.rejects[1].count == 2);
  CHECK(s.late_packets == 6);
  CHECK(s.clock_restarts == 1);
  const std::vector<std::pair<std::string, std::uint64_t>> drops{
      {"ring_full", 11},  {"late_points", 9}, {"duplicate", 5},       {"time_ahead", 2},
      {"time_behind", 1}, {"data_type", 0},   {"time_unconfirmed", 3}};
  REQUIRE(s.drops.size() == drops.size());
  for (std::size_t i = 0; i < drops.size(); ++i) {
    CHECK(s.drops[i].reason == drops[i].first);
    CHECK(s.drops[i].count == drops[i].second);
  }
  CHECK(s.queue_high_water == 250);
  CHECK(s.queue_capacity == 4096);
  CHECK(s.scans == 400);
  CHECK(s.gated_out == 4);
  CHECK(s.tracks_started == 2);
  CHECK(s.tracks_lost == 6);
  CHECK(s.tracks_lost_no_points == 3);
  CHECK(s.tracks_lost_background == 2);
  CHECK(s.tracks_lost_diverged == 1);
  CHECK(s.track_status == uavtrack::core::TrackStatus::tracking);
  CHECK(s.timestamp_type == 3);
}

TEST_CASE("the session fills the device fields, its foreign datagrams by reason and broadcasts") {
  uavtrack::driver::SessionSnapshot session;
  session.state = uavtrack::driver::SessionState::streaming;
  uavtrack::driver::DeviceInfo device;
  device.broadcast_code = "EMU0HORIZON0001";
  device.command_endpoint = {{127, 0, 0, 1}, 65000};
  session.device = device;
  session.stats.foreign_no_device = 4;
  session.stats.foreign_other_address = 100;
  session.stats.foreign_other_port = 2;
  session.stats.foreign_control = 1;
  session.stats.foreign_broadcasts = 5;
  StatusSnapshot s;
  s.drops = {{"ring_full", 0}};
  fill_from_session(session, s);
  CHECK(s.device_state == DeviceState::streaming);
  CHECK(s.device_ip == "127.0.0.1");
  CHECK(s.foreign_broadcasts == 5);
  REQUIRE(s.drops.size() == 5);
  CHECK(s.drops[1].reason == "foreign_no_device");
  CHECK(s.drops[1].count == 4);
  CHECK(s.drops[2].reason == "foreign_address");
  CHECK(s.drops[2].count == 100);
  CHECK(s.drops[3].reason == "foreign_port");
  CHECK(s.drops[3].count == 2);
  CHECK(s.drops[4].reason == "foreign_control");
  CHECK(s.drops[4].count == 1);
  s.commands_dropped = 7;
  s.tracks_lost_background = 2;
  const tracker_status_t m = make_status_message(s, 1);
  CHECK(m.tracks_lost_background == 2);
  CHECK(m.num_drop_reasons == 5);
  CHECK(m.drop_count[2] == 100);
  CHECK(m.foreign_broadcasts == 5);
  CHECK(m.commands_dropped == 7);
}

TEST_CASE("the status word is decoded into the message's status bits") {
  uavtrack::driver::StatusCode code;
  code.temp_status = 1;
  code.motor_status = 2;
  code.dirty_warn = 1;
  code.pps_status = true;
  code.ptp_status = true;
  code.time_sync_status = uavtrack::driver::TimeSyncStatus::gps;
  code.system_status = uavtrack::driver::SystemStatus::warning;
  StatusSnapshot s;
  s.status_word = uavtrack::driver::encode_status_code(code);
  s.device_state = DeviceState::streaming;
  s.broadcast_code = "0TFDG3B006H2Z11";
  const tracker_status_t m = make_status_message(s, 7);
  CHECK(m.sequence == 7);
  CHECK(m.device_state == tracker_status_t::DEVICE_STREAMING);
  CHECK(m.broadcast_code == "0TFDG3B006H2Z11");
  CHECK(static_cast<std::uint32_t>(m.status_word) == s.status_word);
  CHECK(m.temp_status == 1);
  CHECK(m.volt_status == 0);
  CHECK(m.motor_status == 2);
  CHECK(m.dirty_warn == 1);
  CHECK(m.pps_status);
  CHECK(m.ptp_status);
  CHECK_FALSE(m.firmware_err);
  CHECK(m.time_sync_status == 2);
  CHECK(m.system_status == 1);
}

TEST_CASE("the rate meter gives packets/s, scans/s and CPU use between reports") {
  RateMeter meter;
  const auto first = meter.update(1'000'000'000, 100, 10, 50'000'000);
  CHECK(first.packets_per_s == 0.0);
  const auto r = meter.update(3'000'000'000, 100 + 2 * 2000, 10 + 200, 50'000'000 + 500'000'000);
  CHECK(r.packets_per_s == Approx(2000.0));
  CHECK(r.scans_per_s == Approx(100.0));
  CHECK(r.cpu_percent == Approx(25.0));
  CHECK(process_cpu_ns() > 0);
}

TEST_CASE("a status report round-trips through LCM (memq)") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  uavtrack::lcm_test::Collector<tracker_status_t> rx(lcm, "UAVTRACK_STATUS");
  LcmStatusPublisher pub(lcm, "UAVTRACK_STATUS");
  StatusSnapshot s;
  s.wall_time_us = 1'700'000'000'000'000;
  s.device_state = DeviceState::lost;
  s.timestamp_type = 0;
  s.packet_rate_hz = 2400.5;
  s.drops = {{"ring_full", 3}};
  s.rejects = {{"truncated", 1}, {"bad_version", 2}};
  s.queue_high_water = 12;
  s.scan_rate_hz = 99.9;
  s.cpu_percent = 37.5;
  s.track_status = uavtrack::core::TrackStatus::lost;
  s.init_mode = InitMode::position;
  s.commands_accepted = 4;
  s.commands_refused = 1;
  s.last_command = "reset from gcs";
  s.last_refusal = "start refused: position.x is not a finite number";
  REQUIRE(pub.publish(s));
  REQUIRE(pub.publish(s));
  REQUIRE(rx.wait_for(2));
  const auto& m = rx.messages[0];
  CHECK(m.sequence == 0);
  CHECK(rx.messages[1].sequence == 1);
  CHECK(m.utime == s.wall_time_us);
  CHECK(m.device_state == tracker_status_t::DEVICE_LOST);
  CHECK(m.timestamp_type == 0);
  CHECK(m.packet_rate_hz == 2400.5);
  REQUIRE(m.num_drop_reasons == 1);
  CHECK(m.drop_reason[0] == "ring_full");
  CHECK(m.drop_count[0] == 3);
  REQUIRE(m.num_reject_reasons == 2);
  CHECK(m.reject_reason[1] == "bad_version");
  CHECK(m.reject_count[1] == 2);
  CHECK(m.queue_high_water == 12);
  CHECK(m.scan_rate_hz == 99.9);
  CHECK(m.cpu_percent == 37.5);
  CHECK(m.track_status == uavtrack::track_state_t::STATUS_LOST);
  CHECK(m.init_mode == uavtrack::track_command_t::INIT_POSITION);
  CHECK(m.commands_accepted == 4);
  CHECK(m.commands_refused == 1);
  CHECK(m.last_command == "reset from gcs");
  CHECK(m.last_refusal == s.last_refusal);
}

TEST_CASE("the device states match the message's constants") {
  CHECK(static_cast<int>(DeviceState::searching) == tracker_status_t::DEVICE_SEARCHING);
  CHECK(static_cast<int>(DeviceState::connecting) == tracker_status_t::DEVICE_CONNECTING);
  CHECK(static_cast<int>(DeviceState::streaming) == tracker_status_t::DEVICE_STREAMING);
  CHECK(static_cast<int>(DeviceState::lost) == tracker_status_t::DEVICE_LOST);
  CHECK(static_cast<int>(InitMode::command) == uavtrack::track_command_t::INIT_COMMAND);
  CHECK(static_cast<int>(InitMode::position) == uavtrack::track_command_t::INIT_POSITION);
  CHECK(static_cast<int>(InitMode::detect) == uavtrack::track_command_t::INIT_DETECT);
}
