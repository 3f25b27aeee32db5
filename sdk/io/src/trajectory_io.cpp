#include "rslam/io/trajectory_io.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace rslam::io {
namespace {

constexpr StampNs kNsPerSecond = 1'000'000'000;

// Prefix for every message about one line of one file, so an editor can jump to it.
std::string where(const std::string& source, std::size_t line) { return source + ":" + std::to_string(line) + ": "; }

std::string quoted(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;  // a binary file must not flood the message
  std::string out = "\"";
  out.append(s.substr(0, kMaxShown));
  if (s.size() > kMaxShown) out += "...";
  return out + "\"";
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// The data part of a line: without a trailing CR (files written on Windows) or a `#` comment.
std::string_view dataPart(const std::string& line) {
  std::string_view s = line;
  const auto hash = s.find('#');
  if (hash != std::string_view::npos) s = s.substr(0, hash);
  return trim(s);
}

// A UTF-8 byte-order mark some editors put before the first line is not part of the data.
void stripByteOrderMark(std::string& line, std::size_t line_number) {
  if (line_number == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
}

std::vector<std::string_view> splitWhitespace(std::string_view s) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) tokens.push_back(s.substr(start, i - start));
  }
  return tokens;
}

std::vector<std::string_view> splitCommas(std::string_view s) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = s.find(',', start);
    fields.push_back(trim(s.substr(start, comma == std::string_view::npos ? s.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Locale-independent (std::from_chars), whole token only; NaN/inf are reported as such.
double parseNumber(std::string_view token, const std::string& at, const char* column_name) {
  std::string_view body = token;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (ec == std::errc::result_out_of_range)
    throw std::runtime_error(at + "expected a finite number in column '" + column_name + "', found " + quoted(token) +
                             " (out of range)");
  if (ec != std::errc() || end != body.data() + body.size() || body.empty())
    throw std::runtime_error(at + "expected a number in column '" + column_name + "', found " + quoted(token));
  if (std::isnan(value))
    throw std::runtime_error(at + "expected a finite number in column '" + column_name + "', found NaN");
  if (std::isinf(value))
    throw std::runtime_error(at + "expected a finite number in column '" + column_name + "', found " + quoted(token) +
                             " (infinite)");
  return value;
}

bool parseInteger(std::string_view token, std::int64_t& value) {
  std::string_view body = token;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  return ec == std::errc() && end == body.data() + body.size() && !body.empty();
}

bool looksNumeric(std::string_view token) {
  std::string_view body = token;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
  return !body.empty() && (std::isdigit(static_cast<unsigned char>(body.front())) || body.front() == '.');
}

Eigen::Quaterniond normalisedQuaternion(double qx, double qy, double qz, double qw, const std::string& at) {
  Eigen::Quaterniond q(qw, qx, qy, qz);
  const double norm = q.norm();
  // Anything but a (near) zero quaternion is a rotation once normalised; files routinely carry
  // quaternions printed with 6 digits whose norm is 1 ± 1e-6.
  if (!(norm > 1e-9))
    throw std::runtime_error(at + "expected a non-zero quaternion (qx qy qz qw), found norm " + std::to_string(norm));
  q.coeffs() /= norm;
  return q;
}

StampedPose makePose(StampNs stamp_ns, double x, double y, double z, const Eigen::Quaterniond& q) {
  StampedPose pose;
  pose.stamp_ns = stamp_ns;
  pose.T_world_base.setIdentity();
  pose.T_world_base.linear() = q.toRotationMatrix();
  pose.T_world_base.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

std::ifstream openForReading(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the trajectory file for reading");
  return in;
}

std::string toLower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string extensionOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return toLower(path.substr(dot));
}

// Shortest text that reads back to the same double (std::to_chars, locale independent).
void appendNumber(std::string& out, double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) throw std::logic_error("to_chars failed for a double");
  out.append(buffer, end);
}

std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open the trajectory file for writing");
  return out;
}

void finishWriting(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw std::runtime_error(path + ": writing the trajectory file failed");
}

const char* const kTumColumns[] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
const char* const kKittiColumns[] = {"r11", "r12", "r13", "tx", "r21", "r22", "r23", "ty", "r31", "r32", "r33", "tz"};
const char* const kCsvColumns[] = {"seconds", "nanoseconds", "x", "y", "z", "qx", "qy", "qz", "qw"};

}  // namespace

StampNs parseStampSeconds(const std::string& text) {
  const std::string_view s = trim(text);
  const auto fail = [&](const std::string& why) -> StampNs {
    throw std::invalid_argument("expected a timestamp in decimal seconds, found " + quoted(s) +
                                (why.empty() ? "" : " (" + why + ")"));
  };
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  // Collect all significant digits and remember where the decimal point sits among them.
  std::string digits;
  long point = 0;  // digits before the decimal point
  bool seen_point = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      digits.push_back(c);
      if (!seen_point) ++point;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else {
      break;
    }
  }
  if (digits.empty()) return fail("no digits");
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    std::int64_t exponent = 0;
    if (i + 1 < s.size() && s[i] == '+' && s[i + 1] != '-') ++i;
    const auto [end, ec] = std::from_chars(s.data() + i, s.data() + s.size(), exponent);
    if (ec != std::errc() || end != s.data() + s.size()) return fail("malformed exponent");
    // Beyond this no int64 nanosecond value can come out anyway (and the loop below stays short).
    if (exponent > 1000 || exponent < -1000) return fail("exponent out of range");
    point += static_cast<long>(exponent);
    i = s.size();
  }
  if (i != s.size()) return fail("unexpected character");

  // The integer nanoseconds are the digits left of (point + 9); the next digit rounds.
  const long integer_digits = point + 9;
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  std::int64_t magnitude = 0;
  for (long k = 0; k < integer_digits; ++k) {
    const int d = k < static_cast<long>(digits.size()) ? digits[static_cast<std::size_t>(k)] - '0' : 0;
    if (magnitude > (kMax - d) / 10) return fail("beyond the int64 nanosecond range");
    magnitude = magnitude * 10 + d;
  }
  // Half away from zero: a first dropped digit of 5 or more rounds the magnitude up.
  if (integer_digits >= 0 && integer_digits < static_cast<long>(digits.size()) &&
      digits[static_cast<std::size_t>(integer_digits)] >= '5') {
    if (magnitude == kMax) return fail("beyond the int64 nanosecond range");
    ++magnitude;
  }
  return negative ? -magnitude : magnitude;
}

std::string formatStampSeconds(StampNs stamp_ns) {
  // Work on the magnitude in unsigned arithmetic so that INT64_MIN prints correctly too.
  const bool negative = stamp_ns < 0;
  const std::uint64_t magnitude =
      negative ? 0u - static_cast<std::uint64_t>(stamp_ns) : static_cast<std::uint64_t>(stamp_ns);
  const std::uint64_t seconds = magnitude / static_cast<std::uint64_t>(kNsPerSecond);
  const std::uint64_t fraction = magnitude % static_cast<std::uint64_t>(kNsPerSecond);
  std::string fraction_text = std::to_string(fraction);
  fraction_text.insert(0, 9 - fraction_text.size(), '0');
  return (negative ? "-" : "") + std::to_string(seconds) + "." + fraction_text;
}

// Calls row(data, at) for every non-empty, non-comment line of a trajectory text ("at" names the
// source and line for error messages); a stream error after the last line is reported.
template <typename Row>
void forEachDataLine(std::istream& in, const std::string& source_name, Row&& row) {
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    stripByteOrderMark(line, line_number);
    const std::string_view data = dataPart(line);
    if (!data.empty()) row(data, where(source_name, line_number));
  }
  if (in.bad()) throw std::runtime_error(source_name + ": read error");
}

std::vector<StampedPose> readTum(std::istream& in, const std::string& source_name) {
  std::vector<StampedPose> poses;
  forEachDataLine(in, source_name, [&](std::string_view data, const std::string& at) {
    const auto tokens = splitWhitespace(data);
    if (tokens.size() != 8)
      throw std::runtime_error(at + "expected 8 columns (timestamp tx ty tz qx qy qz qw), found " +
                               std::to_string(tokens.size()));
    StampNs stamp_ns = 0;
    try {
      stamp_ns = parseStampSeconds(std::string(tokens[0]));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(at + "column 'timestamp': " + e.what());
    }
    double v[7];
    for (int k = 0; k < 7; ++k) v[k] = parseNumber(tokens[static_cast<std::size_t>(k + 1)], at, kTumColumns[k + 1]);
    poses.push_back(makePose(stamp_ns, v[0], v[1], v[2], normalisedQuaternion(v[3], v[4], v[5], v[6], at)));
  });
  return poses;
}

std::vector<StampedPose> readTum(const std::string& path) {
  auto in = openForReading(path);
  return readTum(in, path);
}

std::vector<StampedPose> readKitti(std::istream& in, const std::string& source_name) {
  std::vector<StampedPose> poses;
  forEachDataLine(in, source_name, [&](std::string_view data, const std::string& at) {
    const auto tokens = splitWhitespace(data);
    if (tokens.size() != 12)
      throw std::runtime_error(at + "expected 12 columns (row-major 3x4 pose [R | t]), found " +
                               std::to_string(tokens.size()));
    Eigen::Matrix<double, 3, 4> M;
    for (int k = 0; k < 12; ++k)
      M(k / 4, k % 4) = parseNumber(tokens[static_cast<std::size_t>(k)], at, kKittiColumns[k]);
    const Eigen::Matrix3d R = M.leftCols<3>();
    // Printed rotations are orthonormal only to their printed precision; project onto SO(3) and
    // reject what is clearly not a rotation (a scaled matrix, a reflection, a wrong column order).
    const double orthogonality_error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    if (!(orthogonality_error < 1e-2) || R.determinant() < 0.0)
      throw std::runtime_error(
          at + "expected a rotation matrix in columns r11..r33 (|R^T R - I| < 0.01, det > 0), found |R^T R - I| = " +
          std::to_string(orthogonality_error) + ", det = " + std::to_string(R.determinant()));
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    StampedPose pose;
    pose.stamp_ns = static_cast<StampNs>(poses.size());
    pose.T_world_base.setIdentity();
    pose.T_world_base.linear() = svd.matrixU() * svd.matrixV().transpose();
    pose.T_world_base.translation() = M.col(3);
    poses.push_back(pose);
  });
  return poses;
}

std::vector<StampedPose> readKitti(const std::string& path) {
  auto in = openForReading(path);
  return readKitti(in, path);
}

std::vector<StampedPose> readKitti(const std::string& path, const std::vector<StampNs>& stamps_ns) {
  auto poses = readKitti(path);
  if (poses.size() != stamps_ns.size())
    throw std::runtime_error(path + ": expected " + std::to_string(stamps_ns.size()) +
                             " poses (one per given stamp), found " + std::to_string(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i) poses[i].stamp_ns = stamps_ns[i];
  return poses;
}

std::vector<StampedPose> readDatasetCsv(std::istream& in, const std::string& source_name) {
  std::vector<StampedPose> poses;
  bool first_row = true;
  forEachDataLine(in, source_name, [&](std::string_view data, const std::string& at) {
    const auto fields = splitCommas(data);
    std::int64_t seconds = 0;
    const bool starts_with_integer = parseInteger(fields[0], seconds);
    if (first_row) {
      first_row = false;
      // The optional header: a first row that does not start with a number at all. A row that
      // starts with a non-integer number (e.g. "1600000000.5") is data, and reported below.
      if (!starts_with_integer && !looksNumeric(fields[0])) return;
    }
    if (fields.size() != 9)
      throw std::runtime_error(
          at + "expected 9 comma-separated columns (seconds, nanoseconds, x, y, z, qx, qy, qz, qw), found " +
          std::to_string(fields.size()));
    if (!starts_with_integer)
      throw std::runtime_error(at + "expected an integer in column 'seconds', found " + quoted(fields[0]));
    std::int64_t nanoseconds = 0;
    if (!parseInteger(fields[1], nanoseconds) || nanoseconds < 0 || nanoseconds >= kNsPerSecond)
      throw std::runtime_error(at + "expected an integer in [0, 999999999] in column 'nanoseconds', found " +
                               quoted(fields[1]));
    constexpr std::int64_t kMaxSeconds = std::numeric_limits<std::int64_t>::max() / kNsPerSecond - 1;
    if (seconds > kMaxSeconds || seconds < -kMaxSeconds)
      throw std::runtime_error(at + "expected seconds within the int64 nanosecond range, found " + quoted(fields[0]));
    double v[7];
    for (int k = 0; k < 7; ++k) v[k] = parseNumber(fields[static_cast<std::size_t>(k + 2)], at, kCsvColumns[k + 2]);
    poses.push_back(makePose(seconds * kNsPerSecond + nanoseconds, v[0], v[1], v[2],
                             normalisedQuaternion(v[3], v[4], v[5], v[6], at)));
  });
  return poses;
}

std::vector<StampedPose> readDatasetCsv(const std::string& path) {
  auto in = openForReading(path);
  return readDatasetCsv(in, path);
}

std::string detectTrajectoryFormat(const std::string& path) {
  auto in = openForReading(path);
  if (extensionOf(path) == ".csv") return "csv";
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    stripByteOrderMark(line, line_number);
    const std::string_view data = dataPart(line);
    if (data.empty()) continue;
    if (data.find(',') != std::string_view::npos) return "csv";
    const auto columns = splitWhitespace(data).size();
    if (columns == 8) return "tum";
    if (columns == 12) return "kitti";
    throw std::runtime_error(where(path, line_number) +
                             "cannot detect the trajectory format: expected 8 columns (TUM) or 12 (KITTI), found " +
                             std::to_string(columns) + "; name the format explicitly (tum, kitti, csv)");
  }
  throw std::runtime_error(path + ": cannot detect the trajectory format: expected at least one data row, found none");
}

std::vector<StampedPose> readTrajectory(const std::string& path, std::string format) {
  format = toLower(format);
  if (format == "auto") format = detectTrajectoryFormat(path);
  if (format == "tum") return readTum(path);
  if (format == "kitti") return readKitti(path);
  if (format == "csv") return readDatasetCsv(path);
  throw std::runtime_error(path + ": expected a trajectory format auto, tum, kitti or csv, found " + quoted(format));
}

std::string formatTumLine(const StampedPose& pose) {
  Eigen::Quaterniond q(pose.T_world_base.linear());
  q.normalize();
  // q and -q are the same rotation; fixing the sign keeps files comparable line by line.
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = pose.T_world_base.translation();
  std::string line = formatStampSeconds(pose.stamp_ns);
  for (const double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) {
    line.push_back(' ');
    appendNumber(line, v);
  }
  return line;
}

std::string formatKittiLine(const Eigen::Isometry3d& T_world_base) {
  const Eigen::Matrix4d M = T_world_base.matrix();
  std::string line;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      if (!line.empty()) line.push_back(' ');
      appendNumber(line, M(r, c));
    }
  return line;
}

void writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  auto out = openForWriting(path);
  out << "# timestamp tx ty tz qx qy qz qw\n";
  for (const auto& pose : poses) out << formatTumLine(pose) << '\n';
  finishWriting(out, path);
}

void writeKitti(const std::string& path, const std::vector<StampedPose>& poses) {
  auto out = openForWriting(path);
  for (const auto& pose : poses) out << formatKittiLine(pose.T_world_base) << '\n';
  finishWriting(out, path);
}

}  // namespace rslam::io
