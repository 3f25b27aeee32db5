// Generalized-ICP (Segal et al.) from PCL on raw radar clouds: the like-for-like baseline for the
// CFEAR surface-point registration. PCL stays inside one translation unit (gicp.cpp): its
// templates cost ~20 s and ~900 MB to compile.
#pragma once
#include <Eigen/Geometry>

#include "rslam/roles.hpp"
#include "rslam/types.hpp"

namespace rslam::gicp {

struct GicpOptions {
  double max_correspondence_distance_m = 2.0;
  int max_iterations = 50;
  double transformation_epsilon = 1e-6;  // stop when the transform changes by less (PCL's measure)
  double euclidean_fitness_epsilon = 1e-8;
  int covariance_neighbours = 20;  // k of the per-point covariance (PCL's correspondence randomness)
  // 2: the result is projected onto x, y, yaw (planar clouds); 3: full 6-DoF.
  int dof = 3;
  double planar_fixed_axis_information = 1e6;  // as in CFEAR: z, roll, pitch held fixed for dof 2
  // Conditioning (rslam/conditioning.hpp) from point-to-plane Jacobians on the target normals (PCA
  // of covariance_neighbours target points around each correspondence), as registration.cfear.
  // PCL's solver cannot be constrained from outside, so the remapping is applied to its result:
  // the final estimate is moved back onto the guess along the unobservable directions.
  DegeneracyOptions degeneracy;
};

// T_target_source maps source points into the target. final_cost is PCL's fitness (mean squared
// distance of correspondences within max_correspondence_distance_m at the solution);
// correspondences counts those source points; information is the point-to-point JᵀJ over them
// (right perturbation, [x y z roll pitch yaw], unit noise) with the unobservable directions removed;
// conditioning is filled as registration.cfear fills it. Clouds too small for the covariance
// neighbourhoods give converged=false with the guess.
RegistrationResult alignGicp(const RadarCloud& source, const RadarCloud& target,
                             const Eigen::Isometry3d& initial_guess_target_source, const GicpOptions& options);

}  // namespace rslam::gicp
