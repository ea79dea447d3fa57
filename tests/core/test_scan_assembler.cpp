#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "uavtrack/core/scan_assembler.hpp"

using namespace uavtrack::core;

namespace {
struct Emitted {
  TimeNs t;
  std::vector<TimeNs> point_times;
};

struct Collector {
  std::vector<Emitted> scans;
  void operator()(const ScanView& s) {
    Emitted e{s.t_ns, {}};
    for (const Point& p : s.points) e.point_times.push_back(p.t_ns);
    scans.push_back(e);
  }
};

Point at(TimeNs t) { return Point{1.0F, 2.0F, 3.0F, 0, 0, t}; }
constexpr TimeNs kMs = 1'000'000;
}  // namespace

TEST_CASE("points are cut into 10 ms scans stamped at the end of their period") {
  ScanAssembler a;
  Collector out;
  const std::vector<Point> pts = {at(1 * kMs), at(9 * kMs), at(10 * kMs), at(19 * kMs + 999'999),
                                  at(20 * kMs)};
  a.add(pts, out);
  REQUIRE(out.scans.size() == 2);
  CHECK(out.scans[0].t == 10 * kMs);
  CHECK(out.scans[0].point_times == std::vector<TimeNs>{1 * kMs, 9 * kMs});
  CHECK(out.scans[1].t == 20 * kMs);
  CHECK(out.scans[1].point_times.size() == 2);
  a.flush(out);  // the open scan [20, 30) with one point
  REQUIRE(out.scans.size() == 3);
  CHECK(out.scans[2].t == 30 * kMs);
  CHECK(a.counters().scans == 3);
}

TEST_CASE("the cut does not depend on how the points are split into calls") {
  std::vector<Point> pts;
  for (TimeNs t = 3 * kMs; t < 95 * kMs; t += 417'000) pts.push_back(at(t));
  ScanAssembler whole, pieces;
  Collector a, b;
  whole.add(pts, a);
  for (std::size_t i = 0; i < pts.size(); i += 7)
    pieces.add(std::span<const Point>(pts).subspan(i, std::min<std::size_t>(7, pts.size() - i)), b);
  REQUIRE(a.scans.size() == b.scans.size());
  for (std::size_t i = 0; i < a.scans.size(); ++i) {
    CHECK(a.scans[i].t == b.scans[i].t);
    CHECK(a.scans[i].point_times == b.scans[i].point_times);
  }
}

TEST_CASE("a silence is filled with empty scans, a long one is a jump") {
  ScanAssemblerConfig c;
  c.max_gap_scans = 5;
  ScanAssembler a(c);
  Collector out;
  const std::vector<Point> pts = {at(5 * kMs), at(45 * kMs)};  // periods 1-3 empty
  a.add(pts, out);
  REQUIRE(out.scans.size() == 4);
  CHECK(out.scans[0].t == 10 * kMs);
  CHECK(out.scans[1].t == 20 * kMs);
  CHECK(out.scans[1].point_times.empty());
  CHECK(out.scans[3].t == 40 * kMs);
  CHECK(a.counters().empty_scans == 3);
  const std::vector<Point> later = {at(500 * kMs)};  // 45 empty periods > 5
  a.add(later, out);
  CHECK(out.scans.size() == 5);
  CHECK(a.counters().jumps == 1);
}

TEST_CASE("late points are dropped and counted, a clock reset starts again") {
  ScanAssembler a;
  Collector out;
  const std::vector<Point> pts = {at(25 * kMs), at(31 * kMs), at(29 * kMs), at(32 * kMs)};
  a.add(pts, out);
  CHECK(a.counters().late_points == 1);
  REQUIRE(out.scans.size() == 1);
  CHECK(out.scans[0].point_times == std::vector<TimeNs>{25 * kMs});
  const std::vector<Point> reboot = {at(2 * kMs)};  // 30 ms back: within max_gap, still late
  a.add(reboot, out);
  CHECK(a.counters().late_points == 2);
  const std::vector<Point> far_back = {at(-5'000 * kMs)};
  a.add(far_back, out);
  CHECK(a.counters().jumps == 1);
  a.flush(out);
  CHECK(out.scans.back().t == -4'990 * kMs);
}

TEST_CASE("scan assembler configuration is validated by name") {
  ScanAssemblerConfig c;
  c.period_ns = 0;
  const ConfigErrors e = validate(c);
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "scan.period_ns");
}

TEST_CASE("points stamped beyond 2^62 ns are dropped as late, not wrapped") {
  ScanAssembler a;
  Collector out;
  const std::vector<Point> pts = {at(5 * kMs), at(std::numeric_limits<TimeNs>::max()),
                                  at(std::numeric_limits<TimeNs>::min()), at(6 * kMs)};
  a.add(pts, out);
  CHECK(a.counters().late_points == 2);
  a.flush(out);
  REQUIRE(out.scans.size() == 1);
  CHECK(out.scans[0].point_times.size() == 2);
}
