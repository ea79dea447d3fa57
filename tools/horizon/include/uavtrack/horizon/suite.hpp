#pragma once
// A simulation suite as data: the sensor, named scenes and the tracks flown in them. Read from
// YAML by load_suite() (suite_yaml.cpp); build_scene() turns a track into a Scene (pure).

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/driver/packet_layout.hpp"
#include "uavtrack/driver/timestamp.hpp"
#include "uavtrack/horizon/scene.hpp"
#include "uavtrack/horizon/track_simulator.hpp"
#include "uavtrack/horizon/trajectory.hpp"

namespace uavtrack::horizon {

struct PoleSpec {
  double x = 0.0, y = 0.0, radius_m = 0.1, height_m = 3.0;
  std::uint8_t reflectivity = 60;
};
struct BoxSpec {
  double x = 0.0, y = 0.0, yaw_deg = 0.0;
  Eigen::Vector3d size = Eigen::Vector3d(1.0, 1.0, 1.0);  // length, width, height; on the ground
  std::uint8_t reflectivity = 70;
};
struct PersonSpec {
  double x = 0.0, y = 0.0, height_m = 1.75;
  std::uint8_t reflectivity = 45;
};
enum class MoverKind { person, box };
struct MoverSpec {
  std::string name;
  MoverKind kind = MoverKind::person;
  double height_m = 1.75;                                 // person
  Eigen::Vector3d size = Eigen::Vector3d(0.6, 0.4, 0.4);  // box
  std::uint8_t reflectivity = 45;
  TrajectorySpec trajectory;  // start z is ignored: movers stay on the ground
};

struct SceneSpec {
  std::string name;
  Enclosure enclosure;
  std::vector<PoleSpec> poles;
  std::vector<BoxSpec> boxes;
  std::vector<PersonSpec> people;
  std::vector<MoverSpec> movers;
};

struct UavSpec {
  bool present = true;
  QuadrotorShape shape;
  TrajectorySpec trajectory;
  std::vector<Interval> hidden;  // the UAV is taken out of the scene (a forced loss)
};

// What one track changes of the suite's sensor.
struct TrackSensor {
  std::optional<driver::DataType> data_type;  // e.g. dual return (4 or 5)
  driver::TimestampType timestamp = driver::TimestampType::none;
  std::optional<std::int64_t> t0_ns;  // sensor clock at t = 0 (PTP: ns of the PTP timescale)
  double packet_loss = 0.0;           // share of data datagrams lost on the way
};

struct TrackSpec {
  std::string name;
  std::string description;
  std::string scene;  // a key of SuiteSpec::scenes
  double duration_s = 10.0;
  UavSpec uav;
  TrackSensor sensor;
  // Where an evaluation starts the track from the truth, s from the track start; unset: where
  // the UAV is first visible (VisibilityFacts::first_visible_s). For a UAV far enough that it
  // returns less than a point per scan, which "first visible" (3 returns in 0.1 s) only sees
  // nearer.
  std::optional<double> known_start_s;
};

struct SuiteSpec {
  std::string name;
  std::uint64_t seed = 1;
  SensorConfig sensor;
  driver::DataType data_type = driver::DataType::extended_cartesian;
  double truth_rate_hz = 200.0;
  std::int64_t capture_t0_ns = 1'767'225'600'000'000'000;  // host clock of the first record
  std::map<std::string, SceneSpec> scenes;
  std::vector<TrackSpec> tracks;
};

struct SuiteLoad {
  std::optional<SuiteSpec> suite;
  std::vector<std::string> errors;  // "FILE:LINE:COL: KEY: expected FORM, got VALUE"
};

SuiteLoad load_suite_file(const std::string& path);
SuiteLoad load_suite_text(const std::string& yaml_text, const std::string& source);

// The scene of one track with its UAV (if present); error set when a trajectory cannot be flown.
std::optional<Scene> build_scene(const SceneSpec& scene, const UavSpec& uav, std::string& error);

}  // namespace uavtrack::horizon
