#include "opencv_module_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace uavtrack::config {

namespace {

struct Loaded {
  const detect::OpenCvModule* module = nullptr;
  std::string error;
};

std::vector<std::filesystem::path> module_dirs() {
  if (const char* dir = std::getenv("UAVTRACK_MODULE_DIR"); dir && *dir) return {dir};
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "lib" / "uavtrack");
  dirs.emplace_back(UAVTRACK_INSTALLED_MODULE_DIR);
  return dirs;
}

// Opens one file and checks that it is a module of this build's types.
const detect::OpenCvModule* open_module(const std::filesystem::path& file, std::string& why) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    why = e ? e : "dlopen failed";
    return nullptr;
  }
  using Entry = const detect::OpenCvModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, detect::kOpenCvModuleEntry));
  const detect::OpenCvModule* m = entry ? entry() : nullptr;
  if (!m) {
    why = std::string("no ") + detect::kOpenCvModuleEntry + " in it";
  } else if (!(m->layout == detect::OpenCvModuleLayout{}) ||
             std::string(m->version) != UAVTRACK_VERSION) {
    why = std::string("built as version ") + m->version + " with other types than this " +
          UAVTRACK_VERSION + " (install the uavtrack binary and its module from one build)";
  } else {
    return m;  // kept loaded: its detectors live until the process ends
  }
  dlclose(handle);
  return nullptr;
}

}  // namespace

const detect::OpenCvModule* load_opencv_module(const std::vector<std::filesystem::path>& dirs,
                                               std::string& error) {
  std::string tried;
  for (const auto& dir : dirs) {
    const auto file = dir / detect::kOpenCvModuleFile;
    std::error_code ec;
    std::string why = "no such file";
    if (std::filesystem::exists(file, ec)) {
      if (const detect::OpenCvModule* m = open_module(file, why)) return m;
    }
    tried += (tried.empty() ? " " : "; ") + file.string() + ": " + why;
  }
  error = "the OpenCV module " + std::string(detect::kOpenCvModuleFile) +
          " did not load:" + (tried.empty() ? std::string(" no place to look") : tried);
  return nullptr;
}

const detect::OpenCvModule* opencv_module(std::string& error) {
  static const Loaded loaded = [] {
    Loaded l;
    l.module = load_opencv_module(module_dirs(), l.error);
    return l;
  }();
  if (!loaded.module) error = loaded.error;
  return loaded.module;
}

}  // namespace uavtrack::config
