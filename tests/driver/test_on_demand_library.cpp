// OnDemandLibrary: a system library and its functions, opened where first used.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>

#include "uavtrack/driver/on_demand_library.hpp"

using uavtrack::driver::OnDemandLibrary;

TEST_CASE("a function of an installed library is found and called") {
  OnDemandLibrary lib("libc.so.6", "libc6");
  decltype(&::getpid) get_pid = nullptr;
  lib.bind(get_pid, "getpid");
  REQUIRE(lib.error().empty());
  REQUIRE(get_pid != nullptr);
  CHECK(get_pid() == ::getpid());
}

TEST_CASE("a library that is not installed is named with the package that ships it") {
  OnDemandLibrary lib("libuavtrack-absent.so.7", "libuavtrack-absent7");
  decltype(&::getpid) get_pid = &::getpid;
  lib.bind(get_pid, "getpid");
  CHECK(get_pid == nullptr);
  CHECK(lib.error().rfind("libuavtrack-absent.so.7 did not load (", 0) == 0);
  CHECK(lib.error().find("install Debian's package libuavtrack-absent7") != std::string::npos);
}

TEST_CASE("a missing function is named, and the first error stands") {
  OnDemandLibrary lib("libc.so.6", "libc6");
  decltype(&::getpid) missing = &::getpid;
  lib.bind(missing, "uavtrack_no_such_function");
  CHECK(missing == nullptr);
  const std::string first = lib.error();
  CHECK(first.find("libc.so.6 has no function uavtrack_no_such_function") == 0);
  decltype(&::getpid) get_pid = &::getpid;
  lib.bind(get_pid, "getpid");  // present, but the library is already known to be unusable
  CHECK(get_pid == nullptr);
  CHECK(lib.error() == first);
}
