// The states a replay of the bundled captures writes, pinned by a hash of the TUM file: a change
// meant to make the pipeline faster must leave every state byte for byte as it was. A change that
// alters the states on purpose replaces the pinned value with the one printed here and says why.

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdio>
#include <string>

#include "file_text.hpp"
#include "program_output.hpp"
#include "temp_dir.hpp"

namespace {

// FNV-1a, 64 bits: a change of any byte changes it.
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

struct Pinned {
  const char* name;
  const char* args;  // after the capture's path
  const char* hash;
};

}  // namespace

TEST_CASE("replaying the bundled captures gives the pinned states") {
  const Pinned pinned = GENERATE(
      Pinned{"circle.pcap", "--init 14,0,1.5", "98045e7f7963247f"},
      Pinned{"pass.pcap", "--init 8,-8,2 --init-velocity 0,8,0", "2027ab896d994e27"},
      Pinned{"circle.pcap", "", "b87d0644afc0f2b8"});  // no start: the detector starts the track
  TempDir dir("replay-pinned");
  const std::string out = dir.file("states.tum");
  const daemon_test::Output replay =
      daemon_test::run_program(std::string(UAVTRACK_BINARY) + " replay " + UAVTRACK_SAMPLES + "/" +
                               pinned.name + " " + pinned.args + " --quiet --out " + out);
  INFO(pinned.name << " " << pinned.args << "\n" << replay.text);
  REQUIRE(replay.exit_code == 0);
  const std::string states = read_file_text(out);
  CHECK(states.size() > 1000);
  CHECK(hex(fnv1a(states)) == pinned.hash);
}
