#pragma once
// Markdown tables shaped like the paper's Tables II (methods), III (weighting) and IV (fusion):
// one row per track, RMSE in metres, 'N/A' by the error rule, the best cell of each row in bold.

#include <optional>
#include <string>
#include <vector>

#include "eval_results.hpp"

namespace uavtrack::eval {

struct TableColumn {
  std::string method;
  std::string label;
};
struct TableGroup {
  std::string label;  // e.g. "EKF"
  std::vector<TableColumn> columns;
};
struct TableSpec {
  std::string title;
  std::string caption;
  std::vector<TableGroup> groups;
  bool best_per_group = false;  // false: the best of the whole row is marked
};

// Tables II, III and IV.
std::vector<TableSpec> paper_tables();

// For each value, whether it is the row's best: the lowest as printed with `decimals` decimals
// (ties all marked); nothing (N/A) is never the best.
std::vector<bool> best_cells(const std::vector<std::optional<double>>& values, int decimals = 3);

// "0.052", "**0.052**" or "N/A".
std::string format_cell(const std::optional<double>& rmse_m, bool best, int decimals = 3);

// One table over the methods of spec that were run; "" when none was.
std::string format_table(const TableSpec& spec, const EvalResults& results);

// The error of one method split along the line of sight (core::ErrorComponents), per track:
// means and RMS of the radial, horizontal-tangential and vertical components; "" when the
// method was not run.
std::string format_components_table(const EvalResults& results, const std::string& method);

// How one method's tracks ended, by reason, and the seconds each claimed a measurement more than
// 0.5 m from the truth (measured on something that is not the UAV); "" when not run.
std::string format_lifecycle_table(const EvalResults& results, const std::string& method);

// Runs started by detection: per track and method, the time from the UAV's first visibility to
// the first start, and the RMSE from then on; a footer of the runs started within 1 s and not
// N/A. "" when no run started by detection.
std::string format_start_table(const EvalResults& results);

// The three tables, then the error components of the fused EKF and KF, with the start of the
// tracks, the baseline and the N/A rule.
std::string format_tables(const EvalResults& results);

// The sentences printed with the tables.
std::string start_description();

}  // namespace uavtrack::eval
