// The allocator policy of uavtrack and uavtrack-bench: a freed megabyte buffer stays with the
// process for the next allocation instead of going back to the kernel.
#include <malloc.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>

#include "memory_policy.hpp"

// AddressSanitizer's allocator replaces glibc's and ignores its settings.
#if defined(__SANITIZE_ADDRESS__)
#define UAVTRACK_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UAVTRACK_TEST_SANITIZED 1
#endif
#endif

TEST_CASE("after keep_freed_memory a large buffer comes from the heap and stays when freed") {
  const bool set = uavtrack::config::keep_freed_memory();
#ifndef UAVTRACK_TEST_SANITIZED
  REQUIRE(set);
#else
  (void)set;  // AddressSanitizer's mallopt refuses glibc's settings: the buffer is checked alone
#endif
  constexpr std::size_t kSize = 8 * 1024 * 1024;  // far above glibc's first threshold, 128 KiB
  [[maybe_unused]] const struct mallinfo2 before = mallinfo2();  // unread under ASan
  void* p = std::malloc(kSize);
  REQUIRE(p != nullptr);
  std::memset(p, 1, kSize);
#ifndef UAVTRACK_TEST_SANITIZED
  const struct mallinfo2 held = mallinfo2();
  CHECK(held.hblkhd == before.hblkhd);  // no mapping of its own
  CHECK(held.arena >= before.arena + kSize);
#endif
  std::free(p);
#ifndef UAVTRACK_TEST_SANITIZED
  const struct mallinfo2 after = mallinfo2();
  CHECK(after.arena >= before.arena + kSize);  // the heap was not trimmed
  CHECK(after.fordblks >= before.fordblks + kSize);
#endif
}
