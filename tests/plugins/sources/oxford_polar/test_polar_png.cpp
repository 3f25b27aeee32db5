// rslam_polar_png: one polar PNG ↔ PolarScan (byte layout, quantisation, azimuth and stamp
// conventions), radar.timestamps, gt/radar_odometry.csv ↔ absolute poses, the folder writer.
#include <gtest/gtest.h>

#include <fstream>

#include "oxford_test_support.hpp"

using namespace rslam;
using namespace rslam::oxford;
using namespace rslam::oxford::test;

TEST(PolarPng, RowMetadataIsLittleEndianStampEncoderAndValidFlag) {
  PolarScan s = syntheticScan(0, 4, 3);
  s.azimuth_stamp_ns[1] = 0x0001020304050607LL * 1000;  // µs 0x0001020304050607
  const std::vector<std::uint8_t> img = encodePolarImage(s, PolarFormat{});
  ASSERT_EQ(img.size(), 4u * (11 + 3));
  const std::uint8_t* row1 = img.data() + 14;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(row1[i], 7 - i) << "byte " << i;
  // Row 1 of 4: encoder 1400 = 0x0578, little-endian.
  EXPECT_EQ(row1[8], 0x78);
  EXPECT_EQ(row1[9], 0x05);
  EXPECT_EQ(row1[10], 255);
  EXPECT_EQ(row1[11], quantizePower(s.at(1, 0)));
}

TEST(PolarPng, ClockwiseEncoderAnglesBecomeCounterClockwiseAzimuths) {
  PolarFormat cw;
  // Encoder a quarter turn (1400 of 5600): 90° clockwise from forward = to the right = −90° in
  // rslam's counter-clockwise azimuth.
  EXPECT_NEAR(azimuthFromEncoder(1400, cw), 1.5 * kPi, 1e-12);
  EXPECT_EQ(azimuthFromEncoder(0, cw), 0.0);
  EXPECT_EQ(encoderFromAzimuth(1.5 * kPi, cw), 1400);
  EXPECT_EQ(encoderFromAzimuth(-0.5 * kPi, cw), 1400);
  PolarFormat ccw;
  ccw.counter_clockwise = true;
  EXPECT_NEAR(azimuthFromEncoder(1400, ccw), 0.5 * kPi, 1e-12);
  EXPECT_EQ(encoderFromAzimuth(0.5 * kPi, ccw), 1400);
  // Rounding to the nearest step, wrapping at a full turn.
  const double step = 2.0 * kPi / 5600;
  EXPECT_EQ(encoderFromAzimuth(0.49 * step, ccw), 0);
  EXPECT_EQ(encoderFromAzimuth(0.51 * step, ccw), 1);
  EXPECT_EQ(encoderFromAzimuth(2.0 * kPi - 0.4 * step, ccw), 0);
}

TEST(PolarPng, PowerIsRoundedAndClampedToABytes) {
  EXPECT_EQ(quantizePower(-3.0f), 0);
  EXPECT_EQ(quantizePower(std::nanf("")), 0);
  EXPECT_EQ(quantizePower(0.49f), 0);
  EXPECT_EQ(quantizePower(0.5f), 1);
  EXPECT_EQ(quantizePower(60.4f), 60);
  EXPECT_EQ(quantizePower(254.6f), 255);
  EXPECT_EQ(quantizePower(1e9f), 255);
}

TEST(PolarPng, MicrosecondsRoundToNearest) {
  EXPECT_EQ(toMicroseconds(1499), 1);
  EXPECT_EQ(toMicroseconds(1500), 2);
  EXPECT_EQ(toMicroseconds(-1500), -2);
  EXPECT_EQ(toMicroseconds(kStart_ns), kStart_ns / 1000);
  EXPECT_EQ(fromMicroseconds(1547131046353776LL), 1547131046353776000LL);
}

TEST(PolarPng, RoundTripEqualsWithinQuantisation) {
  const auto dir = scratchDir();
  for (const bool ccw : {false, true}) {
    PolarFormat f;
    f.counter_clockwise = ccw;
    const PolarScan in = syntheticScan(3, 400, 300, /*on_grid=*/false, f);
    const std::string path = (dir / fileNameForStamp(toMicroseconds(in.stamp_ns))).string();
    writePolarPng(path, in, f);
    const DecodedScan d = readPolarPng(path, f);
    const PolarScan& out = d.scan;
    EXPECT_EQ(d.invalid_rows, 0u);
    EXPECT_EQ(d.width, 311);
    ASSERT_EQ(out.rows(), 400);
    ASSERT_EQ(out.bins, 300);
    EXPECT_EQ(out.range_resolution_m, f.range_resolution_m);
    EXPECT_EQ(out.stamp_ns, fromMicroseconds(toMicroseconds(in.stamp_ns)));  // the file name's
    const double half_step = kPi / f.encoder_size;
    for (int r = 0; r < 400; ++r) {
      const auto i = static_cast<std::size_t>(r);
      EXPECT_LE(std::abs(angleDiff(out.azimuth_rad[i], in.azimuth_rad[i])), half_step + 1e-12) << r;
      EXPECT_EQ(out.azimuth_stamp_ns[i], fromMicroseconds(toMicroseconds(in.azimuth_stamp_ns[i])));
      EXPECT_LE(std::abs(out.azimuth_stamp_ns[i] - in.azimuth_stamp_ns[i]), 500);
      for (int b = 0; b < 300; ++b) {
        const float want = std::clamp(in.at(r, b), 0.0f, 255.0f);
        ASSERT_LE(std::abs(out.at(r, b) - want), 0.5f) << r << "," << b;
        ASSERT_EQ(out.at(r, b), static_cast<float>(quantizePower(in.at(r, b))));
      }
    }
  }
}

TEST(PolarPng, StampsAndAzimuthsOnTheirGridsRoundTripExactly) {
  const auto dir = scratchDir();
  for (const bool ccw : {false, true}) {
    PolarFormat f;
    f.counter_clockwise = ccw;
    const PolarScan in = syntheticScan(1, 400, 50, /*on_grid=*/true, f);
    const std::string path = (dir / "x.png").string();
    writePolarPng(path, in, f);
    // A name that is not a stamp: the given scan stamp is used.
    const PolarScan out = readPolarPng(path, f, 0, in.stamp_ns).scan;
    EXPECT_EQ(out.stamp_ns, in.stamp_ns);
    EXPECT_EQ(out.azimuth_stamp_ns, in.azimuth_stamp_ns);
    for (int r = 0; r < 400; ++r) {
      const auto i = static_cast<std::size_t>(r);
      EXPECT_EQ(encoderFromAzimuth(out.azimuth_rad[i], f), encoderFromAzimuth(in.azimuth_rad[i], f));
      EXPECT_NEAR(angleDiff(out.azimuth_rad[i], in.azimuth_rad[i]), 0.0, 1e-12);
    }
  }
}

TEST(PolarPng, FileNamesAreMicrosecondStamps) {
  EXPECT_EQ(stampFromFileName("1547131046353776.png"), 1547131046353776LL);
  EXPECT_EQ(stampFromFileName("0001.PNG"), 1);
  EXPECT_FALSE(stampFromFileName("1547131046353776.jpg"));
  EXPECT_FALSE(stampFromFileName("cart_1547131046353776.png"));
  EXPECT_FALSE(stampFromFileName(".png"));
  EXPECT_FALSE(stampFromFileName("99999999999999999999999.png"));  // beyond int64
  EXPECT_EQ(fileNameForStamp(1547131046353776LL), "1547131046353776.png");
}

TEST(PolarPng, TimestampsFileRoundTripsAndNamesTheBadLine) {
  const auto dir = scratchDir();
  const std::string path = (dir / "radar.timestamps").string();
  writeTimestampsFile(path, {{1547131046353776LL, 1}, {1547131046603776LL, 0}});
  const auto e = readTimestampsFile(path);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].stamp_us, 1547131046353776LL);
  EXPECT_EQ(e[0].flag, 1);
  EXPECT_EQ(e[1].flag, 0);
  std::ofstream(path) << "1 1\n\n2\n3 x\n";
  try {
    readTimestampsFile(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("radar.timestamps:4: expected 'timestamp_us flag'"), std::string::npos)
        << err.what();
  }
}

TEST(RadarOdometryCsv, WritesTheLaterScansPoseInTheEarlierScansOxfordFrame) {
  // Two poses in rslam axes: the vehicle drives 1 m forward while turning left by 0.1 rad.
  std::vector<StampedPose> abs = {{1000000, Eigen::Isometry3d::Identity()}, {1250000, Eigen::Isometry3d::Identity()}};
  abs[1].T_world_base = isometryFromXyzRpy(1.0, 0.2, 0.0, 0.0, 0.0, 0.1);
  const auto dir = scratchDir();
  const std::string path = (dir / "radar_odometry.csv").string();
  writeRadarOdometryCsv(path, abs, GroundTruthAxes::ForwardRightDown);
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header,
            "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
            "destination_radar_timestamp");
  // source = the later scan (1250 µs), destination = the earlier (1000 µs); Oxford's y points
  // right and z down, so a left turn is a negative yaw and a left offset a negative y.
  EXPECT_EQ(row.substr(0, 10), "1250,1000,");
  std::stringstream ss(row);
  std::vector<double> v;
  for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
  ASSERT_EQ(v.size(), 10u);
  EXPECT_NEAR(v[2], 1.0, 1e-12);
  EXPECT_NEAR(v[3], -0.2, 1e-12);
  EXPECT_NEAR(v[7], -0.1, 1e-12);
  EXPECT_EQ(v[8], 1250.0);
  EXPECT_EQ(v[9], 1000.0);
  // Read back: the same motion in rslam axes, chained from identity.
  const auto back = readRadarOdometryCsv(path, GroundTruthAxes::ForwardRightDown);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].stamp_ns, 1000000);
  EXPECT_EQ(back[1].stamp_ns, 1250000);
  EXPECT_LT(poseError(back[1].T_world_base, abs[1].T_world_base), 1e-12);
}

TEST(RadarOdometryCsv, RoundTripOfA3dTrajectoryInBothAxesConventions) {
  const auto dir = scratchDir();
  std::vector<StampedPose> abs;
  for (int k = 0; k < 40; ++k) abs.push_back({kStart_ns + k * kPeriod_ns, truePose(k)});
  for (const auto axes : {GroundTruthAxes::ForwardRightDown, GroundTruthAxes::ForwardLeftUp}) {
    const std::string path = (dir / "gt.csv").string();
    writeRadarOdometryCsv(path, abs, axes);
    OdometryCsvStats st;
    const auto back = readRadarOdometryCsv(path, axes, &st);
    EXPECT_EQ(st.rows, 39u);
    EXPECT_EQ(st.gaps, 0u);
    ASSERT_EQ(back.size(), abs.size());
    for (std::size_t k = 0; k < abs.size(); ++k) {
      EXPECT_EQ(back[k].stamp_ns, abs[k].stamp_ns);
      EXPECT_LT(poseError(back[k].T_world_base, abs[0].T_world_base.inverse() * abs[k].T_world_base), 1e-9) << k;
    }
  }
}

TEST(RadarOdometryCsv, PrefersRadarStampsSortsRowsAndCountsGapsAndDuplicates) {
  const auto dir = scratchDir();
  const std::string path = (dir / "radar_odometry.csv").string();
  // Columns 0/1 are other stamps (as in the dataset); 8/9 are the PNGs'. Rows out of order, one
  // duplicate, one gap (300 → 400 is missing).
  std::ofstream(path) << "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
                         "destination_radar_timestamp\n"
                         "9,8,1,0,0,0,0,0,200,100\n"
                         "7,6,1,0,0,0,0,0,300,200\n"
                         "9,8,1,0,0,0,0,0,200,100\n"
                         "5,4,1,0,0,0,0,0,500,400\n";
  OdometryCsvStats st;
  const auto p = readRadarOdometryCsv(path, GroundTruthAxes::ForwardLeftUp, &st);
  EXPECT_EQ(st.rows, 4u);
  EXPECT_EQ(st.duplicate_rows, 1u);
  EXPECT_EQ(st.gaps, 1u);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].stamp_ns, 100000);
  EXPECT_EQ(p[3].stamp_ns, 500000);
  EXPECT_NEAR(p[3].T_world_base.translation().x(), 3.0, 1e-12);  // bridged like the SDK
}

TEST(RadarOdometryCsv, MalformedFilesAreErrorsWithFileAndLine) {
  const auto dir = scratchDir();
  const std::string path = (dir / "gt.csv").string();
  auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      readRadarOdometryCsv(path, GroundTruthAxes::ForwardRightDown);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("a,b,c\n1,2,3\n").find("gt.csv:1: expected a radar_odometry.csv header"), std::string::npos);
  const std::string h = "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw\n";
  EXPECT_NE(message(h + "2,1,0,0,0,0,0,nan\n").find("gt.csv:2: expected a finite number for 'yaw', found 'nan'"),
            std::string::npos);
  EXPECT_NE(message(h + "2,1,0,0\n").find("gt.csv:2: expected 8 comma-separated fields, found 4"), std::string::npos);
  EXPECT_NE(message(h + "1,2,0,0,0,0,0,0\n").find("gt.csv:2: the source stamp 1 is not after the destination stamp 2"),
            std::string::npos);
  EXPECT_NE(message(h + "1.5,1,0,0,0,0,0,0\n").find("gt.csv:2: expected integer µs timestamps"), std::string::npos);
  EXPECT_NE(message("").find("the file is empty"), std::string::npos);
}

TEST(FolderWriter, WritesTheDatasetLayoutWithGroundTruthAtTheScanStamps) {
  const auto dir = scratchDir();
  FolderWriter w(dir.string(), PolarFormat{});
  std::vector<StampedPose> gt;
  // Ground truth at 100 Hz starting after scan 0 (which gets none), scans at 4 Hz.
  for (int j = 5; j <= 100; ++j) {
    const StampNs t = kStart_ns + j * 10000000LL;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0.01 * j, 0.0, 0.0);
    gt.push_back({t, T});
  }
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(w.write(syntheticScan(k, 16, 8)));
  EXPECT_FALSE(w.write(syntheticScan(3, 16, 8)));  // same µs stamp: not written
  std::reverse(gt.begin(), gt.end());              // any order
  const auto s = w.finish(gt);
  EXPECT_EQ(s.scans, 4u);
  EXPECT_EQ(s.ground_truth_poses, 3u);
  EXPECT_EQ(s.scans_without_ground_truth, 1u);
  for (int k = 0; k < 4; ++k)
    EXPECT_TRUE(std::filesystem::exists(dir / "radar" / fileNameForStamp(toMicroseconds(kStart_ns + k * kPeriod_ns))));
  const auto ts = readTimestampsFile((dir / "radar.timestamps").string());
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_EQ(ts[1].stamp_us, toMicroseconds(kStart_ns + kPeriod_ns));
  const auto back =
      readRadarOdometryCsv((dir / "gt" / "radar_odometry.csv").string(), GroundTruthAxes::ForwardRightDown);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_NEAR(back[2].T_world_base.translation().x(), 0.5, 1e-12);  // 0.25 s → 0.25 m per scan
  EXPECT_TRUE(std::filesystem::exists(dir / "gt" / "ground_truth.tum"));
  // A second writer in the same folder starts clean.
  FolderWriter again(dir.string(), PolarFormat{});
  EXPECT_EQ(again.removedStaleScans(), 4u);
}

TEST(FolderWriter, InterpolatesPosesLinearlyAndBySlerp) {
  std::vector<StampedPose> p = {{0, Eigen::Isometry3d::Identity()}, {100, Eigen::Isometry3d::Identity()}};
  p[1].T_world_base = isometryFromXyzRpy(2.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  const auto mid = interpolatePose(p, 25);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(xyzRpyFromIsometry(*mid)[5], 0.25, 1e-12);
  EXPECT_FALSE(interpolatePose(p, -1));
  EXPECT_FALSE(interpolatePose(p, 101));
  EXPECT_TRUE(interpolatePose(p, 100));
}
