#include "rslam/quality/training_samples.hpp"
#include <rslam/geometry.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <set>
#include <stdexcept>

namespace rslam::quality {

std::vector<PerturbationLevel> defaultPerturbationLevels() {
  constexpr double kDeg = kDegToRad;
  return {{"small", 0.5, 0.5 * kDeg}, {"medium", 1.0, 2.0 * kDeg}, {"large", 2.0, 15.0 * kDeg}};
}

SampleSet generateAlignmentSamples(const std::vector<TrainingKeyframe>& keyframes,
                                   const std::vector<std::shared_ptr<const Quality>>& qualities,
                                   const SampleGeneratorOptions& options) {
  SampleSet set;
  std::set<std::string> seen;
  for (const auto& q : qualities) {
    if (!q) throw std::invalid_argument("generateAlignmentSamples: a quality is null");
    for (const auto& name : q->measureNames()) {
      if (!seen.insert(name).second)
        throw std::invalid_argument("generateAlignmentSamples: measure '" + name +
                                    "' is produced by two qualities; feature names must be unique");
      set.feature_names.push_back(name);
    }
  }

  struct Direction {
    const char* name;
    Eigen::Vector3d axis;
    double sign;
  };
  const Direction directions[] = {{"+x", Eigen::Vector3d::UnitX(), 1.0},
                                  {"-x", Eigen::Vector3d::UnitX(), -1.0},
                                  {"+y", Eigen::Vector3d::UnitY(), 1.0},
                                  {"-y", Eigen::Vector3d::UnitY(), -1.0}};

  auto evaluate = [&](const TrainingKeyframe& src, const TrainingKeyframe& tgt, AlignmentSample& s) {
    s.features.clear();
    s.valid = true;
    for (const auto& q : qualities) {
      const QualityMeasures m = q->evaluate(src.data, tgt.data, s.T_target_source);
      for (const auto& name : q->measureNames()) {
        auto it = m.values.find(name);
        if (it == m.values.end())
          throw std::runtime_error("generateAlignmentSamples: a quality did not report its measure '" + name + "'");
        s.features.push_back(it->second);
      }
      s.valid = s.valid && m.valid;
    }
  };

  for (std::size_t k = 1; k < keyframes.size(); ++k) {
    const TrainingKeyframe& tgt = keyframes[k - 1];
    const TrainingKeyframe& src = keyframes[k];
    const Eigen::Isometry3d T_odom = tgt.T_world_base.inverse() * src.T_world_base;
    if (T_odom.translation().norm() < options.min_pair_distance_m) continue;

    AlignmentSample aligned;
    aligned.source_id = src.id;
    aligned.target_id = tgt.id;
    aligned.label = 1;
    aligned.T_target_source = T_odom;
    evaluate(src, tgt, aligned);
    set.samples.push_back(aligned);

    for (const auto& level : options.levels) {
      for (const auto& dir : directions) {
        AlignmentSample s;
        s.source_id = src.id;
        s.target_id = tgt.id;
        s.label = 0;
        s.perturbation = level.name + "_" + dir.name;
        s.perturbation_translation_m = dir.sign * level.translation_m;
        s.perturbation_rotation_rad = dir.sign * level.rotation_rad;
        Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
        delta.linear() = Eigen::AngleAxisd(s.perturbation_rotation_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        delta.translation() = s.perturbation_translation_m * dir.axis;
        s.T_target_source = T_odom * delta;
        evaluate(src, tgt, s);
        set.samples.push_back(s);
      }
    }
  }
  return set;
}

void writeSamplesCsv(std::ostream& out, const SampleSet& set) {
  const auto old_precision = out.precision(std::numeric_limits<double>::max_digits10);
  for (const auto& name : set.feature_names) out << name << ',';
  out << "label,source_id,target_id,perturbation,perturbation_translation_m,perturbation_rotation_deg,valid\n";
  for (const auto& s : set.samples) {
    if (s.features.size() != set.feature_names.size())
      throw std::invalid_argument("writeSamplesCsv: a sample has " + std::to_string(s.features.size()) +
                                  " features, the header " + std::to_string(set.feature_names.size()));
    for (double v : s.features) out << v << ',';
    out << s.label << ',' << s.source_id << ',' << s.target_id << ',' << s.perturbation << ','
        << s.perturbation_translation_m << ',' << radToDeg(s.perturbation_rotation_rad) << ',' << (s.valid ? 1 : 0)
        << '\n';
  }
  out.precision(old_precision);
}

void writeSamplesCsv(const std::string& path, const SampleSet& set) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("writeSamplesCsv: cannot open '" + path + "' for writing");
  writeSamplesCsv(out, set);
  if (!out) throw std::runtime_error("writeSamplesCsv: writing '" + path + "' failed");
}

}  // namespace rslam::quality
