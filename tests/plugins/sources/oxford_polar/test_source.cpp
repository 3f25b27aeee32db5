// The source.oxford_polar plugin class, configured as the runtime would (schema defaults +
// overrides) through the shared harness: ports, stamp order, ground-truth interleaving, the time
// window, counters, and every kind of bad input ending in an error that names the file.
#include <gtest/gtest.h>
#include <rslam/testing.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "oxford_test_support.hpp"
#include "rslam/oxford/oxford_polar_source.hpp"

using namespace rslam;
using namespace rslam::oxford;
using namespace rslam::oxford::test;
using rslam::testing::defaultParams;
using rslam::testing::RecordingEmitter;
using rslam::testing::TestContext;

namespace {

struct Stream {
  std::vector<std::pair<std::size_t, Message>> messages;  // (port, message) in emission order
  std::size_t scans = 0, ground_truth = 0;
};

class OrderedEmitter : public Emitter {
 public:
  void emit(std::size_t port, Message msg) override { run.messages.emplace_back(port, std::move(msg)); }
  Stream run;
};

Stream runAll(OxfordPolarSource& src) {
  OrderedEmitter out;
  while (true) {
    const std::size_t before = out.run.messages.size();
    if (!src.next(out)) {
      EXPECT_EQ(out.run.messages.size(), before) << "next() returned false but emitted";
      break;
    }
    EXPECT_EQ(out.run.messages.size(), before + 1) << "next() must emit exactly one message";
  }
  for (std::size_t k = 0; k < out.run.messages.size(); ++k) {
    const auto& [port, msg] = out.run.messages[k];
    if (k) {
      EXPECT_LE(out.run.messages[k - 1].second.stamp_ns, msg.stamp_ns) << "message " << k;
    }
    if (port == OxfordPolarSource::kPolarPort) {
      ++out.run.scans;
      EXPECT_EQ(msg.kind(), DataKind::PolarScan);
    } else {
      ++out.run.ground_truth;
      EXPECT_EQ(port, OxfordPolarSource::kGroundTruthPort);
      EXPECT_EQ(msg.kind(), DataKind::GroundTruth);
    }
  }
  return out.run;
}

Params paramsFor(const std::filesystem::path& dir, std::map<std::string, ParamValue> overrides = {}) {
  overrides.emplace("folder", dir.string());
  return defaultParams<OxfordPolarSource>(overrides);
}

// The message of the exception configure() or reading throws.
std::string errorOf(const Params& p) {
  TestContext ctx;
  OxfordPolarSource src;
  try {
    src.configure(p, ctx);
    runAll(src);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(OxfordSource, SchemaDeclaresEveryParameterAndThePorts) {
  const ParamSchema s = OxfordPolarSource::schema();
  for (const char* key :
       {"folder", "range_resolution_m", "encoder_size", "counter_clockwise", "start_s", "end_s", "max_scans",
        "max_invalid_row_fraction", "ground_truth", "read_ground_truth", "ground_truth_axes"}) {
    const ParamSpec* p = s.find(key);
    ASSERT_NE(p, nullptr) << key;
    EXPECT_FALSE(p->description.empty()) << key;
  }
  EXPECT_EQ(s.find("folder")->unit, "path");
  EXPECT_EQ(s.find("ground_truth")->unit, "path");
  EXPECT_EQ(s.find("range_resolution_m")->unit, "m");
  EXPECT_EQ(std::get<double>(s.find("range_resolution_m")->default_value), 0.0438);
  EXPECT_EQ(std::get<std::int64_t>(s.find("encoder_size")->default_value), 5600);
  EXPECT_EQ(std::get<bool>(s.find("counter_clockwise")->default_value), false);
  const auto ports = OxfordPolarSource().outputs();
  ASSERT_EQ(ports.size(), 2u);
  EXPECT_EQ(ports[0].name, "polar");
  EXPECT_EQ(ports[0].kind, DataKind::PolarScan);
  EXPECT_EQ(ports[1].name, "ground_truth");
  EXPECT_EQ(ports[1].kind, DataKind::GroundTruth);
}

TEST(OxfordSource, StreamsScansWithGroundTruthInterleavedByStamp) {
  const auto dir = scratchDir();
  writeDataset(dir, 12);
  TestContext ctx;
  OxfordPolarSource src;
  src.configure(paramsFor(dir), ctx);
  EXPECT_DOUBLE_EQ(src.progress(), 0.0);
  const Stream r = runAll(src);
  EXPECT_EQ(r.scans, 12u);
  EXPECT_EQ(r.ground_truth, 12u);
  EXPECT_DOUBLE_EQ(src.progress(), 1.0);
  // Ground truth first at equal stamps, then the scan; poses chained from the first scan.
  ASSERT_EQ(r.messages[0].first, OxfordPolarSource::kGroundTruthPort);
  ASSERT_EQ(r.messages[1].first, OxfordPolarSource::kPolarPort);
  EXPECT_EQ(r.messages[0].second.stamp_ns, r.messages[1].second.stamp_ns);
  int k = 0;
  for (const auto& [port, msg] : r.messages) {
    if (port == OxfordPolarSource::kGroundTruthPort) {
      EXPECT_LT(poseError(msg.get<GroundTruthPose>()->T_world_base, truePose(0).inverse() * truePose(k)), 1e-9) << k;
      continue;
    }
    const PolarScan& s = *msg.get<PolarScan>();
    EXPECT_EQ(msg.stamp_ns, kStart_ns + k * kPeriod_ns);
    EXPECT_EQ(s.stamp_ns, msg.stamp_ns);
    EXPECT_EQ(s.rows(), 400);
    EXPECT_EQ(s.bins, 200);
    EXPECT_EQ(s.range_resolution_m, 0.0438);
    EXPECT_EQ(s.azimuth_stamp_ns.size(), 400u);
    EXPECT_EQ(s.azimuth_stamp_ns.front(), s.stamp_ns);
    ++k;
  }
  EXPECT_EQ(ctx.counter("scans"), 12.0);
  EXPECT_EQ(ctx.counter("ground_truth_poses"), 12.0);
  EXPECT_EQ(ctx.counter("dropped_invalid_rows"), 0.0);
  RecordingEmitter after;
  EXPECT_FALSE(src.next(after));  // stays at the end
}

TEST(OxfordSource, TimeWindowAndMaxScansSelectScansAndTheirGroundTruth) {
  const auto dir = scratchDir();
  writeDataset(dir, 12);
  TestContext ctx;
  OxfordPolarSource src;
  // Scans at 0, 0.25, ... 2.75 s: [0.5, 2.0] holds 7 of them, max_scans keeps 5.
  src.configure(paramsFor(dir, {{"start_s", 0.5}, {"end_s", 2.0}, {"max_scans", std::int64_t{5}}}), ctx);
  ASSERT_EQ(src.scans().size(), 5u);
  EXPECT_EQ(src.scans().front().stamp_us, toMicroseconds(kStart_ns + 2 * kPeriod_ns));
  const Stream r = runAll(src);
  EXPECT_EQ(r.scans, 5u);
  EXPECT_EQ(r.ground_truth, 5u);  // only within the scans' span
  EXPECT_NE(errorOf(paramsFor(dir, {{"start_s", 100.0}})).find("no scan of"), std::string::npos);
}

TEST(OxfordSource, GroundTruthCanBeSwitchedOffOrGivenAsAnotherFile) {
  const auto dir = scratchDir();
  writeDataset(dir, 4);
  {
    TestContext ctx;
    OxfordPolarSource src;
    src.configure(paramsFor(dir, {{"read_ground_truth", false}}), ctx);
    EXPECT_EQ(runAll(src).ground_truth, 0u);
  }
  {
    TestContext ctx;
    OxfordPolarSource src;
    src.configure(paramsFor(dir, {{"ground_truth", (dir / "gt" / "ground_truth.tum").string()}}), ctx);
    const Stream r = runAll(src);
    EXPECT_EQ(r.ground_truth, 4u);  // the absolute TUM file the writer puts beside the CSV
  }
  std::filesystem::remove_all(dir / "gt");
  {
    TestContext ctx;
    OxfordPolarSource src;
    src.configure(paramsFor(dir), ctx);  // no gt/: no ground truth, no error
    EXPECT_EQ(runAll(src).ground_truth, 0u);
  }
  EXPECT_NE(errorOf(paramsFor(dir, {{"ground_truth", (dir / "nope.csv").string()}})).find("nope.csv' does not exist"),
            std::string::npos);
}

TEST(OxfordSource, CounterClockwiseFlipsTheAzimuths) {
  const auto dir = scratchDir();
  writeDataset(dir, 1);
  TestContext c1, c2;
  OxfordPolarSource cw, ccw;
  cw.configure(paramsFor(dir), c1);
  ccw.configure(paramsFor(dir, {{"counter_clockwise", true}}), c2);
  const auto a = runAll(cw), b = runAll(ccw);
  ASSERT_EQ(a.messages.size(), 1u);  // one scan; a single pose gives no relative-pose row
  ASSERT_EQ(b.messages.size(), 1u);
  const PolarScan& sa = *a.messages[0].second.get<PolarScan>();
  const PolarScan& sb = *b.messages[0].second.get<PolarScan>();
  for (int r = 1; r < 400; r += 37)
    EXPECT_NEAR(angleDiff(sa.azimuth_rad[static_cast<std::size_t>(r)], -sb.azimuth_rad[static_cast<std::size_t>(r)]),
                0.0, 1e-12);
}

// ---- bad input ------------------------------------------------------------------------------

TEST(OxfordSourceBadInput, MissingFolderNamesThePathAndWhatItsParentHolds) {
  const auto dir = scratchDir();
  std::filesystem::create_directories(dir / "2019-01-10-radar-oxford");
  const std::string msg = errorOf(paramsFor(dir / "2019-01-10-radar-oxfrod"));
  EXPECT_NE(msg.find("dataset folder '" + (dir / "2019-01-10-radar-oxfrod").string() + "' does not exist"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("holds: 2019-01-10-radar-oxford/"), std::string::npos) << msg;
  EXPECT_NE(errorOf(defaultParams<OxfordPolarSource>()).find("parameter 'folder' is empty"), std::string::npos);
}

TEST(OxfordSourceBadInput, FolderWithoutRadarSubfolderSaysWhatItHolds) {
  const auto dir = scratchDir();
  std::ofstream(dir / "readme.txt") << "x";
  std::filesystem::create_directories(dir / "gt");
  const std::string msg = errorOf(paramsFor(dir));
  EXPECT_NE(msg.find("has no radar/ folder"), std::string::npos) << msg;
  EXPECT_NE(msg.find("it holds: gt/, readme.txt"), std::string::npos) << msg;
  // Pointing at radar/ itself gets a hint.
  std::filesystem::create_directories(dir / "radar");
  EXPECT_NE(errorOf(paramsFor(dir / "radar")).find("set the folder to its parent"), std::string::npos);
}

TEST(OxfordSourceBadInput, EmptyRadarFolderIsAnErrorSayingWhatWasFound) {
  const auto dir = scratchDir();
  std::filesystem::create_directories(dir / "radar");
  std::string msg = errorOf(paramsFor(dir));
  EXPECT_NE(msg.find("radar' holds no polar scan named <timestamp_us>.png; found nothing (the folder is empty)"),
            std::string::npos)
      << msg;
  std::ofstream(dir / "radar" / "cart.png") << "x";
  std::ofstream(dir / "radar" / "notes.txt") << "x";
  msg = errorOf(paramsFor(dir));
  EXPECT_NE(msg.find("found cart.png, notes.txt"), std::string::npos) << msg;
}

TEST(OxfordSourceBadInput, WrongWidthNamesTheFileAndBothWidths) {
  const auto dir = scratchDir();
  writeDataset(dir, 3, 200);
  const PolarScan narrow = syntheticScan(3, 400, 150);
  const std::string bad = (dir / "radar" / fileNameForStamp(toMicroseconds(narrow.stamp_ns))).string();
  writePolarPng(bad, narrow, PolarFormat{});
  TestContext ctx;
  OxfordPolarSource src;
  src.configure(paramsFor(dir), ctx);
  OrderedEmitter out;
  std::string msg;
  try {
    while (src.next(out)) {}
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("'" + bad + "': polar image is 161 bytes wide, expected 211 like the first scan (200 range bins)"),
            std::string::npos)
      << msg;
  EXPECT_EQ(ctx.counter("scans"), 3.0);  // the good scans before it were delivered
}

TEST(OxfordSourceBadInput, ImagesTooNarrowNotPngOrNotGrayscaleAreErrorsNamingTheFile) {
  const auto dir = scratchDir();
  std::filesystem::create_directories(dir / "radar");
  const std::string png = (dir / "radar" / "1000.png").string();
  writeGrayPng(png, std::vector<std::uint8_t>(4 * 11, 255), 4, 11);
  EXPECT_NE(errorOf(paramsFor(dir)).find("'" + png + "': polar image is 11 bytes wide; expected at least 12"),
            std::string::npos);
  std::ofstream(png, std::ios::trunc) << "GIF89a not a png";
  EXPECT_NE(errorOf(paramsFor(dir)).find("'" + png + "' is not a PNG file"), std::string::npos);
  std::ofstream(png, std::ios::trunc) << "\x89PNG\r\n\x1a\n truncated";
  EXPECT_NE(errorOf(paramsFor(dir)).find("'" + png + "': PNG decoding failed"), std::string::npos);
  cv::imwrite(png, cv::Mat(4, 20, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_NE(errorOf(paramsFor(dir))
                .find("expected an 8-bit grayscale PNG (Oxford polar layout), found 3 channel(s) of 8-bit"),
            std::string::npos)
      << errorOf(paramsFor(dir));
  cv::imwrite(png, cv::Mat(4, 20, CV_16UC1, cv::Scalar(300)));
  EXPECT_NE(errorOf(paramsFor(dir)).find("found 1 channel(s) of 16-bit unsigned"), std::string::npos);
}

TEST(OxfordSourceBadInput, InvalidRowsAreDroppedAndCountedAndAllInvalidScansSkipped) {
  const auto dir = scratchDir();
  writeDataset(dir, 3, 50);
  // Scan 1: rows 10..14 flagged invalid; scan 2: every row invalid.
  for (int k : {1, 2}) {
    const PolarScan s = syntheticScan(k, 400, 50);
    std::vector<std::uint8_t> img = encodePolarImage(s, PolarFormat{});
    for (int r = 0; r < 400; ++r)
      if (k == 2 || (r >= 10 && r < 15)) img[static_cast<std::size_t>(r) * 61 + 10] = 0;
    writeGrayPng((dir / "radar" / fileNameForStamp(toMicroseconds(s.stamp_ns))).string(), img, 400, 61);
  }
  TestContext ctx;
  OxfordPolarSource src;
  src.configure(paramsFor(dir), ctx);
  const Stream r = runAll(src);
  EXPECT_EQ(r.scans, 2u);
  EXPECT_EQ(ctx.counter("dropped_invalid_rows"), 5.0 + 400.0);
  EXPECT_EQ(ctx.counter("dropped_empty_scans"), 1.0);
  const PolarScan* s1 = nullptr;
  for (const auto& [port, m] : r.messages)
    if (port == OxfordPolarSource::kPolarPort && m.stamp_ns == kStart_ns + kPeriod_ns) s1 = m.get<PolarScan>();
  ASSERT_NE(s1, nullptr);
  EXPECT_EQ(s1->rows(), 395);
  EXPECT_EQ(s1->power.size(), 395u * 50u);
  const PolarScan ref = syntheticScan(1, 400, 50);
  EXPECT_EQ(s1->azimuth_stamp_ns[10], ref.azimuth_stamp_ns[15]);  // the rows after the gap moved up
  EXPECT_EQ(r.ground_truth, 3u);                                  // ground truth of the skipped scan still in order
}

TEST(OxfordSourceBadInput, EncoderBeyondAFullTurnNamesTheFileAndRow) {
  const auto dir = scratchDir();
  writeDataset(dir, 3, 50);
  const PolarScan s = syntheticScan(1, 400, 50);
  std::vector<std::uint8_t> img = encodePolarImage(s, PolarFormat{});
  const std::uint16_t encoder = 6000;  // Oxford's encoder_size is 5600
  img[7 * 61 + 8] = static_cast<std::uint8_t>(encoder & 0xFF);
  img[7 * 61 + 9] = static_cast<std::uint8_t>(encoder >> 8);
  const std::string bad = (dir / "radar" / fileNameForStamp(toMicroseconds(s.stamp_ns))).string();
  writeGrayPng(bad, img, 400, 61);
  const std::string msg = errorOf(paramsFor(dir));
  EXPECT_NE(msg.find("'" + bad + "': row 7 (counting from 0) has encoder value 6000, expected 0 to 5599"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("encoder_size 5600"), std::string::npos) << msg;
  // With the dataset's true encoder_size the same file reads.
  EXPECT_EQ(errorOf(paramsFor(dir, {{"encoder_size", std::int64_t{8192}}})), "no error");
}

namespace {
// A dataset of n scans whose rows are all flagged invalid but `valid_rows` per scan.
void writeMostlyInvalidDataset(const std::filesystem::path& dir, int n, int valid_rows) {
  writeDataset(dir, n, 50);
  for (int k = 0; k < n; ++k) {
    const PolarScan s = syntheticScan(k, 400, 50);
    std::vector<std::uint8_t> img = encodePolarImage(s, PolarFormat{});
    for (int r = valid_rows; r < 400; ++r) img[static_cast<std::size_t>(r) * 61 + 10] = 0;
    writeGrayPng((dir / "radar" / fileNameForStamp(toMicroseconds(s.stamp_ns))).string(), img, 400, 61);
  }
}
}  // namespace

TEST(OxfordSourceBadInput, MostlyInvalidRowsAreAnErrorAboveTheDeclaredFraction) {
  const auto dir = scratchDir();
  writeMostlyInvalidDataset(dir, 12, 1);  // 399 of 400 rows invalid: 99.75 %
  TestContext ctx;
  OxfordPolarSource src;
  src.configure(paramsFor(dir), ctx);
  std::string msg;
  try {
    runAll(src);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("3990 of the 4000 rows of the first 10 scans (99.75 %) are flagged invalid"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("max_invalid_row_fraction 0.50"), std::string::npos) << msg;
  EXPECT_EQ(ctx.counter("scans"), 9.0);  // the check runs after the 10th scan is read, before it is emitted

  // Accepted on request, and then still counted and warned about.
  TestContext ctx2;
  OxfordPolarSource src2;
  src2.configure(paramsFor(dir, {{"max_invalid_row_fraction", 1.0}}), ctx2);
  const Stream r = runAll(src2);
  EXPECT_EQ(r.scans, 12u);
  EXPECT_EQ(ctx2.counter("dropped_invalid_rows"), 12.0 * 399.0);
  EXPECT_TRUE(ctx2.logged(LogLevel::Warn, "4788 of 4800 rows (99.75 %) were flagged invalid")) << ctx2.logs.back();

  // Fewer than 10 scans: checked at the end.
  const auto few = scratchDir();
  writeMostlyInvalidDataset(few, 3, 100);
  EXPECT_NE(errorOf(paramsFor(few)).find("900 of the 1200 rows of the first 3 scans (75.00 %)"), std::string::npos)
      << errorOf(paramsFor(few));
}

TEST(OxfordSourceBadInput, UnsortedAndDuplicateStampsAreSortedAndDroppedAndCounted) {
  const auto dir = scratchDir();
  writeDataset(dir, 4, 20);
  // A duplicate of scan 2's stamp under another spelling, an unrelated PNG, a radar.timestamps
  // in the wrong order with scan 3 flagged invalid and a stamp without a PNG.
  const std::int64_t s2 = toMicroseconds(kStart_ns + 2 * kPeriod_ns), s3 = toMicroseconds(kStart_ns + 3 * kPeriod_ns);
  std::filesystem::copy_file(dir / "radar" / fileNameForStamp(s2), dir / "radar" / ("0" + fileNameForStamp(s2)));
  std::filesystem::copy_file(dir / "radar" / fileNameForStamp(s2), dir / "radar" / "preview.png");
  const std::int64_t s0 = toMicroseconds(kStart_ns), s1 = toMicroseconds(kStart_ns + kPeriod_ns);
  writeTimestampsFile((dir / "radar.timestamps").string(), {{s1, 1}, {s0, 1}, {s3, 0}, {s2, 1}, {s3 + 250000, 1}});
  TestContext ctx;
  OxfordPolarSource src;
  src.configure(paramsFor(dir), ctx);
  const Stream r = runAll(src);  // checks non-decreasing stamps
  EXPECT_EQ(r.scans, 3u);
  EXPECT_EQ(ctx.counter("dropped_duplicate_stamp"), 1.0);
  EXPECT_EQ(ctx.counter("ignored_pngs"), 1.0);
  EXPECT_EQ(ctx.counter("dropped_flagged_invalid"), 1.0);
  EXPECT_EQ(ctx.counter("listed_but_missing"), 1.0);
  bool warned = false;
  for (const auto& l : ctx.logs)
    warned = warned || l.find("radar.timestamps is not in increasing order") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(OxfordSourceBadInput, MalformedGroundTruthIsAnErrorWithFileAndLine) {
  const auto dir = scratchDir();
  writeDataset(dir, 2, 20);
  std::ofstream(dir / "gt" / "radar_odometry.csv", std::ios::app) << "1,2,3\n";
  EXPECT_NE(errorOf(paramsFor(dir)).find("radar_odometry.csv:3: expected 10 comma-separated fields, found 3"),
            std::string::npos)
      << errorOf(paramsFor(dir));
}
