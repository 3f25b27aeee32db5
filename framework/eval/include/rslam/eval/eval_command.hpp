// The logic of `rslam eval GT EST`: read both trajectories, associate them by time, and report
// the ATE (with the alignment named), the KITTI drift (or that the path is too short for it) and
// how many poses were matched — as text, or as one JSON object. The CLI parses the arguments
// into EvalOptions and calls runEval; the JSON helpers are shared with the run's metrics.json.
#pragma once
#include <rslam/eval/metrics.hpp>
#include <rslam/io/json.hpp>

#include <iosfwd>
#include <string>

namespace rslam::eval {

struct EvalOptions {
  std::string gt_path;             // ground-truth trajectory file
  std::string est_path;            // estimated trajectory file
  std::string gt_format = "auto";  // auto, tum, kitti, csv (see readTrajectory)
  std::string est_format = "auto";
  std::string alignment = "se3";        // none, se3, se2, sim3 (see Alignment)
  double max_dt_s = 0.01;               // nearest association: largest |Δt| of a pair
  bool json = false;                    // one JSON object on `out` instead of text
  bool se2_drift = false;               // also report the KITTI drift in SE(2) (spinning radar)
  std::string association = "nearest";  // nearest, or interpolate (ground truth, linear/slerp)
  double max_gap_s = 1.0;               // interpolate: largest ground-truth gap bridged
};

// Returns 0 on success; 2 on bad input (unreadable or malformed file, no matching stamps, bad
// option), with a one-paragraph message on `err` that says what was expected and found.
// When either file is in KITTI format (no stamps), poses are paired by index instead of time.
int runEval(const EvalOptions& options, std::ostream& out, std::ostream& err);

// The objects `rslam eval --json` writes, for reuse in metrics.json. Each writes one JSON object
// value (call key() first inside an object).
//   ATE:   {"alignment", "count", "rmse_m", "mean_m", "median_m", "max_m", "scale"}
//   drift: {"mode" ("se3"|"se2"), "available", "segments", "path_length_m", "t_rel_percent",
//           "r_rel_deg_per_100m" (null when not available), "note", "per_length": [...]}
void writeAteJson(io::JsonWriter& json, const AteResult& ate);
void writeDriftJson(io::JsonWriter& json, const DriftResult& drift);

}  // namespace rslam::eval
