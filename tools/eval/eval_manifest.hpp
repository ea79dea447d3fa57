#pragma once
// `uavtrack eval --manifest FILE.yaml`: a list of recordings of any kind with their ground truth,
// evaluated together into one table. Paths are relative to the manifest's folder.
//
//   recordings:
//     - file: flight1.bag                        # pcap/pcapng, ROS 1 bag or .lvx
//       name: flight1                            # optional; default: the file's stem
//       topic: /avia/livox/lidar                 # a bag's LiDAR topic, when it has several
//       truth_topic: /vrpn_client_node/uav/pose  # motion capture in the bag (world frame), or
//       truth: flight1.tum                       # a TUM file (sensor frame unless transformed)
//       truth_transform: [x, y, z, qx, qy, qz, qw]  # world to sensor (or 16 numbers, a 4x4)
//       time_offset: 0.0                         # s, sensor - truth clock (default: estimated)
//       init: [x, y, z]                          # start of the track, sensor frame

#include <string>
#include <vector>

#include "eval_capture.hpp"

namespace uavtrack::eval {

// The recordings of the manifest; error names the file, line, key and the form expected.
CaptureList read_manifest(const std::string& path);

}  // namespace uavtrack::eval
