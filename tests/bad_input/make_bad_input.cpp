// make_bad_input <kind> <path>: writes one bad input of the catalogue (cases.yaml, `tool:` make
// steps) that byte recipes cannot produce — bad data inside a valid container — through the
// repository's own writers, so the container is exactly what the readers accept and only the
// data inside is wrong.
//
// Bags mimic the shared TI recording's layout (topics /ti_mmwave/radar_scan_pcl,
// /sensor_platform/imu, trigger /sensor_platform/radar_right/trigger, fields x y z intensity
// velocity), so configs/real/ti_mmwave_doppler_imu.yaml reads them with only `path` changed.
// The scene: 3 s, a scan every 0.1 s of 24 static points seen while moving forward at 1 m/s
// (Doppler = −v·direction: the SDK convention, positive moving away), IMU at 100 Hz at rest
// (identity AHRS orientation). Oxford folders hold a few 400-row, 50-bin polar scans.
//
// Exit codes: 0 written, 2 usage or unknown kind, 77 the kind needs a reader/writer library this
// build lacks (the catalogue then skips the case).
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#if RSLAM_BAD_INPUT_HAVE_ROSBAG
#include "rslam/bagio/bag_writer.hpp"
#endif
#if RSLAM_BAD_INPUT_HAVE_OXFORD
#include "rslam/oxford/polar_png.hpp"
#endif

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr int kUnsupported = 77;
// A plausible epoch stamp (2021-09-21, the TI recording's day): stamps near 0 would hide
// sign and overflow mistakes.
constexpr std::int64_t kT0_ns = 1'632'233'878'000'000'000LL;
constexpr std::int64_t kScanPeriod_ns = 100'000'000LL;
constexpr std::int64_t kImuPeriod_ns = 10'000'000LL;
constexpr int kScans = 30;

struct Kind {
  const char* needs;  // "rosbag" or "oxford"
  const char* what;
  std::function<void(const std::string&)> write;
};

#if RSLAM_BAD_INPUT_HAVE_ROSBAG
using namespace rslam;
using namespace rslam::bagio;

const std::string kRadarTopic = "/ti_mmwave/radar_scan_pcl";
const std::string kImuTopic = "/sensor_platform/imu";
const std::string kTriggerTopic = "/sensor_platform/radar_right/trigger";

BagWriterOptions tiLayout() {
  BagWriterOptions o;
  o.radar_topic = kRadarTopic;
  o.radar_frame = "ti_mmwave";
  o.layout = CloudLayout::tiMmwave();
  o.imu_topic = kImuTopic;
  o.imu_frame = "imu_link";
  return o;
}

// Scan k of the scene: 24 static points within the TI config's field of view (|azimuth| < 50°,
// |elevation| < 10°, 5–20 m), each with the Doppler of a forward motion at 1 m/s.
RadarCloud sceneScan(int k) {
  RadarCloud c;
  c.stamp_ns = kT0_ns + k * kScanPeriod_ns;
  c.frame_id = "ti_mmwave";
  const Eigen::Vector3d v(1.0, 0.0, 0.0);
  for (int i = 0; i < 24; ++i) {
    const double az = (-50.0 + 100.0 * i / 23.0) * M_PI / 180.0;
    const double el = (i % 3 - 1) * 8.0 * M_PI / 180.0;
    const double r = 5.0 + (i * 7 % 16);
    const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    c.push_back((r * dir).cast<float>(), static_cast<float>(-v.dot(dir)), static_cast<float>(10.0 + i));
  }
  return c;
}

ImuSample restingImu(std::int64_t stamp_ns) {
  ImuSample s;
  s.stamp_ns = stamp_ns;
  s.accel_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);
  s.orientation = Eigen::Quaterniond::Identity();
  return s;
}

// What a kind changes in the scene. Scans are received 20 ms after their trigger; `scan` may
// edit the cloud or write something else instead (returning false skips the normal write).
struct Scene {
  std::function<bool(BagWriter&, int k, RadarCloud&)> scan = [](BagWriter&, int, RadarCloud&) { return true; };
  std::function<bool(int k, ImuSample&)> imu = [](int, ImuSample&) { return true; };  // false: not written
  std::function<std::int64_t(int k, std::int64_t stamp)> trigger_stamp = [](int, std::int64_t t) { return t; };
};

void writeScene(const std::string& path, const Scene& scene) {
  BagWriter w(path, tiLayout());
  const int imu_per_scan = static_cast<int>(kScanPeriod_ns / kImuPeriod_ns);
  for (int k = 0; k < kScans; ++k) {
    const std::int64_t t = kT0_ns + k * kScanPeriod_ns;
    for (int j = 0; j < imu_per_scan; ++j) {
      const int n = k * imu_per_scan + j;
      ImuSample s = restingImu(t + j * kImuPeriod_ns);
      if (scene.imu(n, s)) w.write(s);
    }
    w.writeTrigger(kTriggerTopic, scene.trigger_stamp(k, t), t);
    RadarCloud c = sceneScan(k);
    if (scene.scan(w, k, c)) w.write(c, t + 20'000'000LL);
  }
}

// A raw PointCloud2 in place of scan k, received like the normal one.
void writeRawScan(BagWriter& w, int k, std::vector<FieldDesc> fields, std::uint32_t height, std::uint32_t width,
                  std::uint32_t point_step) {
  std::vector<std::uint8_t> data(static_cast<std::size_t>(point_step) * width * std::max<std::uint32_t>(height, 1), 0);
  CloudView v;
  v.stamp_ns = kT0_ns + k * kScanPeriod_ns;
  v.frame_id = "ti_mmwave";
  v.fields = std::move(fields);
  v.height = height;
  v.width = width;
  v.point_step = point_step;
  v.row_step = point_step * width;
  v.data = data.data();
  v.data_size = data.size();
  w.writeRaw(v, v.stamp_ns + 20'000'000LL);
}

void overlappingFields(const std::string& path) {
  // From scan 2 on, z is declared float64 at offset 8: it covers intensity@12, so z would be
  // read from half of each.
  Scene s;
  s.scan = [](BagWriter& w, int k, RadarCloud&) {
    if (k < 2) return true;
    writeRawScan(w, k,
                 {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 8, 1}, {"intensity", 12, 7, 1}, {"velocity", 16, 7, 1}}, 1,
                 5, 20);
    return false;
  };
  writeScene(path, s);
}

void heightZero(const std::string& path) {
  // From scan 2 on: height 0 yet width 4 and 80 bytes — not an empty scan, a broken message.
  Scene s;
  s.scan = [](BagWriter& w, int k, RadarCloud&) {
    if (k < 2) return true;
    writeRawScan(w, k,
                 {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1}, {"velocity", 16, 7, 1}}, 0,
                 4, 20);
    return false;
  };
  writeScene(path, s);
}

void nanImu(const std::string& path) {
  // An IMU whose every value is NaN: gyro, accelerometer and AHRS orientation.
  Scene s;
  s.imu = [](int, ImuSample& m) {
    m.gyro_radps.setConstant(kNan);
    m.accel_mps2.setConstant(kNan);
    m.orientation = Eigen::Quaterniond(kNan, kNan, kNan, kNan);
    return true;
  };
  writeScene(path, s);
}

void nanOrientation(const std::string& path) {
  // Gyro and accelerometer fine, the AHRS orientation NaN in every sample.
  Scene s;
  s.imu = [](int, ImuSample& m) {
    m.orientation = Eigen::Quaterniond(kNan, kNan, kNan, kNan);
    return true;
  };
  writeScene(path, s);
}

void triggersOutOfOrder(const std::string& path) {
  // Triggers 3 and 6 carry stamps 150 ms before their receive time, earlier than the trigger
  // before them (a sensor clock jump).
  Scene s;
  s.trigger_stamp = [](int k, std::int64_t t) { return (k == 3 || k == 6) ? t - 150'000'000LL : t; };
  writeScene(path, s);
}

void nanPointsAndEmptyScans(const std::string& path) {
  // Every scan from 5 on has 4 points with a NaN (x, z, velocity or intensity); scan 10 is empty
  // (width 0, no data: a real empty scan); scan 15 has only NaN points.
  Scene s;
  s.scan = [](BagWriter&, int k, RadarCloud& c) {
    if (k == 10) {
      RadarCloud empty;
      empty.stamp_ns = c.stamp_ns;
      empty.frame_id = c.frame_id;
      c = empty;
      return true;
    }
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (k == 15) {
      for (std::size_t i = 0; i < c.size(); ++i) c.xyz_m[i].x() = nan;
      return true;
    }
    if (k >= 5) {
      c.xyz_m[0].x() = nan;
      c.xyz_m[5].z() = nan;
      c.doppler_mps[10] = nan;
      c.power_db[15] = nan;
    }
    return true;
  };
  writeScene(path, s);
}

void imuGap(const std::string& path) {
  // No IMU message from 1.0 s to 2.5 s (150 samples of 300 missing), radar throughout.
  Scene s;
  s.imu = [](int n, ImuSample&) { return n < 100 || n >= 250; };
  writeScene(path, s);
}

void radarOutOfOrder(const std::string& path) {
  // Header stamps (stamp_source: header): scan 8 stamped 0.25 s early (before scan 7, within the
  // 0.5 s reorder window), scan 14 stamped 1.2 s early (beyond it), scan 20 stamped as scan 19.
  Scene s;
  s.scan = [](BagWriter&, int k, RadarCloud& c) {
    if (k == 8) c.stamp_ns -= 250'000'000LL;
    if (k == 14) c.stamp_ns -= 1'200'000'000LL;
    if (k == 20) c.stamp_ns -= kScanPeriod_ns;
    return true;
  };
  writeScene(path, s);
}
#endif  // RSLAM_BAD_INPUT_HAVE_ROSBAG

#if RSLAM_BAD_INPUT_HAVE_OXFORD
namespace ox = rslam::oxford;

constexpr std::int64_t kOxfordT0_ns = 1'547'131'046'353'776'000LL;  // an Oxford µs epoch stamp
constexpr std::int64_t kOxfordPeriod_ns = 250'000'000LL;            // 4 Hz
constexpr int kRows = 400, kBins = 50, kWidth = ox::kRowMetadataBytes + kBins;

// Scan k: 400 rows on the encoder grid, power a ring of returns at bins 20–25.
rslam::PolarScan polarScan(int k, const ox::PolarFormat& f) {
  rslam::PolarScan s;
  s.stamp_ns = kOxfordT0_ns + k * kOxfordPeriod_ns;
  s.range_resolution_m = f.range_resolution_m;
  s.bins = kBins;
  for (int r = 0; r < kRows; ++r) {
    s.azimuth_rad.push_back(ox::azimuthFromEncoder(static_cast<std::uint16_t>(r * f.encoder_size / kRows), f));
    s.azimuth_stamp_ns.push_back(s.stamp_ns + kOxfordPeriod_ns * r / kRows);
    for (int b = 0; b < kBins; ++b) s.power.push_back(b >= 20 && b < 26 ? 200.0f : 5.0f);
  }
  return s;
}

// Writes n scans as a dataset folder, then rewrites each scan's image after `edit`.
void oxfordFolder(const std::string& folder, int n,
                  const std::function<void(int k, std::vector<std::uint8_t>&)>& edit) {
  const ox::PolarFormat f;
  ox::FolderWriter w(folder, f);
  for (int k = 0; k < n; ++k) w.write(polarScan(k, f));
  w.finish({});
  for (int k = 0; k < n; ++k) {
    const rslam::PolarScan s = polarScan(k, f);
    std::vector<std::uint8_t> img = ox::encodePolarImage(s, f);
    edit(k, img);
    ox::writeGrayPng(folder + "/radar/" + ox::fileNameForStamp(ox::toMicroseconds(s.stamp_ns)), img, kRows, kWidth);
  }
}

void oxfordEncoderOverflow(const std::string& folder) {
  // Scan 1, row 7: encoder value 6000 of a 5600-tick turn (more than a full revolution).
  oxfordFolder(folder, 3, [](int k, std::vector<std::uint8_t>& img) {
    if (k != 1) return;
    const std::uint16_t encoder = 6000;
    img[7 * kWidth + 8] = static_cast<std::uint8_t>(encoder & 0xFF);
    img[7 * kWidth + 9] = static_cast<std::uint8_t>(encoder >> 8);
  });
}

void oxfordMostlyInvalid(const std::string& folder) {
  // 12 scans of which every row but the first is flagged invalid (valid byte 0, not 255): 99.75 %.
  oxfordFolder(folder, 12, [](int, std::vector<std::uint8_t>& img) {
    for (int r = 1; r < kRows; ++r) img[static_cast<std::size_t>(r) * kWidth + 10] = 0;
  });
}
#endif  // RSLAM_BAD_INPUT_HAVE_OXFORD

std::map<std::string, Kind> kinds() {
  std::map<std::string, Kind> k;
  auto add = [&](const char* name, const char* needs, const char* what, std::function<void(const std::string&)> f) {
    k[name] = Kind{needs, what, std::move(f)};
  };
#if RSLAM_BAD_INPUT_HAVE_ROSBAG
  add("scene", "rosbag", "bag: the scene without a fault (the other kinds' control)",
      [](const std::string& path) { writeScene(path, Scene{}); });
  add("overlapping_fields", "rosbag", "bag: PointCloud2 z float64@8 overlapping intensity@12", overlappingFields);
  add("height_zero", "rosbag", "bag: PointCloud2 height 0, width 4, 80 bytes", heightZero);
  add("nan_imu", "rosbag", "bag: every IMU value NaN", nanImu);
  add("nan_orientation", "rosbag", "bag: every AHRS orientation NaN, gyro and accel fine", nanOrientation);
  add("triggers_out_of_order", "rosbag", "bag: trigger stamps 3 and 6 earlier than the one before", triggersOutOfOrder);
  add("nan_points_empty_scan", "rosbag", "bag: NaN points, an empty scan, an all-NaN scan", nanPointsAndEmptyScans);
  add("imu_gap", "rosbag", "bag: no IMU from 1.0 s to 2.5 s", imuGap);
  add("radar_out_of_order", "rosbag", "bag: radar header stamps late, too late, duplicate", radarOutOfOrder);
#else
  for (const char* name : {"scene", "overlapping_fields", "height_zero", "nan_imu", "nan_orientation",
                           "triggers_out_of_order", "nan_points_empty_scan", "imu_gap", "radar_out_of_order"})
    add(name, "rosbag", "", nullptr);
#endif
#if RSLAM_BAD_INPUT_HAVE_OXFORD
  add("oxford_encoder_overflow", "oxford", "folder: scan 1 row 7 encoder 6000 > 5599", oxfordEncoderOverflow);
  add("oxford_mostly_invalid", "oxford", "folder: 12 scans, 399 of 400 rows flagged invalid", oxfordMostlyInvalid);
#else
  for (const char* name : {"oxford_encoder_overflow", "oxford_mostly_invalid"}) add(name, "oxford", "", nullptr);
#endif
  return k;
}

}  // namespace

int main(int argc, char** argv) {
  const auto all = kinds();
  if (argc != 3 || all.count(argv[1]) == 0) {
    std::cerr << "usage: make_bad_input <kind> <path>\nkinds:\n";
    for (const auto& [name, k] : all) std::cerr << "  " << name << "  " << k.what << "\n";
    return 2;
  }
  const Kind& k = all.at(argv[1]);
  if (!k.write) {
    std::cerr << "make_bad_input: '" << argv[1] << "' needs the " << k.needs << " library, not in this build\n";
    return kUnsupported;
  }
  try {
    k.write(argv[2]);
  } catch (const std::exception& e) {
    std::cerr << "make_bad_input " << argv[1] << " " << argv[2] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
