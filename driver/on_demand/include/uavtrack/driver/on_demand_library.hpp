#pragma once
// A system library opened where it is first used instead of when the process starts. The dynamic
// loader maps a linked library and everything it pulls in at every start, `uavtrack --help`
// included: libpcap brings D-Bus, libsystemd the compressors, libcap and libgcrypt. Opened on
// demand, only the commands that read captures or talk to systemd pay for it.

#include <string>

namespace uavtrack::driver {

class OnDemandLibrary {
 public:
  // soname: the file the dynamic loader looks for (UAVTRACK_*_SONAME, read off the library the
  // build found); package: the Debian package that ships it, named in the error.
  OnDemandLibrary(const char* soname, const char* package);
  ~OnDemandLibrary();  // keeps the library loaded: functions taken from it stay valid
  OnDemandLibrary(const OnDemandLibrary&) = delete;
  OnDemandLibrary& operator=(const OnDemandLibrary&) = delete;

  // Sets fn to the library's function `name` (F: its type, as the library's header declares it).
  // Once an error is recorded, every later call leaves fn null and the first error stands.
  template <class F>
  void bind(F*& fn, const char* name) {
    fn = reinterpret_cast<F*>(address_of(name));
  }

  // Empty while the library and every function bound so far were found; else what was missing,
  // with the package to install.
  const std::string& error() const { return error_; }

 private:
  void* address_of(const char* name);

  void* handle_ = nullptr;
  std::string soname_;
  std::string error_;
};

}  // namespace uavtrack::driver
