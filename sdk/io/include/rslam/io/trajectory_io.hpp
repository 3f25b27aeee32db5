// Trajectory files as the field's tools read and write them: TUM (evo, TUM RGB-D), KITTI poses
// (the KITTI devkit) and the Mine-and-Forest ground-truth CSV. Stamps stay int64 nanoseconds end
// to end: TUM stamps are parsed from their decimal text and printed as `sec.nnnnnnnnn`, never
// passed through a double (a double holds only ~16 significant digits, i.e. ~0.2 µs at 1.6e9 s).
//
// Every reader throws std::runtime_error with a message of the form
//   "<path>:<line>: expected <what>, found <what>"
// (or "<path>: cannot open ..." for a missing file). Quaternions are normalised on read; rows
// with NaN or infinite numbers, or a zero quaternion, are rejected.
#pragma once
#include <rslam/types.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace rslam::io {

// Format names used by readTrajectory and the command line: "tum", "kitti", "csv" (the
// Mine-and-Forest ground truth), and "auto" to detect.
//   auto: a `.csv` extension, or commas in the first data row → "csv"; otherwise the number of
//   whitespace-separated columns of the first data row decides: 8 → "tum", 12 → "kitti".
std::string detectTrajectoryFormat(const std::string& path);

// Reads a trajectory in the named format ("auto" detects, see above). Poses keep file order.
std::vector<StampedPose> readTrajectory(const std::string& path, std::string format = "auto");

// TUM: `timestamp tx ty tz qx qy qz qw` per line, whitespace-separated, `#` starts a comment.
// The timestamp is decimal seconds (sign, digits, fraction, optional exponent are accepted);
// it is converted exactly to nanoseconds, rounding half away from zero beyond 9 decimals.
std::vector<StampedPose> readTum(const std::string& path);
std::vector<StampedPose> readTum(std::istream& in, const std::string& source_name);

// KITTI poses: 12 numbers per line, the row-major 3×4 matrix [R | t]. The file has no stamps:
// the first overload gives pose i the stamp i (in ns, i.e. an index); the second takes one stamp
// per pose and throws if the counts differ. R is projected onto the nearest rotation (the files
// are printed with limited precision); a matrix far from a rotation is rejected.
std::vector<StampedPose> readKitti(const std::string& path);
std::vector<StampedPose> readKitti(const std::string& path, const std::vector<StampNs>& stamps_ns);
std::vector<StampedPose> readKitti(std::istream& in, const std::string& source_name);

// Mine-and-Forest ground truth: `seconds, nanoseconds, x, y, z, qx, qy, qz, qw` per line, comma
// separated (spaces around fields allowed); an optional header line first (a first row whose
// first field is not a number). seconds is an integer, nanoseconds an integer in [0, 1e9).
std::vector<StampedPose> readDatasetCsv(const std::string& path);
std::vector<StampedPose> readDatasetCsv(std::istream& in, const std::string& source_name);

// Decimal seconds text → nanoseconds, exactly. Throws std::invalid_argument (message says what
// was found) on malformed text or overflow of int64 ns.
StampNs parseStampSeconds(const std::string& text);
// Nanoseconds → `sec.nnnnnnnnn` (always 9 decimals; negative stamps get a leading '-').
std::string formatStampSeconds(StampNs stamp_ns);

// One TUM line without a newline: `sec.nnnnnnnnn tx ty tz qx qy qz qw`. Numbers are printed with
// the shortest text that reads back to the same double; the quaternion is normalised with qw ≥ 0.
std::string formatTumLine(const StampedPose& pose);
// One KITTI line without a newline: the 12 numbers of [R | t], row-major.
std::string formatKittiLine(const Eigen::Isometry3d& T_world_base);

// Write whole files (a header comment line for TUM); throw std::runtime_error naming the path
// when the file cannot be written.
void writeTum(const std::string& path, const std::vector<StampedPose>& poses);
void writeKitti(const std::string& path, const std::vector<StampedPose>& poses);

}  // namespace rslam::io
