#include "eval_methods.hpp"

#include <sstream>

namespace uavtrack::eval {

namespace {
constexpr int kConstantWindows[] = {2, 5, 10, 20, 50};

std::vector<MethodInfo> make_catalogue() {
  std::vector<MethodInfo> m;
  for (int n : kConstantWindows)
    m.push_back({"const-" + std::to_string(n),
                 "constant window of " + std::to_string(n) + " scans, one KF-CV tracker"});
  for (const char* model : {"kf", "ekf", "imm"}) {
    const std::string p = model;
    const std::string what = p == "kf"    ? "KF-CV"
                             : p == "ekf" ? "EKF-CTRV"
                                          : "IMM (straight, turning, manoeuvring EKF-CTRV modes)";
    m.push_back({p, "adaptive " + what + ", AST and ADT fused by ICI, exponential decay"});
    m.push_back({p + "-ast", "adaptive " + what + ", AST only (1-5 scans)"});
    m.push_back({p + "-adt", "adaptive " + what + ", ADT only (10-50 scans)"});
  }
  for (const char* model : {"kf", "ekf"}) {
    const std::string p = model;
    m.push_back({p + "-paper", std::string(p == "kf" ? "KF-CV" : "EKF-CTRV") +
                                   " fused as the paper has it: the mean of the search sphere, no "
                                   "static scene, no body-centre correction, lost after 1 s"});
  }
  for (const char* model : {"kf", "ekf"}) {
    const std::string p = model;
    m.push_back({p + "-decay-none", p + " with no decay of the points' weights"});
    m.push_back({p + "-decay-linear", p + " with linear decay of the points' weights"});
    m.push_back({p + "-fuse-mean", p + " with the simple average in place of ICI"});
    m.push_back(
        {p + "-fuse-weighted", p + " with the covariance-weighted average in place of ICI"});
  }
  return m;
}
}  // namespace

const std::vector<MethodInfo>& method_catalogue() {
  static const std::vector<MethodInfo> catalogue = make_catalogue();
  return catalogue;
}

bool is_method(const std::string& name) {
  for (const auto& m : method_catalogue())
    if (m.name == name) return true;
  return false;
}

const char* baseline_description() {
  return "The constant-window baselines are the paper's baseline, multi-scan integration with a "
         "Kalman filter: one KF-CV tracker over a fixed number of scans (no adaptation, no "
         "fusion), otherwise configured like the adaptive trackers.";
}

std::optional<core::DualTrackerConfig> method_config(const std::string& name,
                                                     const core::DualTrackerConfig& base) {
  if (!is_method(name)) return std::nullopt;
  core::DualTrackerConfig c = base;
  if (name.rfind("const-", 0) == 0) {
    // The baseline as core defines it, on top of the shared parameters of base.
    const core::DualTrackerConfig b = core::baseline_config(std::stoi(name.substr(6)));
    c.model = b.model;
    c.estimators = b.estimators;
    c.ast = b.ast;
    c.window_policy.speed_term = b.window_policy.speed_term;
    return c;
  }
  const bool kf = name.rfind("kf", 0) == 0;
  const bool imm = name.rfind("imm", 0) == 0;
  c.model = kf    ? core::MotionModel::kf_cv
            : imm ? core::MotionModel::imm
                  : core::MotionModel::ekf_ctrv;
  c.estimators = core::Estimators::both;
  c.fusion = core::FusionMethod::ici;
  c.weighting.decay = core::Decay::exponential;
  const std::string rest = name.substr(kf ? 2 : 3);
  if (rest == "-paper") c = core::paper_method(c);
  if (rest == "-ast") c.estimators = core::Estimators::ast_only;
  if (rest == "-adt") c.estimators = core::Estimators::adt_only;
  if (rest == "-decay-none") c.weighting.decay = core::Decay::none;
  if (rest == "-decay-linear") c.weighting.decay = core::Decay::linear;
  if (rest == "-fuse-mean") c.fusion = core::FusionMethod::mean;
  if (rest == "-fuse-weighted") c.fusion = core::FusionMethod::weighted;
  return c;
}

MethodList parse_method_list(const std::string& text) {
  MethodList out;
  if (text == "all") {
    for (const auto& m : method_catalogue()) out.names.push_back(m.name);
    return out;
  }
  std::stringstream in(text);
  std::string name;
  std::vector<std::string> wanted;
  while (std::getline(in, name, ',')) {
    if (!is_method(name)) {
      out.error = "unknown method '" + name + "' (expected 'all' or a comma-separated list of: ";
      for (const auto& m : method_catalogue())
        out.error += m.name + (&m == &method_catalogue().back() ? ")" : ", ");
      out.names.clear();
      return out;
    }
    wanted.push_back(name);
  }
  // Catalogue order, each once.
  for (const auto& m : method_catalogue())
    for (const auto& w : wanted)
      if (w == m.name) {
        out.names.push_back(m.name);
        break;
      }
  if (out.names.empty()) out.error = "no method given (expected 'all' or a comma-separated list)";
  return out;
}

}  // namespace uavtrack::eval
