// `rslam eval` logic: what it prints (text and JSON) and how it refuses bad input (exit code 2,
// a message naming the file and what was wrong).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rslam/eval/eval_command.hpp>
#include <rslam/io/trajectory_io.hpp>

#include <cmath>
#include <sstream>

#include "eval_test_support.hpp"

namespace rslam::eval {
namespace {

using test::Json;
using test::JsonReader;
using test::pose;
using test::scratchPath;
using test::writeScratchFile;
using ::testing::HasSubstr;

struct Outcome {
  int code;
  std::string out;
  std::string err;
};

Outcome run(const EvalOptions& options) {
  std::ostringstream out, err;
  const int code = runEval(options, out, err);
  return {code, out.str(), err.str()};
}

// A 300 m straight run at 1 m per 0.1 s; the estimate has a constant lateral offset and stamps
// 2 ms late (inside the 10 ms tolerance).
struct Files {
  std::string gt_csv;
  std::string est_tum;
};

Files writeRun(int frames, double offset_m) {
  const StampNs t0_ns = 1'600'000'000'000'000'000;
  std::string csv = "seconds, nanoseconds, x, y, z, qx, qy, qz, qw\n";
  std::vector<StampedPose> est;
  for (int i = 0; i < frames; ++i) {
    const StampNs t_ns = t0_ns + static_cast<StampNs>(i) * 100'000'000;
    csv += std::to_string(t_ns / 1'000'000'000) + "," + std::to_string(t_ns % 1'000'000'000) + "," + std::to_string(i) +
           ",0,0,0,0,0,1\n";
    est.push_back({t_ns + 2'000'000, pose(i, offset_m, 0)});
  }
  Files f{writeScratchFile("gt.csv", csv), scratchPath("est.tum")};
  io::writeTum(f.est_tum, est);
  return f;
}

TEST(EvalCommand, JsonOutputParsesToTheExpectedKeys) {
  const auto files = writeRun(301, 0.5);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  options.alignment = "none";
  options.json = true;
  options.se2_drift = true;
  const auto r = run(options);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const Json j = JsonReader::parse(r.out);
  for (const char* key : {"ground_truth", "estimate", "association", "ate", "kitti_drift", "kitti_drift_se2"})
    EXPECT_TRUE(j.has(key)) << key;
  EXPECT_EQ(j["ground_truth"]["format"].string, "csv");
  EXPECT_EQ(j["ground_truth"]["poses"].number, 301);
  EXPECT_EQ(j["estimate"]["format"].string, "tum");
  EXPECT_EQ(j["association"]["method"].string, "nearest");
  EXPECT_EQ(j["association"]["max_dt_s"].number, 0.01);
  EXPECT_EQ(j["association"]["matched"].number, 301);
  EXPECT_EQ(j["association"]["dropped"].number, 0);
  EXPECT_EQ(j["ate"]["alignment"].string, "none");
  EXPECT_NEAR(j["ate"]["rmse_m"].number, 0.5, 1e-12);
  for (const char* key : {"count", "mean_m", "median_m", "max_m", "scale"}) EXPECT_TRUE(j["ate"].has(key)) << key;
  const Json& drift = j["kitti_drift"];
  EXPECT_EQ(drift["mode"].string, "se3");
  EXPECT_TRUE(drift["available"].boolean);
  EXPECT_EQ(drift["segments"].number, 20 + 10);  // 100 m: f = 0..190 (20); 200 m: f = 0..90 (10)
  EXPECT_NEAR(drift["t_rel_percent"].number, 0.0, 1e-9);
  EXPECT_EQ(drift["per_length"].array.size(), 8u);
  EXPECT_EQ(drift["per_length"].array[7]["t_rel_percent"].type, Json::Type::Null);  // no 800 m segment
  EXPECT_EQ(j["kitti_drift_se2"]["mode"].string, "se2");
}

TEST(EvalCommand, TextOutputStatesAlignmentDriftAndMatchedCount) {
  const auto files = writeRun(301, 0.5);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  const auto r = run(options);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ATE (alignment se3): rmse 0.0000 m"));
  EXPECT_THAT(r.out, HasSubstr("matched:      301 pairs, 0 estimate poses dropped"));
  EXPECT_THAT(r.out, HasSubstr("KITTI drift SE(3): t_rel 0.0000 %, r_rel 0.0000 deg/100 m over 30 segments"));
}

TEST(EvalCommand, ShortRunSaysTooShortInsteadOfPrintingZeroDrift) {
  const auto files = writeRun(60, 0.0);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  const auto text = run(options);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("KITTI drift SE(3): too short (<100 m; ground-truth path 59.0 m): no KITTI drift"));

  options.json = true;
  const auto json = run(options);
  const Json j = JsonReader::parse(json.out);
  EXPECT_FALSE(j["kitti_drift"]["available"].boolean);
  EXPECT_EQ(j["kitti_drift"]["t_rel_percent"].type, Json::Type::Null);
  EXPECT_EQ(j["kitti_drift"]["segments"].number, 0);
  EXPECT_THAT(j["kitti_drift"]["note"].string, HasSubstr("too short"));
}

TEST(EvalCommand, KittiFilesArePairedByIndex) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 50; ++i) poses.push_back({i, pose(i, 0, 0)});
  const auto gt = scratchPath("gt.txt"), est = scratchPath("est.txt");
  io::writeKitti(gt, poses);
  io::writeKitti(est, poses);
  EvalOptions options;
  options.gt_path = gt;
  options.est_path = est;
  options.json = true;
  const auto r = run(options);
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = JsonReader::parse(r.out);
  EXPECT_EQ(j["estimate"]["format"].string, "kitti");
  EXPECT_EQ(j["association"]["method"].string, "index");
  EXPECT_EQ(j["association"]["matched"].number, 50);

  poses.pop_back();
  io::writeKitti(est, poses);
  options.json = false;
  const auto mismatch = run(options);
  EXPECT_EQ(mismatch.code, 2);
  EXPECT_THAT(mismatch.err, HasSubstr("paired by index"));
}

// Issue #13: one pose gave "ATE 0.0000 m over 1 pairs", a 1e308 coordinate an ATE of inf.
TEST(EvalCommand, TooFewPairsReturn2InsteadOfAZeroAte) {
  const auto files = writeRun(2, 0.0);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  const auto r = run(options);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("expected at least 3 associated pose pairs"));
  EXPECT_THAT(r.err, HasSubstr("found 2"));
}

TEST(EvalCommand, NonFiniteAteReturns2) {
  const auto files = writeRun(10, 0.0);
  std::vector<StampedPose> est = io::readTrajectory(files.est_tum);
  est[5].T_world_base.translation().x() = 1e308;
  io::writeTum(files.est_tum, est);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  const auto r = run(options);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("not finite"));
}

TEST(EvalCommand, MissingFileReturns2AndNamesIt) {
  const auto files = writeRun(10, 0.0);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = "/nonexistent/est.tum";
  const auto r = run(options);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/est.tum"));
  EXPECT_THAT(r.err, HasSubstr("cannot open"));
}

TEST(EvalCommand, MalformedFileReturns2WithFileAndLine) {
  const auto files = writeRun(10, 0.0);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = writeScratchFile("bad.tum", "1.0 1 2 3 0 0 0 1\n2.0 1 2 3 0 0 nan 1\n");
  const auto r = run(options);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(options.est_path + ":2:"));
}

TEST(EvalCommand, BadOptionsReturn2) {
  const auto files = writeRun(10, 0.0);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  options.alignment = "affine";
  const auto bad_alignment = run(options);
  EXPECT_EQ(bad_alignment.code, 2);
  EXPECT_THAT(bad_alignment.err, HasSubstr("expected an alignment none, se3, se2 or sim3, found \"affine\""));
  options.alignment = "se3";
  for (const double bad_s : {-1.0, std::nan(""), 1e300}) {
    options.max_dt_s = bad_s;
    const auto r = run(options);
    EXPECT_EQ(r.code, 2) << bad_s;
    EXPECT_THAT(r.err, HasSubstr("max_dt_s: expected seconds in [0, 1e6]")) << bad_s;
  }
  options.max_dt_s = 0.01;
  options.association = "closest";
  EXPECT_EQ(run(options).code, 2);
}

TEST(EvalCommand, NoMatchingStampsReturns2AndShowsBothTimeSpans) {
  const auto files = writeRun(10, 0.0);
  const auto other_clock = scratchPath("other.tum");
  io::writeTum(other_clock, {{5'000'000'000, pose(0, 0, 0)}, {6'000'000'000, pose(1, 0, 0)}});
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = other_clock;
  const auto r = run(options);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("no estimate pose could be associated"));
  EXPECT_THAT(r.err, HasSubstr("[5.000000000, 6.000000000] s"));
  EXPECT_THAT(r.err, HasSubstr("[1600000000.000000000, 1600000000.900000000] s"));
}

TEST(EvalCommand, InterpolatedAssociationIsAnOption) {
  const auto files = writeRun(30, 0.0);
  EvalOptions options;
  options.gt_path = files.gt_csv;
  options.est_path = files.est_tum;
  options.association = "interpolate";
  options.json = true;
  const auto r = run(options);
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = JsonReader::parse(r.out);
  EXPECT_EQ(j["association"]["method"].string, "interpolate");
  EXPECT_EQ(j["association"]["matched"].number, 29);  // the last estimate is after the last gt
  EXPECT_EQ(j["association"]["dropped"].number, 1);
  EXPECT_NEAR(j["ate"]["rmse_m"].number, 0.0, 1e-9);
}

}  // namespace
}  // namespace rslam::eval
