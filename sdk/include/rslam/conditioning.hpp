// Conditioning of a registration: which directions of the relative pose the matched geometry
// constrains. A tunnel's walls fix the lateral and vertical position and the three rotations, but
// not the position along the axis: a registration there slides along the axis to wherever noise
// or voxel sampling puts the minimum. Knowing the unobservable directions lets the registration
// keep its initial guess there (solution remapping, Zhang, Kaess & Singh, ICRA 2016), lets the
// pose graph give a loop edge no information there, and lets a verifier see how degenerate a
// candidate's alignment was.
//
// Scale-aware criterion (after X-ICP, Tuna et al. 2023): translation and rotation are analysed as
// two blocks because their units differ. For an information matrix H over the right perturbation
// [δx δy δz δroll δpitch δyaw] of T_target_source (source frame), built from unit-normal
// point-to-plane Jacobians, trace(H_tt) is the summed weight of the correspondences; the
// translation eigenvalues divided by it are the fractions of the constraint along each eigen-
// direction (they add up to 1). Rotation eigenvalues are divided by trace(H_tt)·L², with L the RMS
// distance of the source points from the source origin, so a rotation is judged by how far it
// moves a typical point. A direction whose fraction is below `threshold` is unobservable.
// Plain Eigen and std only: any registration plugin can fill it the same way.
#pragma once
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rslam/params.hpp"

namespace rslam {

struct Conditioning {
  bool analysed = false;                 // false: the registration filled nothing (e.g. it did not converge)
  bool planar = false;                   // true: only x, y, yaw are estimated (z, roll, pitch held fixed)
  double threshold = 0.0;                // the fraction below which a direction is unobservable
  double characteristic_length_m = 1.0;  // L: RMS distance of the source points from the origin
  // Normalised eigenvalues (ascending) and unit eigenvectors (columns) of the translation block
  // (source frame, metres) and of the rotation block (radians). Planar: translation is 2-D (in
  // x, y; the z entries are 0) and rotation is 1-D (yaw); the unused trailing entries are NaN.
  Eigen::Vector3d translation_eigenvalues = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix3d translation_eigenvectors = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rotation_eigenvalues = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix3d rotation_eigenvectors = Eigen::Matrix3d::Identity();
  int unobservable_translation = 0;  // the first k translation eigenvectors are unobservable
  int unobservable_rotation = 0;     // the first k rotation eigenvectors are unobservable
  bool remapped = false;             // the solution was held at the initial guess along the unobservable directions
  // Coupled analysis (optional, `coupled`): the whole information matrix, translation and rotation
  // scaled as above, analysed at once. It also finds mixed directions that neither block shows —
  // in a uniformly curving tunnel a turn about the centre of curvature (a translation along the
  // arc with the matching yaw) moves no wall — while giving the block result when H is block
  // diagonal. Its eigenvalues (ascending) are normalised like the blocks'; `coupled_directions`
  // holds the unit-scaled eigenvectors mapped back to [δx δy δz δroll δpitch δyaw] (metres, radians),
  // `coupled_duals` the matching rows that measure a perturbation along them (projector: I − Σ d wᵀ).
  // Planar: only the x, y, yaw entries are used; 3 eigenvalues, the rest NaN.
  bool coupled = false;
  Eigen::Matrix<double, 6, 1> coupled_eigenvalues =
      Eigen::Matrix<double, 6, 1>::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix<double, 6, 6> coupled_directions = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> coupled_duals = Eigen::Matrix<double, 6, 6>::Zero();
  int unobservable_coupled = 0;    // the first k coupled directions are unobservable
  double translation_trace = 0.0;  // trace(H_tt): the summed correspondence weight (the normaliser)

  int translationDof() const { return planar ? 2 : 3; }
  int rotationDof() const { return planar ? 1 : 3; }
  int unobservable() const { return coupled ? unobservable_coupled : unobservable_translation + unobservable_rotation; }
  bool degenerate() const { return unobservable() > 0; }
  // Directions the geometry constrains (6 or 3 minus the unobservable ones).
  int constrainedDof() const { return translationDof() + rotationDof() - unobservable(); }
  // The smallest normalised eigenvalue over both blocks (0 for a fully unconstrained direction).
  double minFraction() const {
    if (!analysed) return 0.0;
    if (coupled) return coupled_eigenvalues(0);
    double m = translation_eigenvalues(0);
    return std::min(m, rotation_eigenvalues(0));
  }
};

namespace conditioning_detail {
template <int D>
void sortedEigen(const Eigen::Matrix<double, D, D>& A, Eigen::Matrix<double, D, 1>& values,
                 Eigen::Matrix<double, D, D>& vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es(0.5 * (A + A.transpose()));
  values = es.eigenvalues().cwiseMax(0.0);  // ascending
  vectors = es.eigenvectors();
}
}  // namespace conditioning_detail

// RMS distance of points from the origin, floored at 1 m (a rotation moves a point at least that far).
inline double characteristicLength(const std::vector<Eigen::Vector3d>& points_m) {
  if (points_m.empty()) return 1.0;
  double s = 0.0;
  for (const auto& p : points_m) s += p.squaredNorm();
  return std::max(1.0, std::sqrt(s / static_cast<double>(points_m.size())));
}

// Analyses a point-to-plane information matrix as described at the top of this file.
inline Conditioning analyseConditioning(const Eigen::Matrix<double, 6, 6>& information, bool planar,
                                        double characteristic_length_m, double threshold, bool coupled = false) {
  Conditioning c;
  c.planar = planar;
  c.threshold = threshold;
  c.characteristic_length_m = characteristic_length_m;
  if (!information.allFinite()) return c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (planar) {
    const Eigen::Matrix2d Htt = information.topLeftCorner<2, 2>();
    const double scale_t = Htt.trace();
    if (!(scale_t > 0.0)) return c;
    Eigen::Vector2d ev;
    Eigen::Matrix2d V;
    conditioning_detail::sortedEigen<2>(Htt, ev, V);
    c.translation_eigenvalues = Eigen::Vector3d(ev(0) / scale_t, ev(1) / scale_t, nan);
    c.translation_eigenvectors.setZero();
    c.translation_eigenvectors.topLeftCorner<2, 2>() = V;
    c.translation_eigenvectors(2, 2) = 1.0;
    const double fr = information(5, 5) / (scale_t * characteristic_length_m * characteristic_length_m);
    c.rotation_eigenvalues = Eigen::Vector3d(std::max(0.0, fr), nan, nan);
    c.rotation_eigenvectors.setZero();
    c.rotation_eigenvectors(2, 0) = 1.0;  // yaw first
    c.rotation_eigenvectors(0, 1) = 1.0;
    c.rotation_eigenvectors(1, 2) = 1.0;
    c.unobservable_translation =
        static_cast<int>(ev(0) / scale_t < threshold) + static_cast<int>(ev(1) / scale_t < threshold);
    c.unobservable_rotation = fr < threshold ? 1 : 0;
  } else {
    const Eigen::Matrix3d Htt = information.topLeftCorner<3, 3>();
    const double scale_t = Htt.trace();
    if (!(scale_t > 0.0)) return c;
    const double scale_r = scale_t * characteristic_length_m * characteristic_length_m;
    Eigen::Vector3d evt, evr;
    conditioning_detail::sortedEigen<3>(Htt, evt, c.translation_eigenvectors);
    conditioning_detail::sortedEigen<3>(information.bottomRightCorner<3, 3>().eval(), evr, c.rotation_eigenvectors);
    c.translation_eigenvalues = evt / scale_t;
    c.rotation_eigenvalues = evr / scale_r;
    for (int i = 0; i < 3; ++i) {
      c.unobservable_translation += c.translation_eigenvalues(i) < threshold ? 1 : 0;
      c.unobservable_rotation += c.rotation_eigenvalues(i) < threshold ? 1 : 0;
    }
  }
  c.analysed = true;
  if (coupled) {
    // δn = S δ with S = diag(√s_t, √s_t, √s_t, √s_t L, √s_t L, √s_t L): Hn = S⁻¹ H S⁻¹ has the
    // blocks' normalisation. An orthonormal eigenvector v of Hn is the direction S⁻¹v in δ, measured
    // by the row (S v)ᵀ; the projector removing it is I − (S⁻¹v)(S v)ᵀ.
    c.coupled = true;
    c.translation_trace =
        planar ? information.topLeftCorner<2, 2>().trace() : information.topLeftCorner<3, 3>().trace();
    const double st = std::sqrt(c.translation_trace);
    const double sr = st * characteristic_length_m;
    const std::vector<int> idx = planar ? std::vector<int>{0, 1, 5} : std::vector<int>{0, 1, 2, 3, 4, 5};
    const int n = static_cast<int>(idx.size());
    Eigen::MatrixXd Hn(n, n);
    Eigen::VectorXd S(n);
    for (int i = 0; i < n; ++i) S(i) = idx[static_cast<std::size_t>(i)] < 3 ? st : sr;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        Hn(i, j) = information(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]) / (S(i) * S(j));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Hn + Hn.transpose()));
    for (int k = 0; k < n; ++k) {
      c.coupled_eigenvalues(k) = std::max(0.0, es.eigenvalues()(k));
      for (int i = 0; i < n; ++i) {
        const int r = idx[static_cast<std::size_t>(i)];
        c.coupled_directions(r, k) = es.eigenvectors()(i, k) / S(i);
        c.coupled_duals(r, k) = es.eigenvectors()(i, k) * S(i);
      }
      c.unobservable_coupled += c.coupled_eigenvalues(k) < threshold ? 1 : 0;
    }
  }
  return c;
}

// Projector onto the observable directions, over [δx δy δz δroll δpitch δyaw] (blocks: translation
// and rotation projected separately, as they were analysed; coupled: I − Σ direction · dualᵀ, an
// oblique projector in δ that is orthogonal in the normalised coordinates).
inline Eigen::Matrix<double, 6, 6> observableProjector(const Conditioning& c) {
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Identity();
  if (!c.analysed) return P;
  if (c.coupled) {
    for (int k = 0; k < c.unobservable_coupled; ++k)
      P -= c.coupled_directions.col(k) * c.coupled_duals.col(k).transpose();
    return P;
  }
  for (int i = 0; i < c.unobservable_translation; ++i) {
    const Eigen::Vector3d v = c.translation_eigenvectors.col(i);
    P.topLeftCorner<3, 3>() -= v * v.transpose();
  }
  for (int i = 0; i < c.unobservable_rotation; ++i) {
    const Eigen::Vector3d v = c.rotation_eigenvectors.col(i);
    P.bottomRightCorner<3, 3>() -= v * v.transpose();
  }
  return P;
}

// Information with the unobservable directions removed (Pᵀ H P): what a loop edge may claim.
inline Eigen::Matrix<double, 6, 6> observableInformation(const Conditioning& c,
                                                         const Eigen::Matrix<double, 6, 6>& information) {
  const Eigen::Matrix<double, 6, 6> P = observableProjector(c);
  return P.transpose() * information * P;
}

// The right perturbation δ with T = T0 · (δt, Exp(δθ)): δt = R0ᵀ (t − t0), δθ = Log(R0ᵀ R).
inline Eigen::Matrix<double, 6, 1> poseDelta(const Eigen::Isometry3d& T0, const Eigen::Isometry3d& T) {
  Eigen::Matrix<double, 6, 1> d;
  const Eigen::Matrix3d R0t = T0.linear().transpose();
  d.head<3>() = R0t * (T.translation() - T0.translation());
  const Eigen::AngleAxisd aa(R0t * T.linear());
  d.tail<3>() = aa.angle() * aa.axis();
  return d;
}

inline Eigen::Isometry3d applyDelta(const Eigen::Isometry3d& T0, const Eigen::Matrix<double, 6, 1>& d) {
  Eigen::Isometry3d T = T0;
  T.translation() = T0.translation() + T0.linear() * d.head<3>();
  const double angle = d.tail<3>().norm();
  if (angle > 0.0) T.linear() = T0.linear() * Eigen::AngleAxisd(angle, d.tail<3>() / angle).toRotationMatrix();
  return T;
}

// Solution remapping: the estimate T moved from the guess T0 only along the observable directions.
inline Eigen::Isometry3d remapToObservable(const Conditioning& c, const Eigen::Isometry3d& T0,
                                           const Eigen::Isometry3d& T) {
  if (!c.degenerate()) return T;
  return applyDelta(T0, observableProjector(c) * poseDelta(T0, T));
}

// What a registration plugin lets its users set about degeneracy, declared once for every
// registration that uses this analysis (registration.cfear, registration.pcl_gicp, odometry.cfear).
struct DegeneracyOptions {
  double threshold = 0.02;  // a direction with a smaller share of the constraint is unobservable
  bool remap = true;        // keep the initial guess along unobservable directions
  bool coupled = false;     // analyse translation and rotation together (mixed directions too)
};

inline void addDegeneracyParams(ParamSchema& s) {
  const DegeneracyOptions d;
  s.add("degeneracy_threshold", d.threshold, "",
        "A direction is unobservable when its share of the point-to-plane information is below this (translation: "
        "eigenvalue / trace; rotation: eigenvalue / (trace L^2), L the RMS source radius).")
      .range(0.0, 1.0);
  s.add("remap_degenerate_directions", d.remap, "",
        "Keep the initial guess along unobservable directions (solution remapping); false: only report them.");
  s.add("degeneracy_coupled", d.coupled, "",
        "Analyse translation and rotation together (the scaled whole information matrix), which also finds mixed "
        "directions such as a turn about a curving tunnel's centre; false: two separate blocks.");
}

inline DegeneracyOptions degeneracyOptionsFromParams(const Params& p) {
  DegeneracyOptions o;
  o.threshold = p.getDouble("degeneracy_threshold");
  o.remap = p.getBool("remap_degenerate_directions");
  o.coupled = p.getBool("degeneracy_coupled");
  return o;
}

}  // namespace rslam
