#pragma once
// The bags of write_test_bags.py, written once per test executable by Debian's python3-rosbag,
// and the values the script puts into them.

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "temp_dir.hpp"

namespace bag_fixture {

inline constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;
inline constexpr std::int64_t kPeriod = 100'000'000;
inline constexpr int kPoints = 240;
inline constexpr int kMessages = 12;

inline float x_of(int i, int j) { return static_cast<float>(2 + 0.01 * i + 0.001 * j); }
inline float y_of(int, int j) { return static_cast<float>(-0.002 * j); }
inline float z_of(int i, int) { return static_cast<float>(0.5 + 0.01 * i); }

// The folder holding the bags (written on first use).
inline const TempDir& bags() {
  static const TempDir dir("bags");
  static const int written = [] {
    const std::string cmd = std::string(UAVTRACK_DEBIAN_PYTHON) + " '" + UAVTRACK_TEST_BAG_SCRIPT +
                            "' '" + dir.path.string() + "'";
    return std::system(cmd.c_str());
  }();
  REQUIRE(written == 0);
  return dir;
}

inline std::string bag(const std::string& name) { return bags().file(name); }

}  // namespace bag_fixture
