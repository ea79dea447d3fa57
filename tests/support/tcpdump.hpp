#pragma once
// Test support: the real tcpdump recording loopback traffic, and reading files whole.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

extern char** environ;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// tcpdump on lo writing the UDP datagrams to one port into `out`, until stop().
class Tcpdump {
 public:
  Tcpdump(const std::string& out, const std::string& log, std::uint16_t port) {
    const std::string filter = "udp and dst port " + std::to_string(port);
    const std::string cmd = "exec tcpdump -i lo -n -U --immediate-mode -B 16384 -Z root -w '" +
                            out + "' '" + filter + "' 2>'" + log + "'";
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    REQUIRE(posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) ==
            0);
    // tcpdump says "listening on lo" once it captures.
    for (int i = 0; i < 100 && slurp(log).find("listening on") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    INFO(slurp(log));
    REQUIRE(slurp(log).find("listening on") != std::string::npos);
  }
  // Stops it and returns its exit status.
  int stop() {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the last packets land
    kill(pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }
  ~Tcpdump() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

 private:
  pid_t pid_ = -1;
};
