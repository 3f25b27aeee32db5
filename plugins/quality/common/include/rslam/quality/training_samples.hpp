// Self-supervised training data for the alignment classifier (TBV / the paper, section 2):
// consecutive odometry keyframes are assumed well aligned by odometry (label 1); the same pair
// with a known disturbance is misaligned (label 0). Plain data in, plain data out: no runtime.
#pragma once
#include <rslam/roles.hpp>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace rslam::quality {

// One keyframe of the sequence: its odometry pose and the point sets the measures read.
struct TrainingKeyframe {
  std::int64_t id = 0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  AlignmentInput data;
};

// One disturbance magnitude, applied along ±x and ±y.
struct PerturbationLevel {
  std::string name;  // "small", "medium", "large"
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};

// The paper's three levels: small (0.5 m, 0.5°), medium (1 m, 2°), large (2 m, 15°).
std::vector<PerturbationLevel> defaultPerturbationLevels();

struct SampleGeneratorOptions {
  // A consecutive pair (k−1, k) is used only if its odometry positions are at least this far
  // apart: with less motion the pair barely tests anything the perturbations do not.
  double min_pair_distance_m = 0.5;
  std::vector<PerturbationLevel> levels = defaultPerturbationLevels();
};

struct AlignmentSample {
  std::int64_t source_id = 0;  // keyframe k (the later one)
  std::int64_t target_id = 0;  // keyframe k − 1
  int label = 0;               // 1 aligned (odometry), 0 perturbed
  // "aligned", or "<level>_<+x|-x|+y|-y>", e.g. "small_+x".
  std::string perturbation = "aligned";
  double perturbation_translation_m = 0.0;                            // signed, along the axis
  double perturbation_rotation_rad = 0.0;                             // signed yaw
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();  // the transform evaluated
  std::vector<double> features;                                       // in SampleSet::feature_names order
  bool valid = true;                                                  // every quality reported valid
};

struct SampleSet {
  std::vector<std::string> feature_names;
  std::vector<AlignmentSample> samples;
};

// Per selected pair: one aligned sample with T = T_world_target⁻¹ T_world_source (odometry), then
// for each level and each direction (+x, −x, +y, −y) one perturbed sample with
//   T_perturbed = T_odom · Δ,   Δ = [Rz(s·θ) | s·m·e_axis],   s = ±1,
// i.e. the disturbance is expressed in the source (query) frame: the source cloud is rotated by
// s·θ about its own sensor z axis and shifted by s·m along its own x or y axis; translation and
// rotation share the sign. 1 + 4·levels samples per pair (13 with the default levels).
// Features are the measures of every quality, in order, each quality's measureNames() order; a
// name given by two qualities is an error (std::invalid_argument).
SampleSet generateAlignmentSamples(const std::vector<TrainingKeyframe>& keyframes,
                                   const std::vector<std::shared_ptr<const Quality>>& qualities,
                                   const SampleGeneratorOptions& options = {});

// CSV with a header: feature names..., label, source_id, target_id, perturbation,
// perturbation_translation_m, perturbation_rotation_deg, valid. Doubles are written with 17
// significant digits so the file reproduces the samples exactly.
void writeSamplesCsv(std::ostream& out, const SampleSet& set);
void writeSamplesCsv(const std::string& path, const SampleSet& set);  // throws if not writable

}  // namespace rslam::quality
