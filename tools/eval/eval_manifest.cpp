#include "eval_manifest.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

namespace uavtrack::eval {

namespace fs = std::filesystem;

namespace {

struct ManifestError {
  std::string text;
};

std::string where(const std::string& path, const YAML::Node& n, const std::string& key) {
  return path + ":" + std::to_string(n.Mark().line + 1) + ": " + key;
}

std::string text_of(const std::string& path, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) throw ManifestError{where(path, n, key) + ": expected a string"};
  return n.as<std::string>();
}

std::vector<double> numbers(const std::string& path, const YAML::Node& n, const std::string& key,
                            std::size_t a, std::size_t b) {
  std::vector<double> v;
  if (n.IsSequence())
    for (const auto& x : n) {
      try {
        v.push_back(x.as<double>());
      } catch (const YAML::Exception&) {
        v.clear();
        break;
      }
    }
  if (v.size() != a && v.size() != b)
    throw ManifestError{where(path, n, key) + ": expected a list of " + std::to_string(a) +
                        (a == b ? "" : " or " + std::to_string(b)) + " numbers"};
  return v;
}

std::string resolve(const fs::path& base, const std::string& file) {
  const fs::path p(file);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

EvalCapture entry(const std::string& path, const fs::path& base, const YAML::Node& n) {
  static const std::set<std::string> kKeys{
      "file", "name", "topic", "truth_topic", "truth", "truth_transform", "time_offset", "init"};
  if (!n.IsMap()) throw ManifestError{where(path, n, "recordings") + ": expected a mapping"};
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!kKeys.count(k))
      throw ManifestError{where(path, kv.first, k) +
                          ": unknown key (known: file, name, topic, truth_topic, truth, "
                          "truth_transform, time_offset, init)"};
  }
  if (!n["file"]) throw ManifestError{where(path, n, "file") + ": missing (the recording)"};
  EvalCapture c;
  c.pcap = resolve(base, text_of(path, n["file"], "file"));
  c.name = n["name"] ? text_of(path, n["name"], "name") : fs::path(c.pcap).stem().string();
  if (n["topic"]) c.topic = text_of(path, n["topic"], "topic");
  if (n["truth_topic"]) c.truth_topic = text_of(path, n["truth_topic"], "truth_topic");
  if (n["truth"]) c.truth = resolve(base, text_of(path, n["truth"], "truth"));
  if (c.truth_topic.empty() == c.truth.empty())
    throw ManifestError{where(path, n, "truth") + ": give either truth (a TUM file) or " +
                        "truth_topic (a topic of the bag)"};
  if (n["truth_transform"]) {
    const auto v = numbers(path, n["truth_transform"], "truth_transform", 7, 16);
    std::string text, error;
    for (double x : v) text += std::to_string(x) + " ";
    c.truth_transform = core::parse_rigid_transform(text, error);
    if (!c.truth_transform)
      throw ManifestError{where(path, n["truth_transform"], "truth_transform") + ": " + error};
  }
  if (n["time_offset"]) {
    try {
      c.time_offset_ns = static_cast<core::TimeNs>(n["time_offset"].as<double>() * 1e9);
    } catch (const YAML::Exception&) {
      throw ManifestError{where(path, n["time_offset"], "time_offset") +
                          ": expected seconds (a number)"};
    }
  }
  if (n["init"]) {
    const auto v = numbers(path, n["init"], "init", 3, 3);
    c.init = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  return c;
}

}  // namespace

CaptureList read_manifest(const std::string& path) {
  CaptureList out;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    const YAML::Node list = root["recordings"];
    if (!list || !list.IsSequence() || list.size() == 0)
      throw ManifestError{path + ": recordings: expected a list of recordings"};
    const fs::path base = fs::path(path).parent_path();
    std::set<std::string> names;
    for (const auto& n : list) {
      EvalCapture c = entry(path, base, n);
      if (!names.insert(c.name).second)
        throw ManifestError{where(path, n, "name") + ": '" + c.name +
                            "' twice (give each recording its own name)"};
      out.captures.push_back(std::move(c));
    }
  } catch (const ManifestError& e) {
    out.error = e.text;
    out.captures.clear();
  } catch (const YAML::BadFile&) {
    out.error = path + ": cannot be read";
  } catch (const YAML::Exception& e) {
    out.error = path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
  }
  return out;
}

}  // namespace uavtrack::eval
