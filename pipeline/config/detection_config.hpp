#pragma once
// The pipeline's automatic initialisation from the daemon's configuration.

#include <memory>
#include <stdexcept>
#include <string>

#include "daemon_config.hpp"
#include "detection_stage.hpp"
#include "opencv_module_loader.hpp"

namespace uavtrack::config {

inline pipeline::DetectionStageConfig detection_config(const DaemonConfig& c) {
  pipeline::DetectionStageConfig d;
  d.enabled = c.track.init_mode == InitMode::detect;
  d.reacquire = c.track.reacquire;
  d.integrate_scans = c.detect.integrate_scans;
  d.every_scans = c.detect.every_scans;
  d.handoff_scans = c.detect.handoff_scans;
  d.image = c.detect.image;
  d.builtin = c.detect.builtin;
  if (c.detect.detector == DetectorKind::yolo) {
    // The model is loaded here, once, so that a file that does not load stops the start
    // (detector_error names it); the stage takes this detector when it is built.
    const detect::YoloConfig yolo = c.detect.yolo;
    const detect::ClusterConfig cluster = c.detect.builtin.cluster;
    const detect::UavSizeConfig size = c.detect.builtin.uav;
    // The same height above the ground as the built-in detector asks for.
    const detect::GroundClearanceConfig ground{c.detect.builtin.min_clearance_m,
                                               c.detect.builtin.ground_search_m};
    std::string error;
    const detect::OpenCvModule* opencv = opencv_module(error);
    if (!opencv) {
      d.detector_error = "detect.detector yolo: " + error;
      d.make_detector = [error]() -> std::unique_ptr<detect::Detector> {
        throw std::runtime_error(error);
      };
      return d;
    }
    const auto make = opencv->make_yolo_detector;
    auto loaded = std::make_shared<detect::DetectorLoad>(make(yolo, cluster, size, ground));
    d.detector_error = loaded->error;
    d.make_detector = [loaded, make, yolo, cluster, size,
                       ground]() -> std::unique_ptr<detect::Detector> {
      if (loaded->detector) return std::move(loaded->detector);
      detect::DetectorLoad again = make(yolo, cluster, size, ground);
      if (!again.detector) throw std::runtime_error(again.error);
      return std::move(again.detector);
    };
  }
  return d;
}

}  // namespace uavtrack::config
