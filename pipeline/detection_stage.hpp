#pragma once
// Automatic initialisation: keeps the last integrate_scans scans and, while no track runs, builds a
// range image from them every every_scans scans and asks the detector. Fed with the assembled
// scans only, so replay gives the same detections as live. keep() runs on the tracker thread;
// detect() may run on another (DetectionWorker) while the tracker thread keeps scans.

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/core/scan.hpp"
#include "uavtrack/detect/builtin_detector.hpp"
#include "uavtrack/detect/detector.hpp"
#include "uavtrack/detect/range_image.hpp"

namespace uavtrack::pipeline {

struct DetectionStageConfig {
  bool enabled = false;      // start a track from detections while none has been started
  bool reacquire = true;     // ... and again after a track is lost
  int integrate_scans = 30;  // the paper: 30
  int every_scans = 10;      // a detection run every this many scans while no track runs
  // A run's answer is taken this many scans after the scan it looked at, and the run works on a
  // thread of its own meanwhile, so that the tracker thread publishes those scans' states on time
  // (at most every_scans - 1 is used: the answer comes before the next run is due). 0: the run
  // works on the tracker thread and its answer is taken at once.
  int handoff_scans = 3;
  detect::RangeImageConfig image;
  detect::BuiltinDetectorConfig builtin;
  // Another detector (e.g. YOLOv5); empty: the built-in one.
  std::function<std::unique_ptr<detect::Detector>()> make_detector;
  // Build every run's image with its pixels even when the detector reads only the points (the
  // detect command's saved images); otherwise a run builds what the detector reads.
  bool build_pixels = false;
  // Why make_detector cannot make its detector (e.g. a YOLO model file that does not load);
  // empty: it can. Commands check it before they start.
  std::string detector_error;
};
core::ConfigErrors validate(const DetectionStageConfig& c);

struct DetectionCounters {
  std::uint64_t runs = 0;
  std::uint64_t detections = 0;
};

class DetectionStage {
 public:
  explicit DetectionStage(const DetectionStageConfig& config);

  // Every scan, in order. run: no track is running, a detection may be made now. Returns the
  // detection of this scan's run, if there was a run and it found the UAV.
  std::optional<detect::Detection> on_scan(const core::ScanView& scan, bool run);
  // The same in two steps. keep: every scan, in order; true when a run is due on this scan.
  bool keep(const core::ScanView& scan, bool run);
  // The run on the scans kept (t_ns: the last one's time). Between it and its end, keep() may
  // run on another thread while `hold` says so: it then recycles no buffer that detect() reads.
  std::optional<detect::Detection> detect(core::TimeNs t_ns);
  void hold(bool on);
  // Builds the range image of the scans kept (for the detect command and the benchmark; not while
  // a run is in flight).
  detect::RangeImage image(core::TimeNs t_ns,
                           detect::RangeImageContent content = detect::RangeImageContent::pixels);
  // What a run builds: the pixels when the detector reads them or build_pixels asks for them.
  detect::RangeImageContent run_content() const;
  // The image of the last run, until the next run (which reuses its buffers).
  const detect::RangeImage* last_image() const { return last_image_ ? &*last_image_ : nullptr; }
  detect::Detector& detector() { return *detector_; }
  // The tracker's static scene, for a detector that uses one.
  void use_static_scene(const core::StaticScene* scene) { detector_->use_static_scene(scene); }
  const DetectionCounters& counters() const { return counters_; }
  const DetectionStageConfig& config() const { return c_; }

 private:
  // A scan kept, and the pixel of each of its points once a run has projected it: a scan lies in
  // integrate_scans / every_scans images, and is projected for the first of them only.
  struct KeptScan {
    std::vector<core::Point> points;
    std::vector<int> pixels;  // empty until projected
  };
  detect::RangeImage image_of(std::span<KeptScan* const> scans, core::TimeNs t_ns,
                              detect::RangeImageContent content);

  DetectionStageConfig c_;
  std::unique_ptr<detect::Detector> detector_;
  std::deque<KeptScan> scans_;
  std::vector<KeptScan> spare_;  // recycled scan buffers
  std::uint64_t scans_seen_ = 0;
  bool hold_ = false;
  // The scans of the run due; a deque's elements stay in place as it grows at the back.
  std::vector<KeptScan*> run_scans_;
  std::optional<detect::RangeImage> last_image_;
  // Reused by the builds: the concatenated scans and pixels, the range image's scratch buffers.
  std::vector<core::Point> all_;
  std::vector<int> all_pixels_;
  detect::RangeImageWorkspace workspace_;
  DetectionCounters counters_;
};

}  // namespace uavtrack::pipeline
