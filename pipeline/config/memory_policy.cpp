#include "memory_policy.hpp"

#include <malloc.h>

#include <climits>

namespace uavtrack::config {

bool keep_freed_memory() {
  // Setting the threshold also stops glibc's adjusting it from the sizes freed so far.
  const bool mapped = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;  // 2 GiB free at the top: never
  return mapped && trim;
}

}  // namespace uavtrack::config
