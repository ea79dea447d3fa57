// `uavtrack-bench pipeline` in short: the live path from an emulated Horizon to LCM produces
// states and figures that are numbers (never timing bounds: those are printed, not asserted).

#include <catch2/catch.hpp>
#include <cmath>

#include "pipeline_bench.hpp"

using namespace uavtrack::bench;

namespace {
void check_phase(const PipelinePhaseResult& p) {
  CHECK(p.packets > 0);
  CHECK(p.states > 0);
  CHECK(p.tracking_states <= p.states);
  CHECK(std::isfinite(p.latency_p50_ms));
  CHECK(p.latency_p50_ms > 0.0);
  CHECK(p.latency_p50_ms <= p.latency_p99_ms);
  CHECK(p.latency_p99_ms <= p.latency_max_ms);
  CHECK(std::isfinite(p.cpu_percent));
  CHECK(p.cpu_percent > 0.0);
  CHECK(p.socket_drops >= -1);
}
}  // namespace

TEST_CASE("a short pipeline benchmark tracks the emulated target and reports its figures") {
  PipelineBenchOptions o;
  o.seconds = 1.0;
  o.soak_seconds = 1.0;
  o.soak_rate_scale = 10.0;
  const PipelineBenchResult r = run_pipeline_bench(o);
  REQUIRE(r.error.empty());
  CHECK(r.lcm_url == "memq://");
  check_phase(r.nominal);
  check_phase(r.soak);
  CHECK(r.nominal.rate_scale == 1.0);
  CHECK(r.soak.rate_scale == 10.0);
  // The soak sends ten times the packets per second; its states run ten times faster too.
  CHECK(r.soak.packets > 3 * r.nominal.packets);
  CHECK(r.nominal.tracking_states > 0);
  CHECK(r.rss_mb_before > 0.0);
  CHECK(r.peak_rss_mb >= r.peak_rss_mb_nominal);
  CHECK(r.peak_rss_mb_nominal > 0.0);
  const std::string json = to_json(r);
  CHECK(json.find("\"latency_p99_ms\"") != std::string::npos);
  CHECK(json.find("\"soak\"") != std::string::npos);
  CHECK(to_text(r).find("target") != std::string::npos);
}
