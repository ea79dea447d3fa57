#pragma once
// The suite `uavtrack emulate` streams by default (tools/sim/emulator-demo.yaml, built into the
// program so that an installed binary has it): one track, a quadrotor circling over open ground.

namespace uavtrack::horizon {

// The suite file's text, for load_suite_text().
const char* demo_suite_yaml();
inline constexpr const char* kDemoSuiteSource = "built-in emulator-demo.yaml";

}  // namespace uavtrack::horizon
