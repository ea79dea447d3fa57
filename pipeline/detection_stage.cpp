#include "detection_stage.hpp"

#include <stdexcept>

namespace uavtrack::pipeline {

core::ConfigErrors validate(const DetectionStageConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "detect.integrate_scans", c.integrate_scans, 1, 1000);
  core::check_range(e, "detect.every_scans", c.every_scans, 1, 1000);
  core::check_range(e, "detect.handoff_scans", c.handoff_scans, 0, 999);
  for (core::ConfigError x : detect::validate(c.image)) {
    x.parameter = "detect.image." + x.parameter;
    e.push_back(std::move(x));
  }
  for (core::ConfigError x : detect::validate(c.builtin)) {
    x.parameter = "detect.builtin." + x.parameter;
    e.push_back(std::move(x));
  }
  return e;
}

DetectionStage::DetectionStage(const DetectionStageConfig& config)
    : c_(config),
      detector_(config.make_detector ? config.make_detector()
                                     : std::make_unique<detect::BuiltinDetector>(config.builtin)) {
  if (!detector_) throw std::invalid_argument("detection stage: make_detector made no detector");
}

std::optional<detect::Detection> DetectionStage::on_scan(const core::ScanView& scan, bool run) {
  if (!keep(scan, run)) return std::nullopt;
  return detect(scan.t_ns);
}

bool DetectionStage::keep(const core::ScanView& scan, bool run) {
  KeptScan buf;
  if (!spare_.empty()) {
    buf = std::move(spare_.back());
    spare_.pop_back();
  }
  buf.points.assign(scan.points.begin(), scan.points.end());
  buf.pixels.clear();
  scans_.push_back(std::move(buf));
  // A deque keeps its elements in place when it grows at the back: held, the scans a run reads
  // stay where they are, and the oldest are dropped once the hold ends.
  while (!hold_ && static_cast<int>(scans_.size()) > c_.integrate_scans) {
    spare_.push_back(std::move(scans_.front()));
    scans_.pop_front();
  }
  ++scans_seen_;
  if (!run || scans_seen_ % static_cast<std::uint64_t>(c_.every_scans) != 0) return false;
  // What the run reads, fixed now: the deque's own structure changes as scans are kept.
  run_scans_.clear();
  for (KeptScan& s : scans_) run_scans_.push_back(&s);
  return true;
}

void DetectionStage::hold(bool on) { hold_ = on; }

std::optional<detect::Detection> DetectionStage::detect(core::TimeNs t_ns) {
  if (last_image_) detect::recycle(std::move(*last_image_), workspace_);
  last_image_ = image_of(run_scans_, t_ns, run_content());
  ++counters_.runs;
  auto d = detector_->detect(*last_image_);
  if (d) ++counters_.detections;
  return d;
}

detect::RangeImageContent DetectionStage::run_content() const {
  return c_.build_pixels ? detect::RangeImageContent::pixels : detector_->reads();
}

detect::RangeImage DetectionStage::image(core::TimeNs t_ns, detect::RangeImageContent content) {
  std::vector<KeptScan*> scans;
  for (KeptScan& s : scans_) scans.push_back(&s);
  return image_of(scans, t_ns, content);
}

detect::RangeImage DetectionStage::image_of(std::span<KeptScan* const> scans, core::TimeNs t_ns,
                                            detect::RangeImageContent content) {
  std::size_t n = 0;
  for (const KeptScan* s : scans) n += s->points.size();
  all_.clear();
  all_pixels_.clear();
  if (all_.capacity() < n) {  // headroom: images vary in size, and a megabyte moved faults anew
    all_.reserve(n + n / 4);
    all_pixels_.reserve(n + n / 4);
  }
  for (KeptScan* s : scans) {
    if (s->pixels.size() != s->points.size())
      detect::project_points(s->points, c_.image, s->pixels);
    all_.insert(all_.end(), s->points.begin(), s->points.end());
    all_pixels_.insert(all_pixels_.end(), s->pixels.begin(), s->pixels.end());
  }
  return detect::build_range_image(all_, all_pixels_, c_.image, t_ns, workspace_, content);
}

}  // namespace uavtrack::pipeline
