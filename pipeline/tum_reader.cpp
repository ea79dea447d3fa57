#include "tum_reader.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace uavtrack::pipeline {

bool parse_seconds_ns(const std::string& text, core::TimeNs& out) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
  long long whole = 0, frac = 0;
  int digits = 0, frac_digits = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
    if (whole > 9'000'000'000LL) return false;
    whole = whole * 10 + (text[i] - '0');
  }
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
      if (frac_digits < 9) {
        frac = frac * 10 + (text[i] - '0');
        ++frac_digits;
      }
    }
  }
  if (i != text.size() || (digits == 0 && frac_digits == 0)) return false;
  for (int k = frac_digits; k < 9; ++k) frac *= 10;
  out = (whole * 1'000'000'000LL + frac) * (negative ? -1 : 1);
  return true;
}

TumTrajectory read_tum(const std::string& path) {
  TumTrajectory t;
  std::ifstream in(path);
  if (!in) {
    t.error = path + ": cannot open";
    return t;
  }
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string stamp;
    double v[7];
    fields >> stamp;
    bool ok = true;
    for (double& x : v) ok = ok && static_cast<bool>(fields >> x);
    core::TimeNs ns = 0;
    if (!ok || !parse_seconds_ns(stamp, ns)) {
      t.error = path + ":" + std::to_string(n) + ": expected 't x y z qx qy qz qw' (numbers)";
      t.poses.clear();
      return t;
    }
    t.poses.push_back({ns, {v[0], v[1], v[2]}});
  }
  std::stable_sort(t.poses.begin(), t.poses.end(),
                   [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
  return t;
}

}  // namespace uavtrack::pipeline
