#include "uavtrack/core/dual_tracker.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "uavtrack/core/ekf_ctrv.hpp"
#include "uavtrack/core/gather.hpp"
#include "uavtrack/core/gating.hpp"
#include "uavtrack/core/gaussian_filter.hpp"
#include "uavtrack/core/imm.hpp"
#include "uavtrack/core/kf_cv.hpp"
#include "uavtrack/core/uav_mode.hpp"

namespace uavtrack::core {

const char* to_string(TrackStatus s) {
  switch (s) {
    case TrackStatus::waiting:
      return "waiting";
    case TrackStatus::tracking:
      return "tracking";
    case TrackStatus::coasting:
      return "coasting";
    case TrackStatus::lost:
      return "lost";
  }
  return "unknown";
}

const char* to_string(EndReason r) {
  switch (r) {
    case EndReason::none:
      return "none";
    case EndReason::no_points:
      return "no_points";
    case EndReason::background:
      return "background";
    case EndReason::diverged:
      return "diverged";
  }
  return "unknown";
}

ConfigErrors validate(const DualTrackerConfig& c) {
  ConfigErrors e;
  const auto append = [&e](ConfigErrors more) { e.insert(e.end(), more.begin(), more.end()); };
  check_range(e, "window_capacity", c.window_capacity, 1, 1000);
  append(validate(c.ast, "ast", c.window_capacity));
  append(validate(c.adt, "adt", c.window_capacity));
  check_range(e, "search_radius_m", c.search_radius_m, 0.0, 10.0);
  check_range(e, "search_sigma", c.search_sigma, 0.0, 10.0);
  check_range(e, "max_search_radius_m", c.max_search_radius_m, 0.01, 20.0);
  check_range(e, "min_points", c.min_points, 1, 100000);
  check_range(e, "gate_probability", c.gate_probability, 0.5, 1.0 - 1e-12);
  check_range(e, "lost_after_s", c.lost_after_s, 0.0, 3600.0);
  check_range(e, "lost_after_points", c.lost_after_points, 0.1, 1e6);
  check_range(e, "max_lost_after_s", c.max_lost_after_s, c.lost_after_s, 3600.0);
  check_range(e, "mode_margin_m", c.mode_margin_m, 0.0, 5.0);
  check_range(e, "ground_margin_m", c.ground_margin_m, 0.0, 5.0);
  check_range(e, "exclusion_radius_m", c.exclusion_radius_m, 0.0, 10.0);
  check_range(e, "background_end_s", c.background_end_s, 0.0, 3600.0);
  check_range(e, "background_share", c.background_share, 0.0, 1.0);
  if (c.body_offset_m) check_range(e, "body_offset_m", *c.body_offset_m, -1.0, 1.0);
  check_range(e, "body_offset_fraction", c.body_offset_fraction, -1.0, 1.0);
  check_range(e, "body_offset_vertical_m", c.body_offset_vertical_m, -1.0, 1.0);
  check_range(e, "cell_size_m", c.cell_size_m, 0.05, 10.0);
  check_range(e, "bootstrap_scans", c.bootstrap_scans, 0, 10000);
  check_range(e, "index_radius_m", c.index_radius_m, 0.0, 10000.0);
  check_range(e, "clock_reset_s", c.clock_reset_s, 0.01, 1e6);
  append(validate(c.weighting));
  append(validate(c.noise));
  append(validate(c.process));
  append(validate(c.initial));
  append(validate(c.window_policy));
  append(validate(c.scene));
  append(validate(c.imm));
  return e;
}

DualTrackerConfig paper_method(DualTrackerConfig c) {
  c.association = Association::sphere_mean;
  c.static_mask = false;
  c.background_end_s = 0.0;
  c.body_offset_m = 0.0;
  c.body_offset_vertical_m = 0.0;
  c.lifecycle = Lifecycle::fixed;
  c.window_policy.hold_min_points = false;
  return c;
}

double body_offset(const DualTrackerConfig& c) {
  return c.body_offset_m.value_or(c.body_offset_fraction * c.window_policy.uav_size_m);
}

DualTrackerConfig baseline_config(int scans, MotionModel model) {
  DualTrackerConfig c;
  c.model = model;
  c.estimators = Estimators::ast_only;
  c.ast = {scans, scans};
  c.window_policy.speed_term = false;
  return c;
}

namespace {

// The tracking part over a shared scan window, for one motion model.
class ModelTracker {
 public:
  virtual ~ModelTracker() = default;
  virtual void start(const Kinematics& k) = 0;
  // Takes over a running track whose estimate k is of time t: the next scan predicts from t
  // (without t, after a clock restart, it makes no prediction).
  virtual void take_over(const Kinematics& k, std::optional<TimeNs> t, TimeNs last_measured) = 0;
  virtual std::optional<TimeNs> time() const = 0;  // of the estimate
  virtual TimeNs last_measured() const = 0;
  virtual void reset() = 0;
  // The sensor clock restarted: the next scan continues the track without a prediction step.
  virtual void rebase() = 0;
  virtual bool active() const = 0;
  virtual int scans_tracked() const = 0;
  virtual Kinematics estimate() const = 0;
  // Fills out for the scan at t, which the window holds as its newest; scene: the static scene.
  virtual void track(const ScanWindow& window, const StaticScene& scene, TimeNs t, TrackState& out,
                     TrackerCounters& n) = 0;
};

// An estimator's filter: a Gaussian of the model's state, or for imm the IMM of its modes.
template <typename Model>
struct FilterOf {
  using type = Gaussian<Model>;
};
template <>
struct FilterOf<CtCartesian> {
  using type = ImmFilter;
};

template <typename Model>
const Gaussian<Model>& estimate_of(const Gaussian<Model>& g) {
  return g;
}
inline Gaussian<CtCartesian> estimate_of(const ImmFilter& f) { return f.combined(); }
template <typename Model>
void start_filter(Gaussian<Model>& f, const Gaussian<Model>& g) {
  f = g;
}
inline void start_filter(ImmFilter& f, const Gaussian<CtCartesian>& g) { f.start(g); }
template <typename Model>
void reseed_filter(Gaussian<Model>& f, const Gaussian<Model>& g) {
  f = g;
}
inline void reseed_filter(ImmFilter& f, const Gaussian<CtCartesian>& g) { f.reseed(g); }

template <typename Model>
struct Estimator {
  typename FilterOf<Model>::type filter;
  WindowRange range;
  bool active = false;
  int window = 1;
  EstimatorReport report;
};

// A Gaussian over (position, velocity) as the state of Model: the CTRV speed and heading follow
// from the planar velocity by the Jacobian of (|v|, atan2(vy, vx)); the turn rate starts at 0.
template <typename Model>
Gaussian<Model> from_kinematics(const Kinematics& k, const InitialUncertainty& u) {
  Gaussian<Model> g;
  g.x = Model::from_kinematics(k.position, k.velocity);
  if constexpr (std::is_same_v<Model, KfCv>) {
    g.P = k.covariance;
  } else if constexpr (std::is_same_v<Model, CtCartesian>) {
    g.P.setZero();
    g.P.template topLeftCorner<6, 6>() = k.covariance;
    g.P(CtCartesian::kW, CtCartesian::kW) = u.yaw_rate_radps * u.yaw_rate_radps;
  } else {
    const double vx = k.velocity.x(), vy = k.velocity.y();
    const double s2 = std::max(vx * vx + vy * vy, 1e-6), s = std::sqrt(s2);
    Eigen::Matrix<double, EkfCtrv::kDim, 6> J = Eigen::Matrix<double, EkfCtrv::kDim, 6>::Zero();
    J.topLeftCorner<3, 3>().setIdentity();
    J(EkfCtrv::kV, 3) = vx / s;
    J(EkfCtrv::kV, 4) = vy / s;
    J(EkfCtrv::kYaw, 3) = -vy / s2;
    J(EkfCtrv::kYaw, 4) = vx / s2;
    J(EkfCtrv::kVz, 5) = 1.0;
    g.P = J * k.covariance * J.transpose();
    const double yaw_max = u.yaw_rad * u.yaw_rad;  // a hover says nothing of heading
    if (g.P(EkfCtrv::kYaw, EkfCtrv::kYaw) > yaw_max) {
      g.P.row(EkfCtrv::kYaw).setZero();
      g.P.col(EkfCtrv::kYaw).setZero();
      g.P(EkfCtrv::kYaw, EkfCtrv::kYaw) = yaw_max;
    }
    g.P(EkfCtrv::kYawRate, EkfCtrv::kYawRate) = u.yaw_rate_radps * u.yaw_rate_radps;
  }
  return g;
}

Kinematics start_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                            const InitialUncertainty& u) {
  Kinematics k{p, v, Eigen::Matrix<double, 6, 6>::Zero()};
  k.covariance.diagonal() << Eigen::Vector3d::Constant(u.position_m * u.position_m),
      Eigen::Vector3d::Constant(u.velocity_mps * u.velocity_mps);
  return k;
}

template <typename Model>
class TrackerImpl final : public ModelTracker {
 public:
  explicit TrackerImpl(const DualTrackerConfig& c)
      : c_(c),
        gate_(chi_square_gate(c.gate_probability, 3)),
        radius_(c.search_radius_m > 0.0 ? c.search_radius_m : 0.5 * c.window_policy.uav_size_m),
        kernel_(0.5 * c.window_policy.uav_size_m + c.mode_margin_m),
        body_offset_(body_offset(c)) {
    est_[0].range = c.ast;
    est_[1].range = c.adt;
    est_[0].active = c.estimators != Estimators::adt_only;
    est_[1].active = c.estimators != Estimators::ast_only;
    if constexpr (std::is_same_v<Model, CtCartesian>)
      for (auto& e : est_) e.filter = ImmFilter(c.imm);
  }

  void start(const Kinematics& k) override {
    fused_ = from_kinematics<Model>(k, c_.initial);
    for (auto& e : est_) {
      start_filter(e.filter, fused_);
      e.window = window_length(c_.window_policy, e.range, k.position.norm(), k.velocity.norm());
    }
    omega_ = 0.5;
    status_ = TrackStatus::tracking;
    track_started_ = false;  // its time is the next scan's
    scans_tracked_ = 0;
    on_background_since_.reset();
  }

  void take_over(const Kinematics& k, std::optional<TimeNs> t, TimeNs last_measured) override {
    start(k);
    if (!t) return;
    track_started_ = true;
    track_t_ = *t;
    last_measured_t_ = last_measured;
  }
  std::optional<TimeNs> time() const override {
    return track_started_ ? std::optional<TimeNs>(track_t_) : std::nullopt;
  }
  TimeNs last_measured() const override { return last_measured_t_; }

  void reset() override { status_ = TrackStatus::waiting; }
  void rebase() override { track_started_ = false; }
  bool active() const override {
    return status_ == TrackStatus::tracking || status_ == TrackStatus::coasting;
  }
  int scans_tracked() const override { return scans_tracked_; }
  Kinematics estimate() const override { return kinematics(fused_); }

  void track(const ScanWindow& window, const StaticScene& scene, TimeNs t, TrackState& out,
             TrackerCounters& n) override {
    if (!active()) {
      out.status = status_;
      return;
    }
    double dt = 0.0;
    if (!track_started_) {
      track_started_ = true;
      last_measured_t_ = t;
    } else {
      dt = to_seconds(t - track_t_);
    }
    track_t_ = t;
    ++scans_tracked_;

    // The fused estimate, predicted to this scan, centres both searches.
    Gaussian<Model> centre = fused_;
    if (dt > 0.0) predict(centre, dt, c_.process);
    bool any_measured = false;
    background_sampled_ = background_near_ = 0;
    for (auto& e : est_) {
      e.report = EstimatorReport{};
      if (!e.active) continue;
      if (dt > 0.0) predict(e.filter, dt, c_.process);
      measure_into(window, scene, e, centre, t, n);
      any_measured = any_measured || e.report.measured;
    }

    fuse_estimators();
    feed_back(any_measured);
    update_status(any_measured, scene, t, n, out);
    adapt_windows();
    report(out);
  }

 private:
  void measure_into(const ScanWindow& window, const StaticScene& scene, Estimator<Model>& e,
                    const Gaussian<Model>& centre, TimeNs t_scan, TrackerCounters& n) {
    const Kinematics k = kinematics(centre);
    const double sigma =
        std::sqrt(std::max(0.0, k.covariance.template topLeftCorner<3, 3>().trace() / 3.0));
    GatherQuery q;
    q.centre = k.position;
    q.velocity = k.velocity;
    q.motion_compensated = c_.motion_compensated_search;
    q.radius_m = std::min(c_.max_search_radius_m, radius_ + c_.search_sigma * sigma);
    q.scans = e.window;
    q.t_scan = t_scan;
    q.horizon_s = e.window * c_.window_policy.scan_period_s;
    const WeightedMean mean = associate(window, scene, q);
    e.report.active = true;
    e.report.window_scans = e.window;
    e.report.points = mean.count();
    if (mean.count() < c_.min_points) return;
    Measurement m = make_measurement(mean, c_.noise);
    if (!c_.lag_compensation) m.tau_s = 0.0;
    correct_body_offset(m);
    const UpdateOutcome u = update(e.filter, m, gate_);
    e.report.nis = u.nis;
    e.report.measured = u.accepted;
    e.report.gated_out = !u.accepted;
    if (!u.accepted) ++n.gated_out;
  }

  WeightedMean associate(const ScanWindow& window, const StaticScene& scene, const GatherQuery& q) {
    if (c_.association == Association::sphere_mean) return gather(window, q, c_.weighting);
    gather_points(window, q, c_.weighting, gathered_);
    const UavModeResult r = uav_mode(gathered_, q.centre, kernel_);
    sample_background(scene, r.offset);
    return r.mean;
  }

  // How many of the newest points of the chosen group lie where the scene saw points in many
  // bins before: on a surface (points near the tracked UAV are not learnt, so a UAV's own points
  // fall in voxels the scene hardly saw). A few per scan.
  void sample_background(const StaticScene& scene, const Eigen::Vector3d& offset) {
    if (c_.background_end_s <= 0.0 || !scene.ready()) return;
    constexpr int kSamples = 8;
    constexpr int kSurfaceBins = 5;
    const Eigen::Vector3f c = offset.cast<float>();
    const float r2 = static_cast<float>(kernel_ * kernel_);
    int taken = 0;
    for (const GatheredPoint& g : gathered_) {
      if (taken == kSamples) break;
      if ((g.offset - c).squaredNorm() > r2) continue;
      ++taken;
      ++background_sampled_;
      if (scene.bins_seen_at({g.point.x, g.point.y, g.point.z}) >= kSurfaceBins) ++background_near_;
    }
  }

  // The near side of the UAV is seen: its points' mean lies short of the body centre along the
  // line of sight (the sensor at the origin).
  void correct_body_offset(Measurement& m) const {
    const double range = m.z.norm();
    if (range > 1e-6) m.z += body_offset_ * (m.z / range);
    m.z.z() += c_.body_offset_vertical_m;
  }

  void fuse_estimators() {
    Estimator<Model>& a = est_[0];
    Estimator<Model>& b = est_[1];
    if (a.active && b.active) {
      const Gaussian<Model> ga = estimate_of(a.filter), gb = estimate_of(b.filter);
      // Express b relative to a so that angles fuse across the +-pi wrap.
      const typename Model::Vec xb = ga.x + Model::difference(gb.x, ga.x);
      const Fused<Model::kDim> f = fuse<Model::kDim>(c_.fusion, ga.x, ga.P, xb, gb.P);
      fused_.x = f.x;
      fused_.P = f.P;
      Model::normalize(fused_.x);
      omega_ = f.omega;
    } else {
      fused_ = estimate_of(a.active ? a.filter : b.filter);
      omega_ = a.active ? 1.0 : 0.0;
    }
  }

  void feed_back(bool any_measured) {
    for (auto& e : est_) {
      if (!e.active) continue;
      const bool take =
          c_.feedback == Feedback::overwrite ||
          (c_.feedback == Feedback::reseed_unmeasured && any_measured && !e.report.measured);
      if (take) reseed_filter(e.filter, fused_);
    }
  }

  void update_status(bool any_measured, const StaticScene& scene, TimeNs t, TrackerCounters& n,
                     TrackState& out) {
    const bool healthy = fused_.x.allFinite() && fused_.P.allFinite();
    EndReason end = EndReason::none;
    if (!healthy) {
      end = EndReason::diverged;
    } else if (settled_on_background(scene, t)) {
      end = EndReason::background;
    } else if (!any_measured && to_seconds(t - last_measured_t_) > time_to_loss()) {
      end = EndReason::no_points;
    }
    if (end != EndReason::none) {
      status_ = TrackStatus::lost;
      out.end_reason = end;
      ++n.tracks_lost;
      ++(end == EndReason::diverged     ? n.lost_diverged
         : end == EndReason::background ? n.lost_background
                                        : n.lost_no_points);
    } else if (any_measured) {
      last_measured_t_ = t;
      status_ = TrackStatus::tracking;
    } else {
      status_ = TrackStatus::coasting;
    }
  }

  // The time a track may go without a measurement: with expected_points, until lost_after_points
  // returns were expected at its range (Eq. 5), within [lost_after_s, max_lost_after_s].
  double time_to_loss() const {
    if (c_.lifecycle == Lifecycle::fixed) return c_.lost_after_s;
    const double d = std::max(1e-3, Model::position(fused_.x).norm());
    const double per_scan = points_at_distance(c_.window_policy.points_at_4m, d);
    const double s = c_.lost_after_points / per_scan * c_.window_policy.scan_period_s;
    return std::clamp(s, c_.lost_after_s, c_.max_lost_after_s);
  }

  // Most of the chosen points next to static structure, or the centre on the ground, for
  // background_end_s.
  bool settled_on_background(const StaticScene& scene, TimeNs t) {
    if (c_.background_end_s <= 0.0 || !scene.ready()) return false;
    bool on =
        background_sampled_ > 0 && background_near_ >= c_.background_share * background_sampled_;
    const Eigen::Vector3d p = Model::position(fused_.x);
    double ground = 0.0;
    if (!on && scene.ground_below(p.x(), p.y(), ground)) on = p.z() < ground + c_.ground_margin_m;
    if (!on) {
      on_background_since_.reset();
      return false;
    }
    if (!on_background_since_) on_background_since_ = t;
    return to_seconds(t - *on_background_since_) >= c_.background_end_s;
  }

  void adapt_windows() {
    const double d = Model::position(fused_.x).norm(), v = Model::velocity(fused_.x).norm();
    for (auto& e : est_) e.window = window_length(c_.window_policy, e.range, d, v);
  }

  void report(TrackState& out) const {
    out.status = status_;
    out.ast = est_[0].report;
    out.adt = est_[1].report;
    out.omega = omega_;
    if (status_ == TrackStatus::lost) return;
    const Kinematics k = kinematics(fused_);
    out.has_estimate = true;
    out.position = k.position;
    out.velocity = k.velocity;
    out.covariance = k.covariance;
    out.speed_mps = k.velocity.norm();
    if constexpr (std::is_same_v<Model, EkfCtrv>) {
      out.has_heading = true;
      out.heading_rad = fused_.x[EkfCtrv::kYaw];
      out.turn_rate_radps = fused_.x[EkfCtrv::kYawRate];
    } else if constexpr (std::is_same_v<Model, CtCartesian>) {
      out.has_heading = true;
      out.heading_rad = std::atan2(fused_.x[CtCartesian::kVy], fused_.x[CtCartesian::kVx]);
      out.turn_rate_radps = fused_.x[CtCartesian::kW];
    }
  }

  DualTrackerConfig c_;
  double gate_;
  double radius_;
  double kernel_;                                     // uav_mode: radius of the UAV-sized kernel
  double body_offset_;                                // along the line of sight, m
  Estimator<Model> est_[2];                           // AST, ADT
  std::vector<GatheredPoint> gathered_;               // reused by every association
  int background_sampled_ = 0, background_near_ = 0;  // this scan's chosen points
  std::optional<TimeNs> on_background_since_;
  Gaussian<Model> fused_;
  double omega_ = 0.5;
  TrackStatus status_ = TrackStatus::waiting;
  bool track_started_ = false;
  int scans_tracked_ = 0;
  TimeNs track_t_ = 0;
  TimeNs last_measured_t_ = 0;
};

// CTRV may take over only once the CV velocity fixes the heading: the horizontal speed at least
// 3 sigmas of its uncertainty in any direction, so the speed is not noise and the heading sigma
// (cross-track velocity sigma / speed) is at most 1/3 rad, inside the EKF's linear range. From a
// noise speed at rest the heading is a guess with too small a variance, and the first real motion
// in another direction is absorbed by a runaway turn rate.
constexpr double kHeadingObservableSigmas = 3.0;

bool heading_observable(const Kinematics& k) {
  const Eigen::Vector2d v = k.velocity.head<2>();
  const double speed = v.norm();
  if (!(speed > 0.0)) return false;
  const Eigen::Matrix2d P = k.covariance.block<2, 2>(3, 3);
  const double worst = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues().maxCoeff();
  return speed >= kHeadingObservableSigmas * std::sqrt(std::max(0.0, worst));
}

const DualTrackerConfig& validated(const DualTrackerConfig& c) {
  const ConfigErrors errors = validate(c);
  if (!errors.empty()) throw std::invalid_argument(describe(errors));
  return c;
}

}  // namespace

// The scan window is shared by the model trackers. A CTRV track cannot learn its heading from a
// start at rest (the velocity Jacobian in yaw vanishes at v = 0), so an EKF track begins on the
// constant-velocity filter and moves to CTRV after bootstrap_scans scans, once the CV velocity
// makes the heading observable.
class DualTracker::Impl {
 public:
  explicit Impl(const DualTrackerConfig& c)
      : c_(validated(c)),
        window_(c.window_capacity, c.cell_size_m, c.index_on_push),
        scene_(c.scene),
        cv_(c.model == MotionModel::imm
                ? std::unique_ptr<ModelTracker>(std::make_unique<TrackerImpl<CtCartesian>>(c))
                : std::unique_ptr<ModelTracker>(std::make_unique<TrackerImpl<KfCv>>(c))),
        current_(cv_.get()),
        clock_reset_ns_(static_cast<TimeNs>(c.clock_reset_s * 1e9)),
        index_radius_(c.index_radius_m > 0.0
                          ? c.index_radius_m
                          : c.max_search_radius_m + (c.motion_compensated_search ? 2.0 : 7.0)) {
    if (c.model == MotionModel::ekf_ctrv) ctrv_ = std::make_unique<TrackerImpl<EkfCtrv>>(c);
    exclusion_radius_ =
        c.exclusion_radius_m > 0.0 ? c.exclusion_radius_m : c.window_policy.uav_size_m;
  }

  bool start(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    if (!p.allFinite() || !v.allFinite()) return false;
    release_scene_learning();
    const Kinematics k = start_kinematics(p, v, c_.initial);
    reset();
    current_ = ctrv_ && c_.bootstrap_scans == 0 ? ctrv_.get() : cv_.get();
    current_->start(k);
    // A track starts here: what the scene learnt of this place is the UAV, not background.
    scene_.forget(p, exclusion_radius_);
    ++counters_.tracks_started;
    return true;
  }

  void reset() {
    cv_->reset();
    if (ctrv_) ctrv_->reset();
  }

  TrackState step(const ScanView& scan) {
    TrackState out;
    out.t_ns = scan.t_ns;
    if (have_scan_ && last_scan_t_ - scan.t_ns > clock_reset_ns_) {
      // Far older than the last scan: the device restarted its clock (a reboot, a new time
      // source). Old scans are of another time base; the track goes on from its last estimate.
      ++counters_.clock_resets;
      window_.clear();
      current_->rebase();
      have_scan_ = false;
    }
    if (have_scan_ && scan.t_ns <= last_scan_t_) {
      ++counters_.scans_rejected;
      out.scan_rejected = true;
      out.scan_index = counters_.scans;
      out.status = status_;
      return out;
    }
    have_scan_ = true;
    last_scan_t_ = scan.t_ns;
    if (current_->active()) {
      release_scene_learning();
      // The static scene learns everything but the tracked UAV; the window indexes only what a
      // search can reach, leaving out what the scene knows as static.
      const Eigen::Vector3d p = current_->estimate().position;
      const ExclusionZone uav{p, exclusion_radius_};
      scene_.learn(scan.points, &uav);
      IndexRegion region{p, index_radius_};
      if (c_.static_mask) {
        region.scene = &scene_;
        double ground = 0.0;
        if (scene_.ground_below(p.x(), p.y(), ground))
          region.below_z = static_cast<float>(ground + c_.ground_margin_m);
      }
      window_.push(scan, &region);
    } else {
      if (holding_) {
        held_points_.insert(held_points_.end(), scan.points.begin(), scan.points.end());
        held_ends_.push_back(held_points_.size());
      } else {
        scene_.learn(scan.points);
      }
      window_.push(scan);
    }
    ++counters_.scans;
    out.scan_index = counters_.scans;
    if (current_ == cv_.get() && ctrv_ && cv_->active() &&
        cv_->scans_tracked() >= c_.bootstrap_scans && heading_observable(cv_->estimate())) {
      ctrv_->take_over(cv_->estimate(), cv_->time(), cv_->last_measured());
      cv_->reset();
      current_ = ctrv_.get();  // its first step predicts from the CV estimate's time
    }
    current_->track(window_, scene_, scan.t_ns, out, counters_);
    status_ = out.status;
    return out;
  }

  void hold_scene_learning() { holding_ = true; }

  void release_scene_learning() {
    holding_ = false;
    std::size_t begin = 0;
    for (const std::size_t end : held_ends_) {
      scene_.learn(std::span<const Point>(held_points_.data() + begin, end - begin));
      begin = end;
    }
    held_points_.clear();  // the capacity stays: no allocation once warm
    held_ends_.clear();
  }

  const DualTrackerConfig& config() const { return c_; }
  const StaticScene& scene() const { return scene_; }
  TrackerCounters counters() const {
    TrackerCounters t = counters_;
    t.points = window_.counters();
    return t;
  }

 private:
  DualTrackerConfig c_;
  ScanWindow window_;
  StaticScene scene_;
  double exclusion_radius_ = 0.0;
  std::unique_ptr<ModelTracker> cv_;    // starts every track: KF-CV, or the IMM for imm
  std::unique_ptr<ModelTracker> ctrv_;  // only for the EKF
  ModelTracker* current_;               // the one that runs the track
  TimeNs clock_reset_ns_;
  double index_radius_;
  TrackStatus status_ = TrackStatus::waiting;
  bool have_scan_ = false;
  TimeNs last_scan_t_ = 0;
  TrackerCounters counters_;
  bool holding_ = false;
  std::vector<Point> held_points_;      // scans not learnt yet, in order ...
  std::vector<std::size_t> held_ends_;  // ... each ending here
};

DualTracker::DualTracker(const DualTrackerConfig& config) : impl_(std::make_unique<Impl>(config)) {}
DualTracker::~DualTracker() = default;
DualTracker::DualTracker(DualTracker&&) noexcept = default;
DualTracker& DualTracker::operator=(DualTracker&&) noexcept = default;

bool DualTracker::start(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  return impl_->start(p, v);
}
void DualTracker::reset() { impl_->reset(); }
TrackState DualTracker::step(const ScanView& scan) noexcept {
  try {
    return impl_->step(scan);
  } catch (...) {  // only allocation can throw inside; report the scan as rejected
    TrackState s;
    s.t_ns = scan.t_ns;
    s.scan_rejected = true;
    return s;
  }
}
const DualTrackerConfig& DualTracker::config() const { return impl_->config(); }
const StaticScene& DualTracker::scene() const { return impl_->scene(); }
void DualTracker::hold_scene_learning() { impl_->hold_scene_learning(); }
void DualTracker::release_scene_learning() { impl_->release_scene_learning(); }
TrackerCounters DualTracker::counters() const { return impl_->counters(); }

}  // namespace uavtrack::core
