// Trajectory files: TUM, KITTI, the Mine-and-Forest CSV, format detection, and the errors a user
// sees for a bad file (each names the file, the line, what was expected and what was found).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rslam/io/trajectory_io.hpp>

#include <sstream>

#include "eval_test_support.hpp"

namespace rslam::io {
namespace {

using eval::test::pose;
using eval::test::scratchPath;
using eval::test::writeScratchFile;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Runs f, expects std::runtime_error, returns its message.
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::runtime_error";
  return "";
}

TEST(TumStamp, DecimalSecondsAreParsedExactlyIntoNanoseconds) {
  EXPECT_EQ(parseStampSeconds("1600000000.123456789"), 1600000000123456789);
  EXPECT_EQ(parseStampSeconds("12"), 12'000'000'000);
  EXPECT_EQ(parseStampSeconds("0.5"), 500'000'000);
  EXPECT_EQ(parseStampSeconds(".5"), 500'000'000);
  EXPECT_EQ(parseStampSeconds("-0.25"), -250'000'000);
  EXPECT_EQ(parseStampSeconds("+3.000000001"), 3'000'000'001);
  // Scientific notation is shifted in decimal, not computed in floating point.
  EXPECT_EQ(parseStampSeconds("1.600000000123456789e9"), 1600000000123456789);
  EXPECT_EQ(parseStampSeconds("1.5E-3"), 1'500'000);
  EXPECT_EQ(parseStampSeconds("1600000000123456789e-9"), 1600000000123456789);
}

TEST(TumStamp, DigitsBeyondNanosecondsRoundHalfAwayFromZero) {
  EXPECT_EQ(parseStampSeconds("0.0000000015"), 2);
  EXPECT_EQ(parseStampSeconds("0.0000000014999"), 1);
  EXPECT_EQ(parseStampSeconds("-0.0000000015"), -2);
  EXPECT_EQ(parseStampSeconds("0.0000000004"), 0);
}

TEST(TumStamp, MalformedOrOverflowingTextIsRejected) {
  for (const char* bad : {"", "abc", "1.2.3", "1e", "1e+-5", "--1", "1s", "nan", "1e30", "9300000000"})
    EXPECT_THROW(parseStampSeconds(bad), std::invalid_argument) << bad;
}

TEST(TumStamp, FormattingPrintsNineDecimals) {
  EXPECT_EQ(formatStampSeconds(1600000000123456789), "1600000000.123456789");
  EXPECT_EQ(formatStampSeconds(5), "0.000000005");
  EXPECT_EQ(formatStampSeconds(-1'500'000'000), "-1.500000000");
  EXPECT_EQ(formatStampSeconds(0), "0.000000000");
}

TEST(Tum, RoundTripKeepsNanosecondsExactly) {
  std::vector<StampedPose> poses = {{1600000000123456789, pose(1.25, -2.5, 0.125, 0.3)},
                                    {1600000000123456790, pose(1e-7, 123456.789, -3.0, -2.0, 0.4)},
                                    {-7, pose(0, 0, 0)}};
  const auto path = scratchPath("round_trip.tum");
  writeTum(path, poses);
  const auto back = readTum(path);
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].stamp_ns, poses[i].stamp_ns);
    // Shortest round-trip printing: translations come back bit for bit.
    EXPECT_EQ(back[i].T_world_base.translation(), poses[i].T_world_base.translation());
    EXPECT_TRUE(back[i].T_world_base.linear().isApprox(poses[i].T_world_base.linear(), 1e-14));
  }
}

TEST(Tum, FormattedLineHasEightColumnsNoNewlineAndPositiveQw) {
  StampedPose p{1600000000123456789, pose(1.5, 2, 3, 0.0)};
  // A rotation of 2π−0.1 about z: Eigen may give qw < 0; the line must carry qw ≥ 0.
  p.T_world_base.linear() = Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto line = formatTumLine(p);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  std::istringstream fields(line);
  std::vector<std::string> columns;
  for (std::string c; fields >> c;) columns.push_back(c);
  ASSERT_EQ(columns.size(), 8u);
  EXPECT_EQ(columns[0], "1600000000.123456789");
  EXPECT_EQ(columns[1], "1.5");
  EXPECT_GE(std::stod(columns[7]), 0.0);
}

TEST(Tum, CommentsAndBlankLinesAreSkippedAndQuaternionsNormalised) {
  std::istringstream in(
      "# timestamp tx ty tz qx qy qz qw\n"
      "\n"
      "1.0 1 2 3 0 0 0 2   # a quaternion of norm 2\r\n"
      "  2.5\t4 5 6 0 0 1 1\n");
  const auto poses = readTum(in, "memory.tum");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].stamp_ns, 1'000'000'000);
  EXPECT_TRUE(poses[0].T_world_base.linear().isApprox(Eigen::Matrix3d::Identity()));
  EXPECT_EQ(poses[1].stamp_ns, 2'500'000'000);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(poses[1].T_world_base.linear().isApprox(expected, 1e-12));
  EXPECT_EQ(poses[1].T_world_base.translation(), Eigen::Vector3d(4, 5, 6));
}

TEST(Kitti, ReadingGivesIndexStampsOrTheGivenStamps) {
  const auto path = writeScratchFile("poses.txt",
                                     "1 0 0 0 0 1 0 0 0 0 1 0\n"
                                     "0 -1 0 1.5 1 0 0 2.5 0 0 1 -0.5\n");
  const auto indexed = readKitti(path);
  ASSERT_EQ(indexed.size(), 2u);
  EXPECT_EQ(indexed[0].stamp_ns, 0);
  EXPECT_EQ(indexed[1].stamp_ns, 1);
  EXPECT_EQ(indexed[1].T_world_base.translation(), Eigen::Vector3d(1.5, 2.5, -0.5));
  EXPECT_TRUE(indexed[1].T_world_base.linear().isApprox(
      Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));

  const auto stamped = readKitti(path, {100, 200});
  EXPECT_EQ(stamped[1].stamp_ns, 200);
  EXPECT_THAT(errorOf([&] {
                readKitti(path, {1, 2, 3});
              }),
              AllOf(HasSubstr(path), HasSubstr("expected 3 poses"), HasSubstr("found 2")));
}

TEST(Kitti, WriteThenReadReproducesThePoses) {
  const auto poses = eval::test::wigglyPath(20);
  const auto path = scratchPath("kitti.txt");
  writeKitti(path, poses);
  const auto back = readKitti(path);
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_TRUE(back[i].T_world_base.isApprox(poses[i].T_world_base, 1e-14));
}

TEST(Kitti, SlightlyNonOrthonormalRotationsAreProjectedButScaledOnesRejected) {
  std::istringstream printed("1.000001 0 0 0 0 0.999999 0 0 0 0 1 0\n");
  const auto poses = readKitti(printed, "printed.txt");
  const Eigen::Matrix3d R = poses[0].T_world_base.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);

  std::istringstream scaled("2 0 0 0 0 2 0 0 0 0 2 0\n");
  EXPECT_THAT(errorOf([&] { readKitti(scaled, "scaled.txt"); }),
              AllOf(HasSubstr("scaled.txt:1:"), HasSubstr("expected a rotation matrix")));
}

TEST(DatasetCsv, SecondsAndNanosecondsCombineExactlyWithOrWithoutHeader) {
  const std::string rows =
      "1600000000, 123456789, 1.0, 2.0, 3.0, 0, 0, 0, 1\n"
      "1600000001,5,4,5,6,0,0,0.7071067811865476,0.7071067811865476\n";
  for (const bool with_header : {true, false}) {
    const auto path = writeScratchFile(with_header ? "gt_header.csv" : "gt.csv",
                                       (with_header ? "seconds, nanoseconds, x, y, z, qx, qy, qz, qw\n" : "") + rows);
    const auto poses = readDatasetCsv(path);
    ASSERT_EQ(poses.size(), 2u) << path;
    EXPECT_EQ(poses[0].stamp_ns, 1600000000123456789);
    EXPECT_EQ(poses[1].stamp_ns, 1600000001000000005);
    EXPECT_EQ(poses[0].T_world_base.translation(), Eigen::Vector3d(1, 2, 3));
    EXPECT_TRUE(poses[1].T_world_base.linear().isApprox(
        Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
    // The generic reader recognises the CSV by its extension.
    EXPECT_EQ(readTrajectory(path).size(), 2u);
  }
}

TEST(DatasetCsv, NanosecondsOutsideOneSecondAreRejected) {
  const auto path = writeScratchFile("bad_ns.csv", "1600000000,1000000000,1,2,3,0,0,0,1\n");
  EXPECT_THAT(errorOf([&] { readDatasetCsv(path); }),
              AllOf(HasSubstr(path + ":1:"), HasSubstr("[0, 999999999]"), HasSubstr("1000000000")));
}

TEST(DatasetCsv, FractionalSecondsAreAnErrorNotAHeader) {
  const auto path = writeScratchFile("float_seconds.csv", "1600000000.5,0,1,2,3,0,0,0,1\n");
  EXPECT_THAT(errorOf([&] { readDatasetCsv(path); }),
              AllOf(HasSubstr(path + ":1:"), HasSubstr("expected an integer in column 'seconds'"),
                    HasSubstr("\"1600000000.5\"")));
}

TEST(TrajectoryFormat, DetectedFromExtensionCommasAndColumnCount) {
  const auto tum = writeScratchFile("a.txt", "# c\n1.0 1 2 3 0 0 0 1\n");
  const auto kitti = writeScratchFile("b.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n");
  const auto csv_ext = writeScratchFile("c.csv", "sec,nsec,x,y,z,qx,qy,qz,qw\n1,0,1,2,3,0,0,0,1\n");
  const auto csv_commas = writeScratchFile("d.log", "1,0,1,2,3,0,0,0,1\n");
  const auto odd = writeScratchFile("e.tum", "1 2 3\n");
  EXPECT_EQ(detectTrajectoryFormat(tum), "tum");
  EXPECT_EQ(detectTrajectoryFormat(kitti), "kitti");
  EXPECT_EQ(detectTrajectoryFormat(csv_ext), "csv");
  EXPECT_EQ(detectTrajectoryFormat(csv_commas), "csv");
  EXPECT_THAT(errorOf([&] { detectTrajectoryFormat(odd); }),
              AllOf(HasSubstr(odd + ":1:"), HasSubstr("expected 8 columns (TUM) or 12 (KITTI), found 3")));
  EXPECT_EQ(readTrajectory(kitti, "KITTI").size(), 1u);
  EXPECT_THAT(errorOf([&] { readTrajectory(tum, "bag"); }), HasSubstr("found \"bag\""));
}

TEST(TrajectoryErrors, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/rslam/trajectory.tum";
  for (const char* format : {"auto", "tum", "kitti", "csv"})
    EXPECT_THAT(errorOf([&] { readTrajectory(path, format); }), AllOf(HasSubstr(path), HasSubstr("cannot open")));
}

TEST(TrajectoryErrors, WrongColumnCountNamesFileLineExpectedAndFound) {
  const auto tum = writeScratchFile("short_row.tum", "# header\n1.0 1 2 3 0 0 0 1\n2.0 1 2 3 0 0 1\n");
  EXPECT_THAT(errorOf([&] { readTum(tum); }),
              AllOf(HasSubstr(tum + ":3:"), HasSubstr("expected 8 columns"), HasSubstr("found 7")));
  const auto kitti = writeScratchFile("short_row.kitti", "1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_THAT(errorOf([&] { readKitti(kitti); }),
              AllOf(HasSubstr(kitti + ":1:"), HasSubstr("expected 12 columns"), HasSubstr("found 11")));
  const auto csv = writeScratchFile("short_row.csv", "s,ns,x,y,z,qx,qy,qz,qw\n1,0,1,2,3,0,0,0,1\n1,0,1,2,3,0,0,0\n");
  EXPECT_THAT(errorOf([&] { readDatasetCsv(csv); }),
              AllOf(HasSubstr(csv + ":3:"), HasSubstr("expected 9 comma-separated columns"), HasSubstr("found 8")));
}

TEST(TrajectoryErrors, NanRowNamesFileLineAndColumn) {
  const auto tum = writeScratchFile("nan.tum", "1.0 1 2 3 0 0 0 1\n2.0 1 nan 3 0 0 0 1\n");
  EXPECT_THAT(errorOf([&] { readTum(tum); }), AllOf(HasSubstr(tum + ":2:"), HasSubstr("'ty'"), HasSubstr("found NaN")));
  const auto csv = writeScratchFile("nan.csv", "1,0,1,2,3,0,0,0,1\n2,0,1,2,3,NaN,0,0,1\n");
  EXPECT_THAT(errorOf([&] { readDatasetCsv(csv); }),
              AllOf(HasSubstr(csv + ":2:"), HasSubstr("'qx'"), HasSubstr("found NaN")));
  const auto kitti = writeScratchFile("inf.txt", "1 0 0 inf 0 1 0 0 0 0 1 0\n");
  EXPECT_THAT(errorOf([&] { readKitti(kitti); }), AllOf(HasSubstr(kitti + ":1:"), HasSubstr("infinite")));
}

TEST(TrajectoryErrors, ZeroQuaternionAndBadNumbersAreRejected) {
  const auto zero_q = writeScratchFile("zero_q.tum", "1.0 1 2 3 0 0 0 0\n");
  EXPECT_THAT(errorOf([&] { readTum(zero_q); }), AllOf(HasSubstr(zero_q + ":1:"), HasSubstr("non-zero quaternion")));
  const auto bad_number = writeScratchFile("word.tum", "1.0 1 2 three 0 0 0 1\n");
  EXPECT_THAT(
      errorOf([&] { readTum(bad_number); }),
      AllOf(HasSubstr(bad_number + ":1:"), HasSubstr("expected a number in column 'tz'"), HasSubstr("\"three\"")));
  const auto bad_stamp = writeScratchFile("stamp.tum", "1.0.0 1 2 3 0 0 0 1\n");
  EXPECT_THAT(errorOf([&] { readTum(bad_stamp); }),
              AllOf(HasSubstr(bad_stamp + ":1:"), HasSubstr("'timestamp'"), HasSubstr("\"1.0.0\"")));
}

}  // namespace
}  // namespace rslam::io
