#include <catch2/catch.hpp>

#include "eval_methods.hpp"

using namespace uavtrack;
using namespace uavtrack::eval;

TEST_CASE("the catalogue holds the method names of the tables") {
  std::vector<std::string> names;
  for (const auto& m : method_catalogue()) names.push_back(m.name);
  const std::vector<std::string> expected = {
      "const-2",          "const-5",          "const-10",
      "const-20",         "const-50",         "kf",
      "kf-ast",           "kf-adt",           "ekf",
      "ekf-ast",          "ekf-adt",          "imm",
      "imm-ast",          "imm-adt",          "kf-paper",
      "ekf-paper",        "kf-decay-none",    "kf-decay-linear",
      "kf-fuse-mean",     "kf-fuse-weighted", "ekf-decay-none",
      "ekf-decay-linear", "ekf-fuse-mean",    "ekf-fuse-weighted"};
  CHECK(names == expected);
  CHECK_FALSE(method_config("ekf-decay-exponential"));
  CHECK_FALSE(method_config("const-3"));
}

TEST_CASE("constant windows are core's baseline: one KF-CV estimator over a fixed window") {
  for (int n : {2, 5, 10, 20, 50}) {
    const auto c = method_config("const-" + std::to_string(n));
    REQUIRE(c);
    const core::DualTrackerConfig b = core::baseline_config(n);
    CHECK(c->model == core::MotionModel::kf_cv);
    CHECK(c->model == b.model);
    CHECK(c->estimators == core::Estimators::ast_only);
    CHECK(c->ast.min_scans == n);
    CHECK(c->ast.max_scans == n);
    CHECK_FALSE(c->window_policy.speed_term);
    CHECK(core::validate(*c).empty());
  }
}

TEST_CASE("adaptive methods set model, estimators, decay and fusion") {
  struct Row {
    const char* name;
    core::MotionModel model;
    core::Estimators estimators;
    core::Decay decay;
    core::FusionMethod fusion;
  };
  using core::Decay;
  using core::Estimators;
  using core::FusionMethod;
  using core::MotionModel;
  const Row rows[] = {
      {"kf", MotionModel::kf_cv, Estimators::both, Decay::exponential, FusionMethod::ici},
      {"kf-ast", MotionModel::kf_cv, Estimators::ast_only, Decay::exponential, FusionMethod::ici},
      {"kf-adt", MotionModel::kf_cv, Estimators::adt_only, Decay::exponential, FusionMethod::ici},
      {"ekf", MotionModel::ekf_ctrv, Estimators::both, Decay::exponential, FusionMethod::ici},
      {"ekf-ast", MotionModel::ekf_ctrv, Estimators::ast_only, Decay::exponential,
       FusionMethod::ici},
      {"ekf-adt", MotionModel::ekf_ctrv, Estimators::adt_only, Decay::exponential,
       FusionMethod::ici},
      {"imm", MotionModel::imm, Estimators::both, Decay::exponential, FusionMethod::ici},
      {"imm-ast", MotionModel::imm, Estimators::ast_only, Decay::exponential, FusionMethod::ici},
      {"imm-adt", MotionModel::imm, Estimators::adt_only, Decay::exponential, FusionMethod::ici},
      {"ekf-paper", MotionModel::ekf_ctrv, Estimators::both, Decay::exponential, FusionMethod::ici},
      {"kf-decay-none", MotionModel::kf_cv, Estimators::both, Decay::none, FusionMethod::ici},
      {"kf-decay-linear", MotionModel::kf_cv, Estimators::both, Decay::linear, FusionMethod::ici},
      {"kf-fuse-mean", MotionModel::kf_cv, Estimators::both, Decay::exponential,
       FusionMethod::mean},
      {"kf-fuse-weighted", MotionModel::kf_cv, Estimators::both, Decay::exponential,
       FusionMethod::weighted},
      {"ekf-decay-none", MotionModel::ekf_ctrv, Estimators::both, Decay::none, FusionMethod::ici},
      {"ekf-decay-linear", MotionModel::ekf_ctrv, Estimators::both, Decay::linear,
       FusionMethod::ici},
      {"ekf-fuse-mean", MotionModel::ekf_ctrv, Estimators::both, Decay::exponential,
       FusionMethod::mean},
      {"ekf-fuse-weighted", MotionModel::ekf_ctrv, Estimators::both, Decay::exponential,
       FusionMethod::weighted},
  };
  for (const Row& r : rows) {
    INFO(r.name);
    const auto c = method_config(r.name);
    REQUIRE(c);
    CHECK(c->model == r.model);
    CHECK(c->estimators == r.estimators);
    CHECK(c->weighting.decay == r.decay);
    CHECK(c->fusion == r.fusion);
    CHECK(c->ast.min_scans == 1);
    CHECK(c->ast.max_scans == 5);
    CHECK(c->adt.min_scans == 10);
    CHECK(c->adt.max_scans == 50);
    CHECK(core::validate(*c).empty());
  }
}

TEST_CASE("a method keeps the base configuration's other parameters") {
  core::DualTrackerConfig base;
  base.search_sigma = 3.5;
  base.weighting.gamma_per_s = 4.0;
  base.fusion = core::FusionMethod::mean;  // the method decides the fusion
  for (const char* name : {"const-10", "ekf", "kf-decay-linear"}) {
    const auto c = method_config(name, base);
    REQUIRE(c);
    CHECK(c->search_sigma == 3.5);
    CHECK(c->weighting.gamma_per_s == 4.0);
  }
  CHECK(method_config("ekf", base)->fusion == core::FusionMethod::ici);
}

TEST_CASE("method lists: all, a list in catalogue order, an unknown name") {
  CHECK(parse_method_list("all").names.size() == method_catalogue().size());
  const auto l = parse_method_list("ekf,const-5,ekf");
  CHECK(l.error.empty());
  CHECK(l.names == std::vector<std::string>{"const-5", "ekf"});
  const auto bad = parse_method_list("ekf,ukf");
  CHECK(bad.names.empty());
  CHECK_THAT(bad.error, Catch::Contains("'ukf'") && Catch::Contains("const-2"));
  CHECK_FALSE(parse_method_list("").error.empty());
}

TEST_CASE("the paper's methods leave out what the paper does not have") {
  for (const char* name : {"kf-paper", "ekf-paper"}) {
    INFO(name);
    const auto c = method_config(name);
    REQUIRE(c);
    CHECK(c->association == core::Association::sphere_mean);
    CHECK_FALSE(c->static_mask);
    CHECK(c->background_end_s == 0.0);
    CHECK(core::body_offset(*c) == 0.0);
    CHECK(c->body_offset_vertical_m == 0.0);
    CHECK(c->lifecycle == core::Lifecycle::fixed);
    CHECK_FALSE(c->window_policy.hold_min_points);
    CHECK(core::validate(*c).empty());
  }
  CHECK(method_config("kf-paper")->model == core::MotionModel::kf_cv);
  CHECK(method_config("ekf-paper")->model == core::MotionModel::ekf_ctrv);
  // The others keep what the base configuration says.
  const auto imm = method_config("imm");
  REQUIRE(imm);
  CHECK(imm->association == core::Association::uav_mode);
  CHECK(imm->static_mask);
  CHECK(core::body_offset(*imm) == Approx(0.1 * imm->window_policy.uav_size_m));
}
