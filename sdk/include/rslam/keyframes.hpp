// Keyframe selection shared by every odometry: a new keyframe when the motion since the last one
// exceeds a distance or a rotation (TBV/CFEAR: 1.5 m or 5°). One implementation so that all
// pipelines agree on what a keyframe is.
#pragma once
#include "rslam/geometry.hpp"
#include <Eigen/Geometry>
#include <cmath>

namespace rslam {

struct KeyframePolicy {
  double min_distance_m = 1.5;
  double min_rotation_rad = degToRad(5.0);

  bool isNewKeyframe(const Eigen::Isometry3d& T_world_last, const Eigen::Isometry3d& T_world_now) const {
    const Eigen::Isometry3d delta = T_world_last.inverse() * T_world_now;
    const double angle = Eigen::AngleAxisd(delta.linear()).angle();
    return delta.translation().norm() > min_distance_m || std::abs(angle) > min_rotation_rad;
  }
};

}  // namespace rslam
