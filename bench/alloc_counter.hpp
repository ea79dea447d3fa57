#pragma once
// Counts heap allocations of the whole program (the global operator new is replaced).

#include <cstdint>

namespace uavtrack::bench {

std::uint64_t allocation_count();

}  // namespace uavtrack::bench
