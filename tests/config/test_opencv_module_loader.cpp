// The OpenCV module: found where the build puts it, of this build's types, and what it gives
// works; a place without it, or a file that is not one, is refused with the reason.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <string>

#include "opencv_module_loader.hpp"
#include "temp_dir.hpp"

using namespace uavtrack;

TEST_CASE("the module is loaded from UAVTRACK_MODULE_DIR, once, with this build's layout") {
  REQUIRE(std::getenv("UAVTRACK_MODULE_DIR") != nullptr);  // set for every test by the build
  std::string error;
  const detect::OpenCvModule* m = config::opencv_module(error);
  INFO(error);
  REQUIRE(m != nullptr);
  CHECK(m->layout == detect::OpenCvModuleLayout{});
  CHECK(std::string(m->version) == UAVTRACK_VERSION);
  CHECK(config::opencv_module(error) == m);
}

TEST_CASE("the module's YOLO loader names a model file that is not there") {
  std::string error;
  const detect::OpenCvModule* m = config::opencv_module(error);
  REQUIRE(m != nullptr);
  detect::YoloConfig yolo;
  yolo.model_path = "/nonexistent/uav.onnx";
  const detect::DetectorLoad load = m->make_yolo_detector(yolo, {}, {}, {});
  CHECK(load.detector == nullptr);
  CHECK(load.error.find("/nonexistent/uav.onnx") != std::string::npos);
  CHECK(load.error.find("cannot open") != std::string::npos);
}

TEST_CASE("places without the module, or with a file that is not one, are each named") {
  const TempDir dir("opencv-module");
  { std::ofstream(dir.file(detect::kOpenCvModuleFile)) << "not a shared object\n"; }
  std::string error;
  CHECK(config::load_opencv_module({dir.path / "empty", dir.path}, error) == nullptr);
  CHECK(error.find((dir.path / "empty" / detect::kOpenCvModuleFile).string() + ": no such file") !=
        std::string::npos);
  CHECK(error.find(dir.file(detect::kOpenCvModuleFile) + ": ") != std::string::npos);
  CHECK(error.find("no such file", error.find(dir.file(detect::kOpenCvModuleFile))) ==
        std::string::npos);
  // After the failures, the build's own is found.
  CHECK(config::load_opencv_module({dir.path, std::getenv("UAVTRACK_MODULE_DIR")}, error) !=
        nullptr);
}
