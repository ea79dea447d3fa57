#include "reference_tracker.hpp"

#include <nanoflann.hpp>

#include "uavtrack/core/weighting.hpp"

namespace uavtrack::bench {

namespace {
struct CloudAdaptor {
  const std::vector<core::Point>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? pts[i].x : (dim == 1 ? pts[i].y : pts[i].z);
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                        CloudAdaptor, 3>;
}  // namespace

ReferenceTracker::ReferenceTracker(int sparse_scans, int dense_scans, double radius_m)
    : sparse_scans_(sparse_scans), dense_scans_(dense_scans), radius_m_(radius_m) {}

void ReferenceTracker::start(const Eigen::Vector3d& p) {
  sparse_.x << p, 0, 0, 0;
  sparse_.P = core::KfCv::Mat::Identity() * 0.01;
  dense_ = sparse_;
}

void ReferenceTracker::track(core::Gaussian<core::KfCv>& filter, int scans, core::TimeNs t,
                             double dt) {
  core::ProcessNoise q;
  if (dt > 0.0) core::predict(filter, dt, q);
  cloud_.clear();
  for (int i = 0; i < scans && i < static_cast<int>(window_.size()); ++i) {
    const auto& s = window_[window_.size() - 1 - static_cast<std::size_t>(i)];
    cloud_.insert(cloud_.end(), s.begin(), s.end());
  }
  CloudAdaptor adaptor{cloud_};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));  // builds the index
  const Eigen::Vector3d c = core::KfCv::position(filter.x);
  const float query[3] = {static_cast<float>(c.x()), static_cast<float>(c.y()),
                          static_cast<float>(c.z())};
  std::vector<std::pair<std::uint32_t, float>> hits;
  tree.radiusSearch(query, static_cast<float>(radius_m_ * radius_m_), hits,
                    nanoflann::SearchParams());
  core::WeightedMean mean(c);
  core::WeightingConfig w;
  for (const auto& [i, d2] : hits) {
    const double age = core::to_seconds(t - cloud_[i].t_ns);
    mean.add(cloud_[i], core::decay_weight(w, age, 0.0), age);
  }
  if (mean.count() == 0) return;
  core::update(filter, core::make_measurement(mean, core::MeasurementNoiseConfig{}), 1e9);
}

Eigen::Vector3d ReferenceTracker::step(const core::ScanView& scan) {
  window_.emplace_back(scan.points.begin(), scan.points.end());
  if (static_cast<int>(window_.size()) > dense_scans_) window_.pop_front();
  const double dt = last_t_ == 0 ? 0.0 : core::to_seconds(scan.t_ns - last_t_);
  last_t_ = scan.t_ns;
  track(sparse_, sparse_scans_, scan.t_ns, dt);
  track(dense_, dense_scans_, scan.t_ns, dt);
  return 0.5 * (core::KfCv::position(sparse_.x) + core::KfCv::position(dense_.x));
}

}  // namespace uavtrack::bench
