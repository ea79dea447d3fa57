#include "eval_plots.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace uavtrack::eval {

namespace fs = std::filesystem;

std::vector<std::string> plotted_methods(const std::vector<std::string>& run) {
  std::vector<std::string> out;
  for (const char* m : {"imm", "ekf-paper", "kf", "const-5"})
    for (const auto& r : run)
      if (r == m) out.push_back(r);
  return out;
}

std::string gnuplot_quote(const std::string& s) {
  std::string o = "'";
  for (const char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

namespace {

double horizontal_range(const Eigen::Vector3d& p) { return p.head<2>().norm(); }

bool write_truth(const TrackResult& t, const std::string& path) {
  std::ofstream out(path);
  const core::TimeNs t0 = t.truth.empty() ? 0 : t.truth.front().t_ns;
  for (const auto& s : t.truth)
    out << core::to_seconds(s.t_ns - t0) << ' ' << s.p.x() << ' ' << s.p.y() << ' ' << s.p.z()
        << ' ' << horizontal_range(s.p) << '\n';
  return static_cast<bool>(out);
}

// t x y z range error; the error where the truth covers the state's time.
bool write_estimates(const TrackResult& t, const MethodResult& m, const std::string& path) {
  std::ofstream out(path);
  const core::TimeNs t0 = t.truth.empty() ? 0 : t.truth.front().t_ns;
  for (const auto& s : m.estimates) {
    const auto g = core::interpolate(t.truth, s.t_ns);
    if (!g || !s.p.allFinite()) continue;
    out << core::to_seconds(s.t_ns - t0) << ' ' << s.p.x() << ' ' << s.p.y() << ' ' << s.p.z()
        << ' ' << horizontal_range(s.p) << ' ' << (s.p - *g).norm() << '\n';
  }
  // An empty file would make gnuplot fail: one comment line keeps the plot valid.
  out << "# end\n";
  return static_cast<bool>(out);
}

// Runs gnuplot SCRIPT; "" on success.
std::string run_gnuplot(const std::string& script) {
  pid_t pid = 0;
  const char* argv[] = {"gnuplot", script.c_str(), nullptr};
  const int rc =
      posix_spawnp(&pid, "gnuplot", nullptr, nullptr, const_cast<char* const*>(argv), environ);
  if (rc == ENOENT)
    return "gnuplot not found on PATH: install gnuplot-nox (scripts/install-deps.sh) or leave "
           "out --plots";
  if (rc != 0) return std::string("cannot start gnuplot: ") + std::strerror(rc);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "gnuplot failed on " + script + " (its messages are above)";
  return "";
}

}  // namespace

std::string plot_script(const TrackResult& t, const std::vector<std::string>& methods,
                        const std::string& data_dir, const std::string& out_dir,
                        double divergence_m) {
  const auto data = [&](const std::string& name) {
    return gnuplot_quote((fs::path(data_dir) / (name + ".dat")).string());
  };
  const auto png = [&](const std::string& view) {
    return gnuplot_quote((fs::path(out_dir) / (t.name + "-" + view + ".png")).string());
  };
  // One colour per method in every view.
  const auto colour = [](const std::string& m) {
    if (m == "imm") return "#d62728";
    if (m == "kf") return "#1f77b4";
    if (m == "const-5") return "#2ca02c";
    return "#ff7f0e";
  };
  const auto curves = [&](const std::string& cols) {
    std::string s = data("truth") + " using " + cols + " with lines lw 3 lc rgb '#000000' " +
                    "title 'ground truth'";
    for (const auto& m : methods)
      s += ", " + data("m-" + m) + " using " + cols + " with lines lw 1.5 lc rgb '" + colour(m) +
           "' title " + gnuplot_quote(m);
    return s;
  };
  // Top view: a square box around the truth (at least 4 m wide), so that x and y share a scale.
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  if (!t.truth.empty()) {
    lo = hi = t.truth.front().p.head<2>();
    for (const auto& s : t.truth) {
      lo = lo.cwiseMin(s.p.head<2>());
      hi = hi.cwiseMax(s.p.head<2>());
    }
  }
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const double half = 0.55 * std::max(4.0, (hi - lo).maxCoeff());
  char box[200];
  std::snprintf(box, sizeof box, "set xrange [%.3f:%.3f]\nset yrange [%.3f:%.3f]\n", mid.x() - half,
                mid.x() + half, mid.y() - half, mid.y() + half);
  std::ostringstream o;
  o << "set terminal pngcairo size 640,480 font ',10' noenhanced\n"
    << "set grid\nset key outside right top vertical\n";
  o << "set output " << png("top") << "\nset title " << gnuplot_quote(t.name + ": top view")
    << "\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n"
    << box << "plot " << curves("2:3") << "\n";
  o << "set output " << png("side") << "\nset title " << gnuplot_quote(t.name + ": side view")
    << "\nset xlabel 'horizontal range (m)'\nset ylabel 'z (m)'\nset size noratio\n"
    << "set key inside top right box opaque\n"
    << "set autoscale xy\n"
    << "plot " << curves("5:4") << "\n";
  o << "set output " << png("error") << "\nset title " << gnuplot_quote(t.name + ": position error")
    << "\nset xlabel 'time (s)'\n"
    << "set ylabel 'error (m)'\n";
  // Errors above the divergence threshold run off the top: those runs are N/A anyway.
  o << "set yrange [0:" << 1.2 * divergence_m << "]\nset autoscale x\nplot " << divergence_m
    << " with lines dt 2 lc rgb '#808080' title 'divergence (N/A)'";
  for (const auto& m : methods)
    o << ", " << data("m-" + m) << " using 1:6 with lines lw 1.5 lc rgb '" << colour(m)
      << "' title " << gnuplot_quote(m);
  o << "\nset output\n";
  return o.str();
}

PlotOutcome write_plots(const EvalResults& r, const std::string& dir) {
  PlotOutcome out;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    out.error = dir + ": cannot create the plot folder";
    return out;
  }
  std::string tmpl = (fs::temp_directory_path() / "uavtrack-eval-plots-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) {
    out.error = tmpl + ": cannot create a temporary folder";
    return out;
  }
  const std::string tmp = tmpl;
  const std::vector<std::string> methods = plotted_methods(r.methods);
  const std::string out_dir = fs::absolute(dir).string();
  for (const auto& t : r.tracks) {
    const fs::path data_dir = fs::path(tmp) / t.name;
    fs::create_directories(data_dir, ec);
    bool ok = write_truth(t, (data_dir / "truth.dat").string());
    for (const auto& m : methods)
      if (const MethodResult* mr = r.find(t, m))
        ok = ok && write_estimates(t, *mr, (data_dir / ("m-" + m + ".dat")).string());
    const std::string script = (data_dir / "plot.gp").string();
    std::ofstream(script) << plot_script(t, methods, data_dir.string(), out_dir,
                                         r.rule.divergence_m);
    if (!ok) {
      out.error = data_dir.string() + ": cannot write the plot data";
      break;
    }
    out.error = run_gnuplot(script);
    if (!out.error.empty()) break;
    for (const char* v : {"top", "side", "error"})
      out.written.push_back((fs::path(out_dir) / (t.name + "-" + v + ".png")).string());
  }
  fs::remove_all(tmp, ec);
  return out;
}

}  // namespace uavtrack::eval
