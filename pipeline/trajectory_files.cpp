#include "trajectory_files.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>

namespace uavtrack::pipeline {

OutputFile::OutputFile(const std::string& path) : f_(std::fopen(path.c_str(), "w")) {
  if (f_ == nullptr) error_ = path + ": " + std::strerror(errno);
}

OutputFile::~OutputFile() {
  if (f_ != nullptr) std::fclose(f_);
}

namespace {
// Heading about z as a quaternion; the identity where the model has no heading.
void heading_quaternion(const core::TrackState& s, double q[4]) {
  const double half = s.has_heading ? 0.5 * s.heading_rad : 0.0;
  q[0] = 0.0;
  q[1] = 0.0;
  q[2] = std::sin(half);
  q[3] = std::cos(half);
}

// Sensor time in seconds, printed from the integer nanoseconds without rounding through a float.
void print_time(std::FILE* f, core::TimeNs t) {
  const char* sign = t < 0 ? "-" : "";
  const long long a = t < 0 ? -t : t;
  std::fprintf(f, "%s%lld.%09lld", sign, a / 1'000'000'000LL, a % 1'000'000'000LL);
}
}  // namespace

void TumWriter::on_state(const PublishedState& p) {
  const core::TrackState& s = p.state;
  if (!s.has_estimate) return;
  double q[4];
  heading_quaternion(s, q);
  print_time(out_, s.t_ns);
  std::fprintf(out_, " %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", s.position.x(), s.position.y(),
               s.position.z(), q[0], q[1], q[2], q[3]);
  ++lines_;
}

CsvWriter::CsvWriter(std::FILE* out) : out_(out) {
  std::fprintf(out_,
               "t,seq,status,x,y,z,vx,vy,vz,var_x,var_y,var_z,var_vx,var_vy,var_vz,speed,heading,"
               "turn_rate,omega,ast_window,ast_points,ast_measured,adt_window,adt_points,"
               "adt_measured,end_reason\n");
}

void CsvWriter::on_state(const PublishedState& p) {
  const core::TrackState& s = p.state;
  print_time(out_, s.t_ns);
  std::fprintf(out_, ",%llu,%s", static_cast<unsigned long long>(p.sequence),
               core::to_string(s.status));
  if (s.has_estimate) {
    std::fprintf(out_, ",%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", s.position.x(), s.position.y(),
                 s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z());
    for (int i = 0; i < 6; ++i) std::fprintf(out_, ",%.3e", s.covariance(i, i));
    std::fprintf(out_, ",%.4f", s.speed_mps);
    if (s.has_heading) {
      std::fprintf(out_, ",%.5f,%.5f", s.heading_rad, s.turn_rate_radps);
    } else {
      std::fprintf(out_, ",,");
    }
  } else {
    std::fprintf(out_, ",,,,,,,,,,,,,,,");  // 15 empty estimate columns
  }
  std::fprintf(out_, ",%.4f,%d,%d,%d,%d,%d,%d,%s\n", s.omega, s.ast.window_scans, s.ast.points,
               s.ast.measured ? 1 : 0, s.adt.window_scans, s.adt.points, s.adt.measured ? 1 : 0,
               s.end_reason == core::EndReason::none ? "" : core::to_string(s.end_reason));
}

}  // namespace uavtrack::pipeline
