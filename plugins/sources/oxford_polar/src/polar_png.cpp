#include "rslam/oxford/polar_png.hpp"
#include <rslam/geometry.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rslam::oxford {

namespace fs = std::filesystem;

namespace {

std::int64_t readInt64Le(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return static_cast<std::int64_t>(v);
}
void writeInt64Le(std::uint8_t* p, std::int64_t value) {
  auto v = static_cast<std::uint64_t>(value);
  for (int i = 0; i < 8; ++i, v >>= 8) p[i] = static_cast<std::uint8_t>(v & 0xffu);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(trim(f));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parseInt64(const std::string& text, std::int64_t& out) {
  if (text.empty()) return false;
  const char* b = text.data();
  const char* e = b + text.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

bool parseDouble(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// Oxford axes (x forward, y right, z down) ↔ rslam axes (x forward, y left, z up): conjugation by
// diag(1, −1, −1), its own inverse.
Eigen::Isometry3d flipAxes(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d F = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = F * T.linear() * F;
  out.translation() = F * T.translation();
  return out;
}

std::string listNames(const fs::path& dir, std::size_t max_names) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    names.push_back(e.path().filename().string() + (e.is_directory() ? "/" : ""));
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) return "nothing (the folder is empty)";
  std::ostringstream os;
  for (std::size_t i = 0; i < names.size() && i < max_names; ++i) os << (i ? ", " : "") << names[i];
  if (names.size() > max_names) os << ", ... (" << names.size() << " entries)";
  return os.str();
}

std::vector<std::uint8_t> readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  const std::streamoff size = in.tellg();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  return bytes;
}

const char* depthName(int depth) {
  switch (depth) {
    case CV_8U:
      return "8-bit unsigned";
    case CV_8S:
      return "8-bit signed";
    case CV_16U:
      return "16-bit unsigned";
    case CV_16S:
      return "16-bit signed";
    case CV_32S:
      return "32-bit integer";
    case CV_32F:
      return "32-bit float";
    case CV_64F:
      return "64-bit float";
  }
  return "unknown depth";
}

}  // namespace

void validate(const PolarFormat& f) {
  if (!(f.range_resolution_m > 0.0) || !std::isfinite(f.range_resolution_m))
    throw std::invalid_argument("range_resolution_m must be > 0, found " + std::to_string(f.range_resolution_m));
  if (f.encoder_size < 1 || f.encoder_size > 65536)
    throw std::invalid_argument("encoder_size must be in [1, 65536] (a uint16 angle), found " +
                                std::to_string(f.encoder_size));
}

double azimuthFromEncoder(std::uint16_t encoder, const PolarFormat& f) {
  const double a = kTwoPi * static_cast<double>(encoder) / static_cast<double>(f.encoder_size);
  if (f.counter_clockwise) return a;
  return a == 0.0 ? 0.0 : kTwoPi - a;
}

std::uint16_t encoderFromAzimuth(double azimuth_rad, const PolarFormat& f) {
  double a = f.counter_clockwise ? azimuth_rad : -azimuth_rad;
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  const auto steps = static_cast<long long>(std::llround(a / kTwoPi * f.encoder_size)) % f.encoder_size;
  return static_cast<std::uint16_t>(steps);
}

std::int64_t toMicroseconds(StampNs stamp_ns) {
  // Round half away from zero without going through a double.
  const std::int64_t q = stamp_ns / 1000, r = stamp_ns % 1000;
  if (r >= 500) return q + 1;
  if (r <= -500) return q - 1;
  return q;
}

DecodedScan decodePolarImage(const std::uint8_t* pixels, int rows, int width, StampNs scan_stamp_ns,
                             const PolarFormat& format, const std::string& what) {
  if (width < kRowMetadataBytes + 1)
    throw std::runtime_error("'" + what + "': polar image is " + std::to_string(width) +
                             " bytes wide; expected at least 12 (11 metadata bytes + 1 range bin per row)");
  DecodedScan d;
  d.width = width;
  PolarScan& s = d.scan;
  s.stamp_ns = scan_stamp_ns;
  s.range_resolution_m = format.range_resolution_m;
  s.bins = width - kRowMetadataBytes;
  const auto bins = static_cast<std::size_t>(s.bins);
  s.azimuth_rad.reserve(static_cast<std::size_t>(rows));
  s.azimuth_stamp_ns.reserve(static_cast<std::size_t>(rows));
  s.power.resize(static_cast<std::size_t>(rows) * bins);
  float* out = s.power.data();
  for (int r = 0; r < rows; ++r) {
    const std::uint8_t* row = pixels + static_cast<std::size_t>(r) * static_cast<std::size_t>(width);
    if (row[10] != kValidRow) {
      ++d.invalid_rows;
      continue;
    }
    const auto encoder = static_cast<std::uint16_t>(row[8] | (row[9] << 8));
    // An encoder at or past a full turn is not an angle of this radar: either encoder_size does
    // not match the dataset or the row is damaged; wrapping it would place the row silently wrong.
    if (encoder >= format.encoder_size)
      throw std::runtime_error("'" + what + "': row " + std::to_string(r) + " (counting from 0) has encoder value " +
                               std::to_string(encoder) + ", expected 0 to " + std::to_string(format.encoder_size - 1) +
                               " (encoder_size " + std::to_string(format.encoder_size) +
                               " ticks per revolution); set encoder_size to the dataset's, or the file is damaged");
    s.azimuth_stamp_ns.push_back(fromMicroseconds(readInt64Le(row)));
    s.azimuth_rad.push_back(azimuthFromEncoder(encoder, format));
    std::copy(row + kRowMetadataBytes, row + kRowMetadataBytes + bins, out);  // uint8 → float
    out += bins;
  }
  s.power.resize(s.azimuth_rad.size() * bins);
  return d;
}

std::vector<std::uint8_t> encodePolarImage(const PolarScan& scan, const PolarFormat& format) {
  const int rows = scan.rows();
  if (scan.bins < 1) throw std::invalid_argument("polar scan has " + std::to_string(scan.bins) + " range bins");
  const auto bins = static_cast<std::size_t>(scan.bins);
  if (scan.power.size() != static_cast<std::size_t>(rows) * bins)
    throw std::invalid_argument("polar scan power has " + std::to_string(scan.power.size()) + " values, expected " +
                                std::to_string(rows) + " rows x " + std::to_string(scan.bins) + " bins");
  if (!scan.azimuth_stamp_ns.empty() && static_cast<int>(scan.azimuth_stamp_ns.size()) != rows)
    throw std::invalid_argument("polar scan has " + std::to_string(scan.azimuth_stamp_ns.size()) +
                                " azimuth stamps for " + std::to_string(rows) + " rows");
  const std::size_t width = bins + kRowMetadataBytes;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(rows) * width);
  for (int r = 0; r < rows; ++r) {
    std::uint8_t* row = img.data() + static_cast<std::size_t>(r) * width;
    const StampNs t =
        scan.azimuth_stamp_ns.empty() ? scan.stamp_ns : scan.azimuth_stamp_ns[static_cast<std::size_t>(r)];
    writeInt64Le(row, toMicroseconds(t));
    const std::uint16_t enc = encoderFromAzimuth(scan.azimuth_rad[static_cast<std::size_t>(r)], format);
    row[8] = static_cast<std::uint8_t>(enc & 0xffu);
    row[9] = static_cast<std::uint8_t>(enc >> 8);
    row[10] = kValidRow;
    const float* p = scan.power.data() + static_cast<std::size_t>(r) * bins;
    std::uint8_t* q = row + kRowMetadataBytes;
    for (std::size_t b = 0; b < bins; ++b) q[b] = quantizePower(p[b]);
  }
  return img;
}

DecodedScan readPolarPng(const std::string& path, const PolarFormat& format, int expected_width,
                         std::optional<StampNs> scan_stamp_ns) {
  std::optional<StampNs> stamp = scan_stamp_ns;
  if (const auto us = stampFromFileName(fs::path(path).filename().string())) stamp = fromMicroseconds(*us);
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin()))
    throw std::runtime_error("'" + path + "' is not a PNG file (" + std::to_string(bytes.size()) +
                             " bytes, no PNG signature)");
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<std::uint8_t*>(bytes.data())),
                       cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("'" + path + "': PNG decoding failed: " + e.what());
  }
  if (img.empty()) throw std::runtime_error("'" + path + "': PNG decoding failed (truncated or damaged file?)");
  if (img.depth() != CV_8U || img.channels() != 1)
    throw std::runtime_error("'" + path + "': expected an 8-bit grayscale PNG (Oxford polar layout), found " +
                             std::to_string(img.channels()) + " channel(s) of " + depthName(img.depth()));
  if (expected_width > 0 && img.cols != expected_width)
    throw std::runtime_error("'" + path + "': polar image is " + std::to_string(img.cols) + " bytes wide, expected " +
                             std::to_string(expected_width) + " like the first scan (" +
                             std::to_string(expected_width - kRowMetadataBytes) + " range bins); rows " +
                             std::to_string(img.rows));
  if (!img.isContinuous()) img = img.clone();
  return decodePolarImage(img.ptr<std::uint8_t>(0), img.rows, img.cols, stamp.value_or(0), format, path);
}

void writePolarPng(const std::string& path, const PolarScan& scan, const PolarFormat& format, int png_compression) {
  writeGrayPng(path, encodePolarImage(scan, format), scan.rows(), scan.bins + kRowMetadataBytes, png_compression);
}

void writeGrayPng(const std::string& path, const std::vector<std::uint8_t>& pixels, int rows, int width,
                  int png_compression) {
  if (rows < 1 || width < 1 || pixels.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(width))
    throw std::invalid_argument("cannot write '" + path + "': " + std::to_string(pixels.size()) + " bytes for a " +
                                std::to_string(rows) + " x " + std::to_string(width) + " image");
  const cv::Mat img(rows, width, CV_8UC1, const_cast<std::uint8_t*>(pixels.data()));
  std::vector<std::uint8_t> png;
  try {
    if (!cv::imencode(".png", img, png, {cv::IMWRITE_PNG_COMPRESSION, std::clamp(png_compression, 0, 9)}))
      throw std::runtime_error("OpenCV could not encode the image");
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot encode '" + path + "' as PNG: " + e.what());
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

std::optional<std::int64_t> stampFromFileName(const std::string& file_name) {
  const auto dot = file_name.rfind('.');
  if (dot == std::string::npos || dot == 0) return std::nullopt;
  std::string ext = file_name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != "png") return std::nullopt;
  const std::string stem = file_name.substr(0, dot);
  if (!std::all_of(stem.begin(), stem.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) return std::nullopt;
  std::int64_t v = 0;
  if (!parseInt64(stem, v)) return std::nullopt;
  return v;
}

std::string fileNameForStamp(std::int64_t stamp_us) { return std::to_string(stamp_us) + ".png"; }

std::vector<TimestampEntry> readTimestampsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::vector<TimestampEntry> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ss(line);
    std::vector<std::string> fields;
    for (std::string f; ss >> f;) fields.push_back(f);
    if (fields.empty()) continue;
    TimestampEntry e;
    std::int64_t flag = 1;
    if (fields.size() > 2 || !parseInt64(fields[0], e.stamp_us) || (fields.size() == 2 && !parseInt64(fields[1], flag)))
      throw std::runtime_error(path + ":" + std::to_string(n) +
                               ": expected 'timestamp_us flag' (two integers), found '" + trim(line) + "'");
    e.flag = static_cast<int>(flag);
    out.push_back(e);
  }
  return out;
}

void writeTimestampsFile(const std::string& path, const std::vector<TimestampEntry>& entries) {
  std::ofstream out(path, std::ios::trunc);
  for (const auto& e : entries) out << e.stamp_us << ' ' << e.flag << '\n';
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

FolderListing listDataset(const std::string& folder) {
  if (folder.empty()) throw std::runtime_error("the dataset folder is empty (set it to the folder that holds radar/)");
  const fs::path root(folder);
  std::error_code ec;
  if (!fs::exists(root, ec)) {
    const fs::path parent = root.parent_path();
    throw std::runtime_error("dataset folder '" + folder + "' does not exist" +
                             (!parent.empty() && fs::is_directory(parent, ec)
                                  ? "; '" + parent.string() + "' holds: " + listNames(parent, 12)
                                  : std::string()));
  }
  if (!fs::is_directory(root, ec))
    throw std::runtime_error("dataset folder '" + folder +
                             "' is a file, not a folder (expected the folder holding radar/)");
  const fs::path radar = root / "radar";
  if (!fs::is_directory(radar, ec)) {
    std::string hint;
    if (root.filename() == "radar") hint = " It is itself called radar: set the folder to its parent.";
    throw std::runtime_error("dataset folder '" + folder +
                             "' has no radar/ folder (an Oxford dataset folder holds radar/<timestamp_us>.png and "
                             "radar.timestamps); it holds: " +
                             listNames(root, 12) + "." + hint);
  }

  FolderListing l;
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(radar, ec)) {
    ++entries;
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const auto stamp = stampFromFileName(name);
    if (!stamp) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (ext == ".png") ++l.ignored_pngs;
      continue;
    }
    l.scans.push_back({*stamp, e.path().string()});
  }
  if (ec) throw std::runtime_error("cannot list '" + radar.string() + "': " + ec.message());
  if (l.scans.empty())
    throw std::runtime_error("'" + radar.string() + "' holds no polar scan named <timestamp_us>.png; found " +
                             (entries == 0 ? std::string("nothing (the folder is empty)") : listNames(radar, 12)));
  std::sort(l.scans.begin(), l.scans.end(), [](const ScanFile& a, const ScanFile& b) {
    return a.stamp_us != b.stamp_us ? a.stamp_us < b.stamp_us : a.path < b.path;
  });
  std::vector<ScanFile> unique;
  unique.reserve(l.scans.size());
  for (auto& s : l.scans) {
    if (!unique.empty() && unique.back().stamp_us == s.stamp_us) {
      ++l.duplicate_stamps;
      continue;
    }
    unique.push_back(std::move(s));
  }
  l.scans = std::move(unique);

  const fs::path ts = root / "radar.timestamps";
  if (fs::is_regular_file(ts, ec)) {
    l.timestamps_file = true;
    const auto entries_ts = readTimestampsFile(ts.string());
    std::map<std::int64_t, int> flags;
    for (std::size_t i = 0; i < entries_ts.size(); ++i) {
      if (i && entries_ts[i].stamp_us <= entries_ts[i - 1].stamp_us) l.timestamps_file_sorted = false;
      flags.emplace(entries_ts[i].stamp_us, entries_ts[i].flag);
    }
    std::vector<ScanFile> kept;
    kept.reserve(l.scans.size());
    std::size_t matched = 0;
    for (auto& s : l.scans) {
      const auto it = flags.find(s.stamp_us);
      if (it != flags.end()) ++matched;
      if (it != flags.end() && it->second == 0) {
        ++l.flagged_invalid;
        continue;
      }
      kept.push_back(std::move(s));
    }
    l.listed_but_missing = flags.size() - matched;
    l.scans = std::move(kept);
  }
  return l;
}

GroundTruthAxes parseGroundTruthAxes(const std::string& text) {
  if (text == "x_forward_y_right_z_down") return GroundTruthAxes::ForwardRightDown;
  if (text == "x_forward_y_left_z_up") return GroundTruthAxes::ForwardLeftUp;
  throw std::invalid_argument("ground-truth axes '" + text +
                              "': expected x_forward_y_right_z_down (Oxford) or x_forward_y_left_z_up");
}

Eigen::Isometry3d isometryFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

std::vector<double> xyzRpyFromIsometry(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Vector3d t = T.translation();
  return {t.x(), t.y(), t.z(), roll, pitch, yaw};
}

std::vector<StampedPose> readRadarOdometryCsv(const std::string& path, GroundTruthAxes axes, OdometryCsvStats* stats) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open ground truth '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": the file is empty (expected a header line)");
  const std::vector<std::string> header = splitCommas(line);
  auto column = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  int src = column("source_radar_timestamp"), dst = column("destination_radar_timestamp");
  if (src < 0 || dst < 0) {
    src = column("source_timestamp");
    dst = column("destination_timestamp");
  }
  const int cx = column("x"), cy = column("y"), cz = column("z"), cr = column("roll"), cp = column("pitch"),
            cw = column("yaw");
  if (src < 0 || dst < 0 || cx < 0 || cy < 0 || cz < 0 || cr < 0 || cp < 0 || cw < 0)
    throw std::runtime_error(path +
                             ":1: expected a radar_odometry.csv header with source_radar_timestamp, "
                             "destination_radar_timestamp (or source_timestamp, destination_timestamp), x, y, z, roll, "
                             "pitch, yaw; found '" +
                             trim(line) + "'");
  const int needed = std::max({src, dst, cx, cy, cz, cr, cp, cw}) + 1;

  struct Row {
    std::int64_t src_us, dst_us;
    Eigen::Isometry3d T;
    int line;
  };
  std::vector<Row> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (trim(line).empty()) continue;
    const std::vector<std::string> f = splitCommas(line);
    if (static_cast<int>(f.size()) < needed)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected " + std::to_string(header.size()) +
                               " comma-separated fields, found " + std::to_string(f.size()));
    Row r{};
    r.line = n;
    double v[6];
    const int cols[6] = {cx, cy, cz, cr, cp, cw};
    if (!parseInt64(f[static_cast<std::size_t>(src)], r.src_us) ||
        !parseInt64(f[static_cast<std::size_t>(dst)], r.dst_us))
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected integer µs timestamps, found '" +
                               f[static_cast<std::size_t>(src)] + "', '" + f[static_cast<std::size_t>(dst)] + "'");
    for (int k = 0; k < 6; ++k)
      if (!parseDouble(f[static_cast<std::size_t>(cols[k])], v[k]))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": expected a finite number for '" +
                                 header[static_cast<std::size_t>(cols[k])] + "', found '" +
                                 f[static_cast<std::size_t>(cols[k])] + "'");
    if (r.src_us <= r.dst_us)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": the source stamp " + std::to_string(r.src_us) +
                               " is not after the destination stamp " + std::to_string(r.dst_us) +
                               " (a row is the later scan's pose in the earlier scan's frame)");
    r.T = isometryFromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
    if (axes == GroundTruthAxes::ForwardRightDown) r.T = flipAxes(r.T);
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.src_us < b.src_us; });

  OdometryCsvStats s;
  std::vector<StampedPose> poses;
  for (const Row& r : rows) {
    ++s.rows;
    if (!poses.empty() && fromMicroseconds(r.src_us) <= poses.back().stamp_ns) {
      ++s.duplicate_rows;
      continue;
    }
    if (poses.empty()) {
      poses.push_back({fromMicroseconds(r.dst_us), Eigen::Isometry3d::Identity()});
    } else if (fromMicroseconds(r.dst_us) != poses.back().stamp_ns) {
      ++s.gaps;
    }
    poses.push_back({fromMicroseconds(r.src_us), poses.back().T_world_base * r.T});
  }
  if (stats) *stats = s;
  return poses;
}

void writeRadarOdometryCsv(const std::string& path, const std::vector<StampedPose>& absolute, GroundTruthAxes axes) {
  std::vector<StampedPose> poses = absolute;
  std::stable_sort(poses.begin(), poses.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.stamp_ns < b.stamp_ns; });
  std::ofstream out(path, std::ios::trunc);
  out << "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,"
         "destination_radar_timestamp\n"
      << std::setprecision(17);
  for (std::size_t k = 1; k < poses.size(); ++k) {
    Eigen::Isometry3d rel = poses[k - 1].T_world_base.inverse() * poses[k].T_world_base;
    if (axes == GroundTruthAxes::ForwardRightDown) rel = flipAxes(rel);
    const std::vector<double> v = xyzRpyFromIsometry(rel);
    const std::int64_t s = toMicroseconds(poses[k].stamp_ns), d = toMicroseconds(poses[k - 1].stamp_ns);
    out << s << ',' << d;
    for (double x : v) out << ',' << x;
    out << ',' << s << ',' << d << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

void writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ofstream out(path, std::ios::trunc);
  out << "# timestamp tx ty tz qx qy qz qw\n" << std::setprecision(17);
  for (const auto& p : poses) {
    Eigen::Quaterniond q(p.T_world_base.linear());
    q.normalize();
    if (q.w() < 0) q.coeffs() *= -1.0;
    const Eigen::Vector3d t = p.T_world_base.translation();
    const StampNs a = p.stamp_ns < 0 ? -p.stamp_ns : p.stamp_ns;
    char stamp[40];
    std::snprintf(stamp, sizeof stamp, "%s%lld.%09lld", p.stamp_ns < 0 ? "-" : "",
                  static_cast<long long>(a / 1000000000), static_cast<long long>(a % 1000000000));
    out << stamp << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' '
        << q.w() << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

std::optional<Eigen::Isometry3d> interpolatePose(const std::vector<StampedPose>& sorted, StampNs t) {
  if (sorted.empty() || t < sorted.front().stamp_ns || t > sorted.back().stamp_ns) return std::nullopt;
  const auto hi =
      std::lower_bound(sorted.begin(), sorted.end(), t, [](const StampedPose& p, StampNs s) { return p.stamp_ns < s; });
  if (hi->stamp_ns == t) return hi->T_world_base;
  const auto lo = hi - 1;
  const double f = static_cast<double>(t - lo->stamp_ns) / static_cast<double>(hi->stamp_ns - lo->stamp_ns);
  const Eigen::Quaterniond q0(lo->T_world_base.linear()), q1(hi->T_world_base.linear());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q0.slerp(f, q1).normalized().toRotationMatrix();
  T.translation() = (1.0 - f) * lo->T_world_base.translation() + f * hi->T_world_base.translation();
  return T;
}

FolderWriter::FolderWriter(std::string folder, PolarFormat format, int png_compression)
    : folder_(std::move(folder)), format_(format), png_compression_(png_compression) {
  validate(format_);
  if (folder_.empty()) throw std::runtime_error("the output folder is empty");
  std::error_code ec;
  fs::create_directories(fs::path(folder_) / "radar", ec);
  const fs::path radar = fs::path(folder_) / "radar";
  if (ec || !fs::is_directory(radar))
    throw std::runtime_error("cannot create '" + radar.string() + "': " + ec.message());
  // Scans of an earlier sequence written here would be read as part of this one.
  for (const auto& e : fs::directory_iterator(radar, ec))
    if (e.is_regular_file() && stampFromFileName(e.path().filename().string())) {
      fs::remove(e.path(), ec);
      ++removed_stale_;
    }
}

bool FolderWriter::write(const PolarScan& scan) {
  const std::int64_t us = toMicroseconds(scan.stamp_ns);
  if (!stamps_us_.empty() && us <= stamps_us_.back()) return false;
  writePolarPng((fs::path(folder_) / "radar" / fileNameForStamp(us)).string(), scan, format_, png_compression_);
  stamps_us_.push_back(us);
  return true;
}

FolderWriter::Summary FolderWriter::finish(std::vector<StampedPose> ground_truth, GroundTruthAxes axes) {
  Summary s;
  s.scans = stamps_us_.size();
  std::vector<TimestampEntry> entries;
  entries.reserve(stamps_us_.size());
  for (const auto us : stamps_us_) entries.push_back({us, 1});
  writeTimestampsFile((fs::path(folder_) / "radar.timestamps").string(), entries);
  if (ground_truth.empty()) {
    s.scans_without_ground_truth = s.scans;
    return s;
  }
  std::stable_sort(ground_truth.begin(), ground_truth.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.stamp_ns < b.stamp_ns; });
  std::vector<StampedPose> at_scans;
  for (const auto us : stamps_us_) {
    const StampNs t = fromMicroseconds(us);
    if (const auto T = interpolatePose(ground_truth, t))
      at_scans.push_back({t, *T});
    else
      ++s.scans_without_ground_truth;
  }
  s.ground_truth_poses = at_scans.size();
  const fs::path gt = fs::path(folder_) / "gt";
  std::error_code ec;
  fs::create_directories(gt, ec);
  if (ec) throw std::runtime_error("cannot create '" + gt.string() + "': " + ec.message());
  writeRadarOdometryCsv((gt / "radar_odometry.csv").string(), at_scans, axes);
  writeTum((gt / "ground_truth.tum").string(), at_scans);
  return s;
}

}  // namespace rslam::oxford
