#include "eval_tables.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "eval_methods.hpp"

namespace uavtrack::eval {

std::vector<TableSpec> paper_tables() {
  std::vector<TableSpec> t;
  TableGroup constant{"const", {}};
  for (int n : {2, 5, 10, 20, 50})
    constant.columns.push_back({"const-" + std::to_string(n), std::to_string(n)});
  const auto model_group = [](const std::string& p, const std::string& label) {
    return TableGroup{label, {{p, "fused"}, {p + "-ast", "AST"}, {p + "-adt", "ADT"}}};
  };
  const TableGroup paper_group{"paper", {{"kf-paper", "KF"}, {"ekf-paper", "EKF"}}};
  t.push_back({"Table II: position RMSE (m) of the methods",
               "Constant windows of 2-50 scans; adaptive KF-CV, EKF-CTRV and IMM (the default), "
               "fused (ICI) and each estimator alone; and the paper's fused KF and EKF as it "
               "describes them. Bold: the best of the row.",
               {constant, model_group("kf", "KF"), model_group("ekf", "EKF"),
                model_group("imm", "IMM"), paper_group},
               false});
  const auto decay_group = [](const std::string& p, const std::string& label) {
    return TableGroup{
        label, {{p + "-decay-none", "none"}, {p + "-decay-linear", "linear"}, {p, "exponential"}}};
  };
  t.push_back({"Table III: position RMSE (m) by time-decay weighting",
               "Fused adaptive trackers with no, linear and exponential (Eq. 1) decay of the "
               "points' weights. Bold: the best of each model in the row.",
               {decay_group("kf", "KF"), decay_group("ekf", "EKF")},
               true});
  const auto fusion_group = [](const std::string& p, const std::string& label) {
    return TableGroup{label,
                      {{p + "-fuse-mean", "mean"}, {p + "-fuse-weighted", "weighted"}, {p, "ICI"}}};
  };
  t.push_back({"Table IV: position RMSE (m) by fusion",
               "Fused adaptive trackers with the simple average, the covariance-weighted average "
               "and ICI (Eqs. 7-9). Bold: the best of each model in the row.",
               {fusion_group("kf", "KF"), fusion_group("ekf", "EKF")},
               true});
  return t;
}

std::vector<bool> best_cells(const std::vector<std::optional<double>>& values, int decimals) {
  const double scale = std::pow(10.0, decimals);
  std::optional<double> best;
  for (const auto& v : values)
    if (v && (!best || std::round(*v * scale) < *best)) best = std::round(*v * scale);
  std::vector<bool> out;
  for (const auto& v : values) out.push_back(v && best && std::round(*v * scale) == *best);
  return out;
}

std::string format_cell(const std::optional<double>& rmse_m, bool best, int decimals) {
  if (!rmse_m) return "N/A";
  char buf[64];
  std::snprintf(buf, sizeof buf, best ? "**%.*f**" : "%.*f", decimals, *rmse_m);
  return buf;
}

std::string format_table(const TableSpec& spec, const EvalResults& r) {
  // Only the columns that were run.
  std::vector<TableGroup> groups;
  for (const auto& g : spec.groups) {
    TableGroup kept{g.label, {}};
    for (const auto& c : g.columns)
      for (const auto& m : r.methods)
        if (m == c.method) kept.columns.push_back(c);
    if (!kept.columns.empty()) groups.push_back(kept);
  }
  if (groups.empty()) return "";
  if (spec.best_per_group) {
    // An ablation table with only the default trackers' columns compares nothing.
    bool ablation_run = false;
    for (const auto& g : groups)
      for (const auto& c : g.columns)
        ablation_run = ablation_run || (c.method != "kf" && c.method != "ekf");
    if (!ablation_run) return "";
  }
  std::ostringstream o;
  o << "### " << spec.title << "\n\n" << spec.caption << "\n\n| track |";
  std::size_t columns = 0;
  for (const auto& g : groups)
    for (const auto& c : g.columns) {
      o << " " << g.label << " " << c.label << " |";
      ++columns;
    }
  o << "\n| --- |";
  for (std::size_t i = 0; i < columns; ++i) o << " ---: |";
  o << "\n";
  std::vector<int> completed(columns, 0);
  for (const auto& t : r.tracks) {
    o << "| " << t.name << " |";
    std::vector<std::optional<double>> row;
    std::vector<std::size_t> group_of;
    for (std::size_t gi = 0; gi < groups.size(); ++gi)
      for (const auto& c : groups[gi].columns) {
        const MethodResult* m = r.find(t, c.method);
        row.push_back(m ? m->rmse() : std::nullopt);
        group_of.push_back(gi);
      }
    std::vector<bool> best(row.size(), false);
    if (spec.best_per_group) {
      for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        std::vector<std::optional<double>> part;
        for (std::size_t i = 0; i < row.size(); ++i)
          if (group_of[i] == gi) part.push_back(row[i]);
        const auto b = best_cells(part);
        for (std::size_t i = 0, k = 0; i < row.size(); ++i)
          if (group_of[i] == gi) best[i] = b[k++];
      }
    } else {
      best = best_cells(row);
    }
    for (std::size_t i = 0; i < row.size(); ++i) {
      o << " " << format_cell(row[i], best[i]) << " |";
      completed[i] += row[i] ? 1 : 0;
    }
    o << "\n";
  }
  o << "| *not N/A* |";
  for (int n : completed) o << " " << n << "/" << r.tracks.size() << " |";
  o << "\n";
  return o.str();
}

std::string format_components_table(const EvalResults& r, const std::string& method) {
  bool run = false;
  for (const auto& m : r.methods) run = run || m == method;
  if (!run) return "";
  std::string label = method;
  for (const auto& m : method_catalogue())
    if (m.name == method) label = m.description;
  std::ostringstream o;
  o << "### Error along the line of sight: " << method << "\n\n"
    << "The position error of `" << method << "` (" << label
    << ") split along the sensor's line of sight to the truth: radial (negative: short of the "
       "UAV's centre, towards the sensor), horizontal-tangential and vertical, their means and "
       "RMS, over every state matched to the truth (N/A runs included, marked). A mean radial "
       "error is the bias of seeing only the near side of the UAV.\n\n"
    << "| track | mean radial | mean tangential | mean vertical | RMS radial | RMS tangential | "
       "RMS vertical |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  char buf[64];
  for (const auto& t : r.tracks) {
    const MethodResult* m = r.find(t, method);
    if (!m) continue;
    const core::ErrorComponents& c = m->error.components;
    o << "| " << t.name << (m->error.not_available() ? " (N/A)" : "") << " |";
    for (int i = 0; i < 3; ++i) {
      std::snprintf(buf, sizeof buf, " %+.3f |", c.mean[i]);
      o << buf;
    }
    for (int i = 0; i < 3; ++i) {
      std::snprintf(buf, sizeof buf, " %.3f |", c.rms[i]);
      o << buf;
    }
    o << "\n";
  }
  return o.str();
}

std::string format_lifecycle_table(const EvalResults& r, const std::string& method) {
  bool run = false;
  for (const auto& m : r.methods) run = run || m == method;
  if (!run) return "";
  std::ostringstream o;
  o << "### Track ends and captures: " << method << "\n\n"
    << "How the tracks of `" << method
    << "` ended: no points for longer than the lifecycle allows, settled on the background "
       "(static structure or the ground), or diverged; and the seconds a track claimed a "
       "measurement (status tracking) more than 0.5 m from the truth, i.e. measured something "
       "that is not the UAV.\n\n| track | no points | background | diverged | captured (s) |\n"
       "| --- | ---: | ---: | ---: | ---: |\n";
  char buf[160];
  for (const auto& t : r.tracks) {
    const MethodResult* m = r.find(t, method);
    if (!m) continue;
    std::snprintf(buf, sizeof buf, "| %s | %llu | %llu | %llu | %.2f |\n", t.name.c_str(),
                  static_cast<unsigned long long>(m->ends.no_points),
                  static_cast<unsigned long long>(m->ends.background),
                  static_cast<unsigned long long>(m->ends.diverged), m->captured_s);
    o << buf;
  }
  return o.str();
}

std::string format_start_table(const EvalResults& r) {
  std::vector<std::string> methods;
  for (const auto& m : r.methods)
    for (const auto& t : r.tracks)
      if (const MethodResult* x = r.find(t, m); x && x->known_start_ns) {
        methods.push_back(m);
        break;
      }
  if (methods.empty()) return "";
  std::ostringstream o;
  o << "### Automatic start\n\n"
    << "Every run starts its track by detection (no start position) from the recording's first "
       "scan. 'after': from the UAV's first visibility (the simulator's first_visible_s) to the "
       "first start, s; the RMSE covers the truth from first visibility on, N/A by the rule "
       "above (a late start leaves the run incomplete). Footer: the runs started within 1 s and "
       "then completed.\n\n| track |";
  for (const auto& m : methods) o << " " << m << " after | " << m << " RMSE |";
  o << "\n| --- |";
  for (std::size_t i = 0; i < methods.size(); ++i) o << " ---: | ---: |";
  o << "\n";
  std::vector<int> passed(methods.size(), 0);
  char buf[64];
  for (const auto& t : r.tracks) {
    o << "| " << t.name << " |";
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const MethodResult* x = r.find(t, methods[i]);
      if (!x || !x->known_start_ns || !x->first_start_ns) {
        o << " never | N/A |";
        continue;
      }
      const double after = core::to_seconds(*x->first_start_ns - *x->known_start_ns);
      std::snprintf(buf, sizeof buf, " %.2f |", after);
      o << buf << " " << format_cell(x->rmse(), false) << " |";
      if (after <= 1.0 && x->rmse()) ++passed[i];
    }
    o << "\n";
  }
  o << "| *started within 1 s and completed* |";
  for (int n : passed) o << " " << n << "/" << r.tracks.size() << " | |";
  o << "\n";
  return o.str();
}

std::string start_description() {
  return "Every run starts the track from the ground truth at the first scan on which the UAV is "
         "visible (the simulator's info.json first_visible_s, or its known_start_s where the suite "
         "sets one for a UAV too far to be seen at first; the capture's first scan when none "
         "is given), with position, and velocity from a 0.1 s central difference of the truth, "
         "like the paper's known start; the replay begins there and the RMSE covers the truth "
         "from that time on. The estimates come from the replay path (`uavtrack replay`).";
}

std::string format_tables(const EvalResults& r) {
  std::ostringstream o;
  const std::string starts = format_start_table(r);
  if (!starts.empty()) {
    o << starts << "\nThe tables below hold the same runs, started by detection. "
      << baseline_description() << "\n\n";
  } else {
    o << start_description() << " " << baseline_description() << "\n\n";
  }
  o << "RMSE of the position against the ground truth interpolated at each state's time. "
    << core::describe(r.rule) << ".\n\n";
  for (const auto& spec : paper_tables()) {
    const std::string t = format_table(spec, r);
    if (!t.empty()) o << t << "\n";
  }
  for (const char* method : {"imm", "ekf", "kf"}) {
    const std::string t = format_components_table(r, method);
    if (!t.empty()) o << t << "\n";
  }
  for (const char* method : {"imm", "ekf-paper"}) {
    const std::string t = format_lifecycle_table(r, method);
    if (!t.empty()) o << t << "\n";
  }
  return o.str();
}

}  // namespace uavtrack::eval
