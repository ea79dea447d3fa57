#include "eval_json.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "eval_methods.hpp"
#include "eval_tables.hpp"

namespace uavtrack::eval {

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      o += '\\';
      o += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

namespace {
std::string number(double v) {
  if (!std::isfinite(v) || std::abs(v) > 1e12) return "null";  // a diverged filter's error
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}
}  // namespace

std::string to_json(const EvalResults& r) {
  std::ostringstream o;
  o << "{\n  \"rule\": " << json_string(core::describe(r.rule)) << ",\n";
  o << "  \"start\": " << json_string(start_description()) << ",\n";
  o << "  \"baseline\": " << json_string(baseline_description()) << ",\n";
  o << "  \"methods\": {";
  bool first = true;
  for (const auto& name : r.methods)
    for (const auto& m : method_catalogue())
      if (m.name == name) {
        o << (first ? "\n" : ",\n") << "    " << json_string(name) << ": "
          << json_string(m.description);
        first = false;
      }
  o << "\n  },\n  \"tracks\": {";
  for (std::size_t ti = 0; ti < r.tracks.size(); ++ti) {
    const auto& t = r.tracks[ti];
    o << (ti ? ",\n" : "\n") << "    " << json_string(t.name) << ": {";
    bool first_m = true;
    for (const auto& name : r.methods) {
      const MethodResult* m = r.find(t, name);
      if (!m) continue;
      const auto rmse = m->rmse();
      o << (first_m ? "\n" : ",\n") << "      " << json_string(name)
        << ": {\"rmse_m\": " << (rmse ? number(*rmse) : "null")
        << ", \"completeness\": " << number(m->error.completeness) << "}";
      first_m = false;
    }
    o << "\n    }";
  }
  o << "\n  },\n  \"details\": {";
  for (std::size_t ti = 0; ti < r.tracks.size(); ++ti) {
    const auto& t = r.tracks[ti];
    o << (ti ? ",\n" : "\n") << "    " << json_string(t.name)
      << ": {\"duration_s\": " << number(t.duration_s)
      << ", \"turn_rate_radps\": " << number(t.turn_rate_radps) << ", \"runs\": {";
    bool first_m = true;
    for (const auto& name : r.methods) {
      const MethodResult* m = r.find(t, name);
      if (!m) continue;
      const core::ErrorComponents& c = m->error.components;
      o << (first_m ? "\n" : ",\n") << "      " << json_string(name)
        << ": {\"rmse_all_m\": " << number(m->error.rmse_m)
        << ", \"max_error_m\": " << number(m->error.max_error_m)
        << ", \"diverged\": " << (m->error.diverged ? "true" : "false")
        << ", \"incomplete\": " << (m->error.incomplete ? "true" : "false")
        << ", \"states\": " << m->states << ", \"matched\": " << m->error.matched
        << ", \"mean_radial_m\": " << number(c.mean.x())
        << ", \"mean_tangential_m\": " << number(c.mean.y())
        << ", \"mean_vertical_m\": " << number(c.mean.z())
        << ", \"rms_radial_m\": " << number(c.rms.x())
        << ", \"rms_tangential_m\": " << number(c.rms.y())
        << ", \"rms_vertical_m\": " << number(c.rms.z());
      o << ", \"ends_no_points\": " << m->ends.no_points
        << ", \"ends_background\": " << m->ends.background
        << ", \"ends_diverged\": " << m->ends.diverged
        << ", \"captured_s\": " << number(m->captured_s);
      if (m->known_start_ns)
        o << ", \"starts\": " << m->starts << ", \"first_start_after_visible_s\": "
          << (m->first_start_ns ? number(core::to_seconds(*m->first_start_ns - *m->known_start_ns))
                                : "null");
      o << "}";
      first_m = false;
    }
    o << "\n    }}";
  }
  o << "\n  }\n}\n";
  return o.str();
}

}  // namespace uavtrack::eval
