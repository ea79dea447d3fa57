#include "uavtrack/driver/on_demand_library.hpp"

#include <dlfcn.h>

namespace uavtrack::driver {

OnDemandLibrary::OnDemandLibrary(const char* soname, const char* package) : soname_(soname) {
  handle_ = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    error_ = std::string(soname) + " did not load (" + (why ? why : "dlopen failed") +
             "); install Debian's package " + package;
  }
}

OnDemandLibrary::~OnDemandLibrary() = default;

void* OnDemandLibrary::address_of(const char* name) {
  if (!error_.empty()) return nullptr;
  dlerror();  // clears an earlier error, so that a null from dlsym is told apart from a failure
  void* address = dlsym(handle_, name);
  if (address == nullptr) {
    const char* why = dlerror();
    error_ = soname_ + " has no function " + name + (why ? std::string(" (") + why + ")" : "") +
             ": not the version this build was made with";
  }
  return address;
}

}  // namespace uavtrack::driver
