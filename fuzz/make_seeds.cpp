// Writes the seed corpora of the fuzz targets into <out>/<target>/ with the repository's own
// writers (bag writer, cloud encoder, polar PNG writer, trajectory writers): valid inputs of every
// format, so the fuzzer starts inside the decoders rather than at their first check. Run at build
// time (fuzz/CMakeLists.txt); nothing binary is committed.
#include <rslam/io/trajectory_io.hpp>
#include <rslam/oxford/polar_png.hpp>
#include <rslam/bagio/bag_writer.hpp>
#include <rslam/bagio/cloud_codec.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace rslam;

namespace {

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

RadarCloud makeCloud(StampNs stamp, int points) {
  RadarCloud cloud;
  cloud.stamp_ns = stamp;
  cloud.frame_id = "base_link";
  for (int i = 0; i < points; ++i)
    cloud.push_back(Eigen::Vector3f(1.0f + i, 0.5f * i, 0.1f), 0.25f * i - 1.0f, 10.0f + i);
  return cloud;
}

ImuSample makeImu(StampNs stamp) {
  ImuSample s;
  s.stamp_ns = stamp;
  s.gyro_radps = Eigen::Vector3d(0.01, 0.0, 0.1);
  s.accel_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);
  return s;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
}

// The fuzz_cloud_codec input format (see that file): header, fields, data.
void writeCloudSeed(const fs::path& path, const bagio::EncodedCloud& enc, bool ti, bool transform) {
  static const std::vector<std::string> kNames = {"x",     "y",         "z",        "doppler", "power",
                                                  "range", "intensity", "velocity", "rgb",     ""};
  std::vector<std::uint8_t> out;
  put32(out, 1);
  put32(out, enc.width);
  put32(out, enc.point_step);
  put32(out, enc.point_step * enc.width);
  out.push_back(static_cast<std::uint8_t>((ti ? 2 : 0) | (transform ? 4 : 0)));
  out.push_back(static_cast<std::uint8_t>(enc.fields.size()));
  for (const auto& f : enc.fields) {
    std::size_t k = 0;
    while (k + 1 < kNames.size() && kNames[k] != f.name) ++k;
    out.push_back(static_cast<std::uint8_t>(k));
    put32(out, f.offset);
    out.push_back(f.datatype);
    put32(out, f.count);
  }
  out.insert(out.end(), enc.data.begin(), enc.data.end());
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus folder>\n", argv[0]);
    return 2;
  }
  const fs::path root = argv[1];
  for (const char* t : {"fuzz_bag_reader", "fuzz_cloud_codec", "fuzz_polar_png", "fuzz_oxford_text", "fuzz_trajectory"})
    fs::create_directories(root / t);

  // Bags: Mine-and-Forest layout (header stamps, delayed radar), TI layout with triggers; one
  // compressed so the chunk decompression paths are seeded too.
  {
    bagio::BagWriterOptions o;
    o.radar_receive_delay_s = 0.1;
    bagio::BagWriter w((root / "fuzz_bag_reader" / "hugin.bag").string(), o);
    for (int k = 0; k < 3; ++k) {
      w.write(makeCloud(1000000000LL + k * 100000000LL, 3));
      w.write(makeImu(1000000000LL + k * 100000000LL + 5000000));
    }
  }
  {
    bagio::BagWriterOptions o;
    o.radar_topic = "/ti_mmwave/radar_scan_pcl";
    o.imu_topic = "/sensor_platform/imu";
    o.layout = bagio::CloudLayout::tiMmwave();
    o.compression = bagio::BagWriterOptions::Compression::Lz4;
    bagio::BagWriter w((root / "fuzz_bag_reader" / "ti.bag").string(), o);
    for (int k = 0; k < 3; ++k) {
      const StampNs t = 2000000000LL + k * 100000000LL;
      w.writeTrigger("/sensor_platform/radar_right/trigger", t, t);
      w.write(makeImu(t + 1000000));
      w.write(makeCloud(t, 2), t + 30000000);  // the reader stamps it by the trigger
    }
  }

  // Clouds in both layouts, with and without the transform.
  const RadarCloud cloud = makeCloud(5, 4);
  writeCloudSeed(root / "fuzz_cloud_codec" / "hugin.bin",
                 bagio::encodeCloud(cloud, bagio::CloudLayout::huginMineAndForest()), false, false);
  writeCloudSeed(root / "fuzz_cloud_codec" / "ti.bin", bagio::encodeCloud(cloud, bagio::CloudLayout::tiMmwave()), true,
                 true);

  // Polar PNGs: a small scan, and one with an invalid row.
  {
    oxford::PolarFormat format;
    PolarScan scan;
    scan.stamp_ns = 1547131046353776000LL;
    scan.range_resolution_m = format.range_resolution_m;
    scan.bins = 8;
    for (int r = 0; r < 4; ++r) {
      scan.azimuth_rad.push_back(r * M_PI / 2);
      scan.azimuth_stamp_ns.push_back(scan.stamp_ns + r * 1000);
      for (int b = 0; b < scan.bins; ++b) scan.power.push_back(static_cast<float>(r * 16 + b));
    }
    oxford::writePolarPng((root / "fuzz_polar_png" / "scan.png").string(), scan, format, 9);
    std::vector<std::uint8_t> pixels = oxford::encodePolarImage(scan, format);
    pixels[10] = 0;  // first row's valid flag
    oxford::writeGrayPng((root / "fuzz_polar_png" / "invalid_row.png").string(), pixels, scan.rows(), 11 + scan.bins,
                         9);
    // The raw-image half of the target: byte 0 = width - 1, byte 1 = log2(encoder_size) = 13 (8192).
    std::vector<std::uint8_t> raw = {static_cast<std::uint8_t>(11 + scan.bins - 1), 13};
    pixels = oxford::encodePolarImage(scan, format);
    raw.insert(raw.end(), pixels.begin(), pixels.end());
    std::ofstream f(root / "fuzz_polar_png" / "raw.bin", std::ios::binary);
    f.write(reinterpret_cast<const char*>(raw.data()), static_cast<std::streamsize>(raw.size()));

    // Oxford text files, written by the repository's writers.
    oxford::writeTimestampsFile((root / "fuzz_oxford_text" / "radar.timestamps").string(),
                                {{1547131046353776, 1}, {1547131046603772, 1}, {1547131046853768, 0}});
    std::vector<StampedPose> poses;
    for (int k = 0; k < 4; ++k) {
      StampedPose p;
      p.stamp_ns = 1547131046353776000LL + k * 250000000LL;
      p.T_world_base.translate(Eigen::Vector3d(k * 1.0, k * 0.1, 0.0));
      p.T_world_base.rotate(Eigen::AngleAxisd(0.05 * k, Eigen::Vector3d::UnitZ()));
      poses.push_back(p);
    }
    oxford::writeRadarOdometryCsv((root / "fuzz_oxford_text" / "radar_odometry.csv").string(), poses,
                                  oxford::GroundTruthAxes::ForwardRightDown);

    // Trajectories in the three formats.
    io::writeTum((root / "fuzz_trajectory" / "traj.tum").string(), poses);
    io::writeKitti((root / "fuzz_trajectory" / "traj.kitti").string(), poses);
    writeText(root / "fuzz_trajectory" / "gt.csv",
              "sec,nsec,x,y,z,qx,qy,qz,qw\n1547131046,353776000,0,0,0,0,0,0,1\n1547131046,603776000,1.0,0.1,0,0,0,0."
              "025,0.9997\n");
    writeText(root / "fuzz_trajectory" / "stamps.tum", "# comment\n-1.5e3 0 0 0 0 0 0 1\n0.0000000005 1 2 3 0 0 0 1\n");
  }
  std::printf("make_seeds: corpora in %s\n", root.string().c_str());
  return 0;
}
