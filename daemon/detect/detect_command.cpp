#include "detect_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "capture_scans.hpp"
#include "command_config.hpp"
#include "daemon_config.hpp"
#include "detect_images.hpp"
#include "detect_suite.hpp"
#include "detection_config.hpp"
#include "detection_timing.hpp"
#include "json_output.hpp"

namespace uavtrack::detect_cli {

namespace {
struct DetectArgs {
  std::string capture;
  std::string topic;
  std::string save_images;
  int image_every = 10;
  std::string suite;
  std::string markdown;
  config::CommandConfigArgs config;
  config::JsonOutput json;  // file mode: one JSON line per detection
};

int run_capture(const DetectArgs& a, const config::DaemonConfig& cfg) {
  if (!a.save_images.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.save_images, ec);
    if (ec) {
      std::fprintf(stderr, "uavtrack detect: --save-images %s: %s\n", a.save_images.c_str(),
                   ec.message().c_str());
      return 2;
    }
  }
  pipeline::DetectionStageConfig dc = config::detection_config(cfg);
  if (!dc.detector_error.empty()) {
    std::fprintf(stderr, "uavtrack detect: %s\n", dc.detector_error.c_str());
    return 2;
  }
  dc.build_pixels = !a.save_images.empty();  // the saved images draw on the range image
  pipeline::DetectionStage stage(dc);
  std::uint64_t runs_seen = 0, detections = 0, images = 0;
  core::TimeNs t_first = -1;
  std::string write_error;
  std::string json_lines;
  const std::string err = pipeline::for_each_scan(
      a.capture, cfg.scan,
      [&](const core::ScanView& scan) {
        if (t_first < 0) t_first = scan.t_ns;
        const auto d = stage.on_scan(scan, true);  // no tracker here: every run looks
        if (stage.counters().runs == runs_seen) return;
        runs_seen = stage.counters().runs;
        const double t = core::to_seconds(scan.t_ns - t_first);
        const auto* builtin = dynamic_cast<const detect::BuiltinDetector*>(&stage.detector());
        static const std::vector<detect::Detection> kNone;
        const auto& candidates = builtin ? builtin->candidates() : kNone;
        if (d) {
          ++detections;
          if (a.json.wanted()) {
            char line[512];
            std::snprintf(
                line, sizeof line,
                "{\"t_s\": %.3f, \"sensor_t_ns\": %lld, \"x\": %.3f, \"y\": %.3f, \"z\": %.3f, "
                "\"vx\": %.3f, \"vy\": %.3f, \"vz\": %.3f, \"range_m\": %.3f, \"points\": %d, "
                "\"box\": [%d, %d, %d, %d], \"score\": %.3f}\n",
                t, static_cast<long long>(scan.t_ns), d->position.x(), d->position.y(),
                d->position.z(), d->velocity.x(), d->velocity.y(), d->velocity.z(), d->range_m,
                d->cluster_points, d->box.rect.x, d->box.rect.y, d->box.rect.width,
                d->box.rect.height, d->score);
            json_lines += line;
          }
          if (!a.json.to_stdout()) {
            std::printf(
                "t=%8.3f s  UAV at (%.2f, %.2f, %.2f) m, %.1f m away, %d points, size %.2f x "
                "%.2f x %.2f m, box %dx%d at (%d, %d), score %.2f\n",
                t, d->position.x(), d->position.y(), d->position.z(), d->range_m, d->cluster_points,
                d->extent.x(), d->extent.y(), d->extent.z(), d->box.rect.width, d->box.rect.height,
                d->box.rect.x, d->box.rect.y, d->score);
          }
        }
        const bool save = !a.save_images.empty() && write_error.empty() &&
                          (d || !candidates.empty() || (runs_seen - 1) % a.image_every == 0);
        if (save && stage.last_image()) {
          char name[64];
          std::snprintf(name, sizeof name, "/range_%06llu.png",
                        static_cast<unsigned long long>(runs_seen));
          if (write_detection_png(a.save_images + name, *stage.last_image(), d, candidates,
                                  write_error))
            ++images;
        }
      },
      a.topic);
  if (!err.empty()) {
    std::fprintf(stderr, "uavtrack detect: %s\n", err.c_str());
    return 2;
  }
  if (!write_error.empty()) {
    std::fprintf(stderr, "uavtrack detect: %s\n", write_error.c_str());
    return 2;
  }
  if (a.json.wanted() && !config::write_json(a.json, json_lines, write_error)) {
    std::fprintf(stderr, "uavtrack detect: %s\n", write_error.c_str());
    return 2;
  }
  if (const auto* b = dynamic_cast<const detect::BuiltinDetector*>(&stage.detector());
      b && !a.json.to_stdout()) {
    const auto& c = b->counters();
    std::printf(
        "built-in detector: %llu small groups; rejected: %llu size, %llu tall group, %llu "
        "clearance, %llu neighbours, %llu below, %llu background; %llu fast streaks and %llu "
        "sparse "
        "tracks judged; %llu unconfirmed\n",
        static_cast<unsigned long long>(c.groups), static_cast<unsigned long long>(c.rejected_size),
        static_cast<unsigned long long>(c.rejected_tall),
        static_cast<unsigned long long>(c.rejected_clearance),
        static_cast<unsigned long long>(c.rejected_neighbours),
        static_cast<unsigned long long>(c.rejected_below),
        static_cast<unsigned long long>(c.rejected_background),
        static_cast<unsigned long long>(c.streaks),
        static_cast<unsigned long long>(c.sparse_tracks),
        static_cast<unsigned long long>(c.unconfirmed));
  }
  if (!a.json.to_stdout())
    std::printf("%llu detection runs, %llu detections, %llu images written\n",
                static_cast<unsigned long long>(runs_seen),
                static_cast<unsigned long long>(detections),
                static_cast<unsigned long long>(images));
  return 0;
}

int run_suite(const DetectArgs& a, const config::DaemonConfig& cfg) {
  const std::vector<std::string> names = suite_tracks(a.suite);
  if (names.empty()) {
    std::fprintf(stderr, "uavtrack detect: --suite %s: no NAME.info.json files\n", a.suite.c_str());
    return 2;
  }
  std::vector<TrackFigures> figures;
  for (const std::string& n : names) {
    std::string error;
    auto f = evaluate_track(a.suite, n, cfg, error);
    if (!f) {
      std::fprintf(stderr, "uavtrack detect: %s\n", error.c_str());
      return 2;
    }
    if (!a.json.to_stdout())
      std::fputs(figures_text({*f}).substr(0, figures_text({*f}).find('\n') + 1).c_str(), stdout);
    std::fflush(stdout);
    figures.push_back(std::move(*f));
  }
  std::string json_error;
  if (!config::write_json(a.json, figures_json(figures), json_error)) {
    std::fprintf(stderr, "uavtrack detect: %s\n", json_error.c_str());
    return 2;
  }
  if (!a.json.to_stdout()) {
    const std::string text = figures_text(figures);
    std::fputs(text.substr(text.rfind("UAV tracks")).c_str(), stdout);
  }
  if (!a.markdown.empty()) {
    std::string error;
    const pipeline::DetectionTiming b =
        pipeline::time_detection_on_recording(a.suite + "/" + names.front() + ".pcap", 200, error);
    std::ofstream out(a.markdown);
    out << figures_markdown(figures, b.mean_ms, b.max_ms,
                            "uavtrack detect --suite DIR --markdown " + a.markdown);
    if (!out) {
      std::fprintf(stderr, "uavtrack detect: --markdown %s: cannot write\n", a.markdown.c_str());
      return 2;
    }
  }
  bool all = true;
  for (const auto& f : figures) all = all && f.pass;
  return all ? 0 : 1;
}
}  // namespace

void add_detect_command(CLI::App& app) {
  auto a = std::make_shared<DetectArgs>();
  CLI::App* c = app.add_subcommand(
      "detect", "Automatic initialisation: the detector on a capture, or its figures on a suite");
  c->add_option("file", a->capture, "Recording: pcap/pcapng, ROS 1 bag or Livox Viewer .lvx");
  c->add_option("--topic", a->topic, "A bag's LiDAR topic (default: the only one)");
  c->add_option("--save-images", a->save_images,
                "Write range images as PNG into this folder, detections drawn");
  c->add_option("--image-every", a->image_every, "Also write every Nth image without a detection")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  c->add_option("--suite", a->suite,
                "A simulator output folder (NAME.pcap, .gt.tum, .info.json): measure the figures");
  c->add_option("--markdown", a->markdown, "With --suite: write the figures as Markdown");
  config::add_command_config_options(*c, a->config, "detect and tracker");
  config::add_json_option(*c, a->json,
                          "The detections (one line each) or, with --suite, the figures");
  c->callback([a] {
    config::DaemonConfig cfg;
    if (a->config.given()) {
      const config::LoadResult loaded = config::load_command_config(a->config);
      if (!loaded.ok()) {
        std::fprintf(stderr, "uavtrack detect: %s\n", loaded.describe().c_str());
        throw CLI::RuntimeError(2);
      }
      cfg = loaded.config;
    }
    int code = 0;
    if (!a->suite.empty()) {
      code = run_suite(*a, cfg);
    } else if (!a->capture.empty()) {
      code = run_capture(*a, cfg);
    } else {
      std::fprintf(stderr, "uavtrack detect: give a capture FILE or --suite DIR\n");
      code = 2;
    }
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::detect_cli
