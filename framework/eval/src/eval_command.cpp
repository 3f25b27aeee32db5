#include "rslam/eval/eval_command.hpp"

#include <rslam/io/trajectory_io.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

namespace rslam::eval {
namespace {

// Bad input (as opposed to a bug): reported on err, exit code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

struct LoadedTrajectory {
  std::string path;
  std::string format;
  std::vector<StampedPose> poses;
};

LoadedTrajectory load(const std::string& role, const std::string& path, const std::string& format) {
  if (path.empty()) throw InputError("expected a " + role + " trajectory file, found an empty path");
  LoadedTrajectory t;
  t.path = path;
  std::string lower = format;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  t.format = lower == "auto" ? io::detectTrajectoryFormat(path) : lower;
  t.poses = io::readTrajectory(path, t.format);
  if (t.poses.empty())
    throw InputError(path + ": expected at least one pose in the " + role + " trajectory, found none");
  // Association assumes time order; a file whose stamps go back (two files concatenated, a
  // clock reset) would be matched pose by pose to the wrong ground truth without a word.
  for (std::size_t i = 1; i < t.poses.size(); ++i)
    if (t.poses[i].stamp_ns <= t.poses[i - 1].stamp_ns)
      throw InputError(path + ": expected strictly increasing timestamps in the " + role + " trajectory, found pose " +
                       std::to_string(i + 1) + " at t=" + io::formatStampSeconds(t.poses[i].stamp_ns) +
                       " s after t=" + io::formatStampSeconds(t.poses[i - 1].stamp_ns) + " s (" +
                       (t.poses[i].stamp_ns == t.poses[i - 1].stamp_ns ? "a duplicate" : "going back") +
                       "); sort the file or split it");
  return t;
}

std::string spanSeconds(const std::vector<StampedPose>& poses) {
  const auto [lo, hi] = std::minmax_element(
      poses.begin(), poses.end(), [](const StampedPose& a, const StampedPose& b) { return a.stamp_ns < b.stamp_ns; });
  return "[" + io::formatStampSeconds(lo->stamp_ns) + ", " + io::formatStampSeconds(hi->stamp_ns) + "] s";
}

void writeTrajectoryInfo(io::JsonWriter& json, const LoadedTrajectory& t) {
  json.beginObject().field("path", t.path).field("format", t.format).field("poses", t.poses.size()).endObject();
}

std::string ateLine(const AteResult& ate) {
  std::string line = "ATE (alignment " + toString(ate.alignment.method) + "): rmse " + fixed(ate.rmse_m, 4) +
                     " m, mean " + fixed(ate.mean_m, 4) + " m, median " + fixed(ate.median_m, 4) + " m, max " +
                     fixed(ate.max_m, 4) + " m over " + std::to_string(ate.count) + " pairs";
  if (ate.alignment.method == Alignment::Sim3) line += ", scale " + fixed(ate.alignment.scale, 6);
  if (ate.alignment.method == Alignment::SE2) line += " (planar: xy errors only)";
  return line;
}

}  // namespace

void writeAteJson(io::JsonWriter& json, const AteResult& ate) {
  json.beginObject()
      .field("alignment", toString(ate.alignment.method))
      .field("count", ate.count)
      .field("rmse_m", ate.rmse_m)
      .field("mean_m", ate.mean_m)
      .field("median_m", ate.median_m)
      .field("max_m", ate.max_m)
      .field("scale", ate.alignment.scale)
      .endObject();
}

void writeDriftJson(io::JsonWriter& json, const DriftResult& drift) {
  json.beginObject()
      .field("mode", drift.planar ? "se2" : "se3")
      .field("available", drift.available())
      .field("segments", drift.segment_count)
      .field("path_length_m", drift.path_length_m)
      .field("t_rel_percent", drift.t_rel_percent)
      .field("r_rel_deg_per_100m", drift.r_rel_deg_per_100m)
      .field("note", drift.summary());
  json.key("per_length").beginArray();
  for (const auto& s : drift.per_length)
    json.beginObject()
        .field("length_m", s.length_m)
        .field("segments", s.segments)
        .field("t_rel_percent", s.t_rel_percent)
        .field("r_rel_deg_per_100m", s.r_rel_deg_per_100m)
        .endObject();
  json.endArray().endObject();
}

namespace {

Alignment parseAlignmentOption(const std::string& name) {
  try {
    return parseAlignment(name);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("alignment: ") + e.what());
  }
}

AssociationOptions parseAssociationOptions(const EvalOptions& options) {
  // Bounded so that the conversion to int64 nanoseconds cannot overflow (1e6 s is 11 days).
  constexpr double kMaxToleranceS = 1e6;
  if (!(options.max_dt_s >= 0.0 && options.max_dt_s <= kMaxToleranceS))
    throw InputError("max_dt_s: expected seconds in [0, 1e6], found " + std::to_string(options.max_dt_s));
  if (!(options.max_gap_s >= 0.0 && options.max_gap_s <= kMaxToleranceS))
    throw InputError("max_gap_s: expected seconds in [0, 1e6], found " + std::to_string(options.max_gap_s));
  AssociationOptions association;
  if (options.association == "nearest")
    association.method = AssociationMethod::Nearest;
  else if (options.association == "interpolate")
    association.method = AssociationMethod::Interpolate;
  else
    throw InputError("association: expected nearest or interpolate, found \"" + options.association + "\"");
  association.max_dt_ns = secondsToNs(options.max_dt_s);
  association.max_gap_ns = secondsToNs(options.max_gap_s);
  return association;
}

// Everything `rslam eval` reports, text or JSON.
struct EvalReport {
  LoadedTrajectory gt;
  LoadedTrajectory est;
  AssociationOptions association;
  bool by_index = false;  // KITTI poses have no stamps: paired line by line
  std::string association_name;
  AssociationResult matched;
  AteResult ate;
  DriftResult drift_se3;
  std::optional<DriftResult> drift_se2;
};

void associateTrajectories(const EvalOptions& options, EvalReport& r) {
  // KITTI poses have no stamps: the devkit pairs line i with line i, and so do we.
  r.by_index = r.gt.format == "kitti" || r.est.format == "kitti";
  if (r.by_index) {
    r.association_name = "index";
    if (r.gt.poses.size() != r.est.poses.size())
      throw InputError("KITTI poses carry no stamps, so poses are paired by index: expected as many estimate poses (" +
                       r.est.path + ") as ground-truth poses (" + r.gt.path + ", " + std::to_string(r.gt.poses.size()) +
                       "), found " + std::to_string(r.est.poses.size()) +
                       "; give both files with stamps (TUM or csv) to associate by time");
    r.matched = associateByIndex(r.gt.poses, r.est.poses);
    return;
  }
  r.association_name = options.association;
  r.matched = associate(r.gt.poses, r.est.poses, r.association);
  if (r.matched.pairs.empty())
    throw InputError(
        "no estimate pose could be associated with the ground truth (" + options.association +
        (r.association.method == AssociationMethod::Nearest ? ", max |dt| " + fixed(options.max_dt_s, 6) + " s"
                                                            : ", max gap " + fixed(options.max_gap_s, 6) + " s") +
        "): ground truth " + r.gt.path + " spans " + spanSeconds(r.gt.poses) + ", estimate " + r.est.path + " spans " +
        spanSeconds(r.est.poses) + "; check that both files use the same clock and unit, or widen the tolerance");
}

AteResult checkedAte(const EvalReport& r, Alignment alignment) {
  // An ATE over one or two pairs is 0 by construction after alignment: a number that looks like
  // a result and is not one.
  if (r.matched.pairs.size() < 3)
    throw InputError("expected at least 3 associated pose pairs for an ATE, found " +
                     std::to_string(r.matched.pairs.size()) + " (ground truth " + r.gt.path + ": " +
                     std::to_string(r.gt.poses.size()) + " poses, estimate " + r.est.path + ": " +
                     std::to_string(r.est.poses.size()) + ")");
  AteResult ate;
  try {
    ate = computeAte(r.matched.pairs, alignment);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (!std::isfinite(ate.rmse_m))
    throw InputError("the ATE is not finite (" + std::to_string(ate.rmse_m) + "): a pose in " + r.gt.path + " or " +
                     r.est.path + " has coordinates too large to square (e.g. 1e308)");
  return ate;
}

void writeJsonReport(const EvalOptions& options, const EvalReport& r, std::ostream& out) {
  io::JsonWriter json(2);
  json.beginObject();
  json.key("ground_truth");
  writeTrajectoryInfo(json, r.gt);
  json.key("estimate");
  writeTrajectoryInfo(json, r.est);
  json.key("association").beginObject().field("method", r.association_name);
  if (!r.by_index && r.association.method == AssociationMethod::Nearest) json.field("max_dt_s", options.max_dt_s);
  if (!r.by_index && r.association.method == AssociationMethod::Interpolate) json.field("max_gap_s", options.max_gap_s);
  json.field("matched", r.matched.pairs.size()).field("dropped", r.matched.dropped).endObject();
  json.key("ate");
  writeAteJson(json, r.ate);
  json.key("kitti_drift");
  writeDriftJson(json, r.drift_se3);
  if (r.drift_se2) {
    json.key("kitti_drift_se2");
    writeDriftJson(json, *r.drift_se2);
  }
  json.endObject();
  out << json.str() << '\n';
}

void writeTextReport(const EvalOptions& options, const EvalReport& r, std::ostream& out) {
  out << "ground truth: " << r.gt.path << " (" << r.gt.format << ", " << r.gt.poses.size() << " poses)\n";
  out << "estimate:     " << r.est.path << " (" << r.est.format << ", " << r.est.poses.size() << " poses)\n";
  out << "matched:      " << r.matched.pairs.size() << " pairs, " << r.matched.dropped << " estimate poses dropped (";
  if (r.by_index)
    out << "paired by index: KITTI poses carry no stamps";
  else if (r.association.method == AssociationMethod::Nearest)
    out << "nearest stamp within " << fixed(options.max_dt_s, 6) << " s";
  else
    out << "ground truth interpolated, gaps up to " << fixed(options.max_gap_s, 6) << " s";
  out << ")\n";
  out << ateLine(r.ate) << '\n';
  out << "KITTI drift SE(3): " << r.drift_se3.summary() << '\n';
  if (r.drift_se2) out << "KITTI drift SE(2): " << r.drift_se2->summary() << '\n';
}

}  // namespace

int runEval(const EvalOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const Alignment alignment = parseAlignmentOption(options.alignment);
    EvalReport r;
    r.association = parseAssociationOptions(options);
    r.gt = load("ground-truth", options.gt_path, options.gt_format);
    r.est = load("estimate", options.est_path, options.est_format);
    associateTrajectories(options, r);
    r.ate = checkedAte(r, alignment);
    DriftOptions drift_options;
    r.drift_se3 = computeKittiDrift(r.matched.pairs, drift_options);
    if (options.se2_drift) {
      drift_options.planar = true;
      r.drift_se2 = computeKittiDrift(r.matched.pairs, drift_options);
    }
    if (options.json)
      writeJsonReport(options, r, out);
    else
      writeTextReport(options, r, out);
    return 0;
  } catch (const std::runtime_error& e) {  // InputError and the readers' file errors
    err << "rslam eval: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "rslam eval: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace rslam::eval
