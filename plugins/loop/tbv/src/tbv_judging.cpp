#include "rslam/loop/tbv_judging.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>

namespace rslam::loop {

double relativeYawRad(const Keyframe& a, const Keyframe& b) {
  const Eigen::Matrix3d R = a.T_world_base.linear().transpose() * b.T_world_base.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

bool oppositeDirection(const Keyframe& a, const Keyframe& b) { return std::abs(relativeYawRad(a, b)) > 0.5 * M_PI; }

std::vector<std::shared_ptr<const Keyframe>> submapEndingAt(const KeyframeMap& keyframes, const Keyframe& newest,
                                                            const SubmapSpec& spec) {
  std::vector<std::shared_ptr<const Keyframe>> kfs;
  auto it = keyframes.find(newest.id);
  if (it == keyframes.end()) return kfs;
  for (;;) {
    const auto& kf = it->second;
    if (spec.distance_m > 0.0) {
      if (!kfs.empty() && newest.distance_travelled_m - kf->distance_travelled_m > spec.distance_m) break;
    } else if (kfs.size() >= static_cast<std::size_t>(spec.keyframes)) {
      break;
    }
    kfs.push_back(kf);
    if (it == keyframes.begin()) break;
    --it;
  }
  std::reverse(kfs.begin(), kfs.end());
  return kfs;
}

AlignmentInput alignmentInput(const KeyframeMap& keyframes, const Keyframe& kf, const SubmapSpec& spec) {
  AlignmentInput in;
  in.cloud = kf.cloud;
  if (!(spec.distance_m > 0.0)) {
    in.surface_points = kf.surface_points;
    return in;
  }
  const Eigen::Isometry3d T_kf_world = kf.T_world_base.inverse();
  std::set<std::array<std::int64_t, 3>> occupied;
  const auto submap = submapEndingAt(keyframes, kf, spec);
  // Newest first: where voxels collide the point seen from nearest in time wins.
  for (auto k = submap.rbegin(); k != submap.rend(); ++k) {
    const Eigen::Isometry3d T = T_kf_world * (*k)->T_world_base;
    for (const auto& sp : (*k)->surface_points) {
      SurfacePoint moved = sp;
      moved.mean_m = T * sp.mean_m;
      moved.normal = T.linear() * sp.normal;
      moved.covariance = T.linear() * sp.covariance * T.linear().transpose();
      if (spec.voxel_m > 0.0) {
        const std::array<std::int64_t, 3> key{static_cast<std::int64_t>(std::floor(moved.mean_m.x() / spec.voxel_m)),
                                              static_cast<std::int64_t>(std::floor(moved.mean_m.y() / spec.voxel_m)),
                                              static_cast<std::int64_t>(std::floor(moved.mean_m.z() / spec.voxel_m))};
        if (!occupied.insert(key).second) continue;
      }
      in.surface_points.push_back(moved);
    }
  }
  return in;
}

std::map<std::string, double> registrationMeasures(const LoopCandidate& c, const RegistrationResult& reg) {
  std::map<std::string, double> measures;
  measures["d_sc"] = c.d_sc;
  measures["d_odom"] = c.d_odom;
  measures["joint_cost"] = c.joint_cost;
  measures["registration_cost"] = reg.final_cost;
  measures["registration_correspondences"] = reg.correspondences;
  // Conditioning (rslam/conditioning.hpp): how many directions the matched geometry fixes and
  // how weak the weakest is — a tunnel loop fixes 5 of 6, a junction or a box all 6.
  const Conditioning& cond = reg.conditioning;
  const double min_fraction = cond.analysed ? cond.minFraction() : 0.0;
  measures["reg_min_fraction"] = min_fraction;
  measures["reg_log_min_fraction"] = std::log10(std::max(min_fraction, 1e-6));
  measures["reg_constrained_dof"] = cond.analysed ? cond.constrainedDof() : 0.0;
  measures["reg_unobservable"] = cond.analysed ? cond.unobservable() : 6.0;
  // The weakest translation direction alone (the fraction of the translation block's trace): how
  // firmly a loop that observed every translation holds its position along a tunnel.
  measures["reg_translation_min_fraction"] = cond.analysed ? cond.translation_eigenvalues(0) : 0.0;
  // The unobservable translation axis (candidate frame; zero when there is none), so that
  // training and evaluation can judge the registration only where it could observe.
  const Eigen::Vector3d axis = cond.analysed && cond.unobservable_translation > 0
                                   ? Eigen::Vector3d(cond.translation_eigenvectors.col(0))
                                   : Eigen::Vector3d::Zero();
  measures["reg_unobservable_axis_x"] = axis.x();
  measures["reg_unobservable_axis_y"] = axis.y();
  measures["reg_unobservable_axis_z"] = axis.z();
  return measures;
}

OdometryGateResult odometryGates(const OdometryGateConfig& config, const Eigen::Isometry3d& T_odom_qc,
                                 const RegistrationResult& reg, double travelled_m) {
  OdometryGateResult g;
  // Yaw of the registered relative pose against the odometry's, about the query's z axis.
  const Eigen::Matrix3d dR = T_odom_qc.linear().transpose() * reg.T_target_source.linear();
  g.yaw_disagreement_deg = std::abs(std::atan2(dR(1, 0), dR(0, 0))) * 180.0 / M_PI;
  g.odometry_consistent =
      config.max_yaw_disagreement_deg <= 0.0 ||
      g.yaw_disagreement_deg <= config.max_yaw_disagreement_deg + config.yaw_drift_deg_per_100m * travelled_m / 100.0;
  const Conditioning& cond = reg.conditioning;
  g.within_odometry_reach = config.degenerate_max_travelled_m <= 0.0 || !cond.analysed ||
                            cond.unobservable_translation == 0 || travelled_m <= config.degenerate_max_travelled_m;
  return g;
}

std::vector<Eigen::Vector3d> unobservableAxesInQuery(const RegistrationResult& reg, const Eigen::Isometry3d& T_qc) {
  std::vector<Eigen::Vector3d> axes;
  const Conditioning& cond = reg.conditioning;
  if (!cond.analysed) return axes;
  for (int i = 0; i < cond.unobservable_translation; ++i)
    axes.push_back(T_qc.linear() * cond.translation_eigenvectors.col(i));
  return axes;
}

Eigen::Isometry3d loopPose(const RegistrationResult& reg, const Eigen::Isometry3d& T_odom_qc,
                           bool along_axis_from_odometry) {
  Eigen::Isometry3d T_qc = reg.T_target_source;
  if (!along_axis_from_odometry) return T_qc;
  Eigen::Vector3d t = T_qc.translation();
  for (const Eigen::Vector3d& v : unobservableAxesInQuery(reg, T_qc)) t += v * v.dot(T_odom_qc.translation() - t);
  T_qc.translation() = t;
  return T_qc;
}

Matrix6d edgeInformation(const Matrix6d& information, const Eigen::Isometry3d& T_qc) {
  Matrix6d M = Matrix6d::Zero();
  M.topLeftCorner<3, 3>() = T_qc.linear();
  M.bottomRightCorner<3, 3>() = T_qc.linear();
  return M * information * M.transpose();
}

Matrix6d rightPerturbationAdjoint(const Eigen::Isometry3d& T_c_k) {
  Matrix6d Ad = Matrix6d::Zero();
  const Eigen::Matrix3d R = T_c_k.linear().transpose();
  const Eigen::Vector3d t = T_c_k.translation();
  Eigen::Matrix3d skew;
  skew << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  Ad.topLeftCorner<3, 3>() = R;
  Ad.topRightCorner<3, 3>() = -R * skew;
  Ad.bottomRightCorner<3, 3>() = R;
  return Ad;
}

MovedEdge moveEdge(const Eigen::Isometry3d& T_qc, const Matrix6d& information, const Eigen::Isometry3d& T_c_k) {
  MovedEdge e;
  e.T_query_keyframe = T_qc * T_c_k;
  const Matrix6d Ad_inv = rightPerturbationAdjoint(T_c_k).inverse();  // H_k = Ad⁻ᵀ H_c Ad⁻¹
  e.information = Ad_inv.transpose() * information * Ad_inv;
  e.edge_information = edgeInformation(e.information, e.T_query_keyframe);
  return e;
}

double estimatedOverlap(const Keyframe& query, const Keyframe& other, const Eigen::Isometry3d& T_query_other,
                        double radius_m) {
  if (!query.cloud || !other.cloud || query.cloud->empty() || other.cloud->empty()) return 0.0;
  const double cell = radius_m;
  const auto keyOf = [cell](const Eigen::Vector3d& p) {
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(p.x() / cell)),
                                       static_cast<std::int64_t>(std::floor(p.y() / cell)),
                                       static_cast<std::int64_t>(std::floor(p.z() / cell))};
  };
  std::map<std::array<std::int64_t, 3>, std::vector<Eigen::Vector3d>> grid;
  for (const auto& p : other.cloud->xyz_m) {
    const Eigen::Vector3d q = T_query_other * p.cast<double>();
    grid[keyOf(q)].push_back(q);
  }
  std::size_t covered = 0;
  for (const auto& pf : query.cloud->xyz_m) {
    const Eigen::Vector3d p = pf.cast<double>();
    const auto k = keyOf(p);
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx)
      for (int dy = -1; dy <= 1 && !hit; ++dy)
        for (int dz = -1; dz <= 1 && !hit; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (const auto& q : it->second)
            if ((q - p).squaredNorm() <= cell * cell) {
              hit = true;
              break;
            }
        }
    covered += hit ? 1 : 0;
  }
  return static_cast<double>(covered) / static_cast<double>(query.cloud->size());
}

const Keyframe* reanchorTarget(const KeyframeMap& keyframes, const Keyframe& query, const Keyframe& candidate,
                               const Eigen::Isometry3d& T_qc, double reanchor_distance_m, double submap_distance_m) {
  const Keyframe* nearest = &candidate;
  double best_m = T_qc.translation().norm();
  for (auto k = keyframes.begin(); k != keyframes.end(); ++k) {
    const Keyframe& kf = *k->second;
    if (std::abs(kf.distance_travelled_m - candidate.distance_travelled_m) > reanchor_distance_m) continue;
    if (std::abs(query.distance_travelled_m - kf.distance_travelled_m) < submap_distance_m + 10.0) continue;
    const double d = (T_qc * candidate.T_world_base.inverse() * kf.T_world_base).translation().norm();
    if (d < best_m) {
      best_m = d;
      nearest = &kf;
    }
  }
  return nearest;
}

std::optional<Eigen::Isometry3d> estimatedPose(const std::map<StampNs, Eigen::Isometry3d>& estimates,
                                               const std::map<StampNs, const Keyframe*>& by_stamp, const Keyframe& kf) {
  auto it = estimates.upper_bound(kf.stamp_ns);
  if (it == estimates.begin()) return std::nullopt;
  --it;
  if (it->first == kf.stamp_ns) return it->second;
  const auto base = by_stamp.find(it->first);
  if (base == by_stamp.end()) return std::nullopt;
  return it->second * base->second->T_world_base.inverse() * kf.T_world_base;
}

const Keyframe* reanchorTargetFollowing(const KeyframeMap& keyframes, const Keyframe& query, const Keyframe& candidate,
                                        const Eigen::Isometry3d& T_qc, double reanchor_distance_m,
                                        double submap_distance_m, int max_steps) {
  const Keyframe* current = &candidate;
  for (int step = 0; step < max_steps; ++step) {
    const Eigen::Isometry3d T_q_current = T_qc * candidate.T_world_base.inverse() * current->T_world_base;
    const Keyframe* next =
        reanchorTarget(keyframes, query, *current, T_q_current, reanchor_distance_m, submap_distance_m);
    if (next == current) break;
    current = next;
  }
  return current;
}

FacingKeyframe facingKeyframe(const std::vector<std::shared_ptr<const Keyframe>>& submap, const Keyframe& query,
                              const Keyframe& candidate, const Eigen::Isometry3d& T_qc, double radius_m,
                              const std::vector<Eigen::Vector3d>& shifts, double target_separation_m,
                              double min_overlap, double max_separation_m, double min_separation_m) {
  const auto outside = [&](const Eigen::Isometry3d& T_q_k) {
    const double d = T_q_k.translation().norm();
    return (max_separation_m > 0.0 && d > max_separation_m) || (min_separation_m > 0.0 && d < min_separation_m);
  };
  // The least overlap over T_q_k and its shifts; stops early once `hopeless` says it cannot count.
  const auto leastOverlap = [&](const Keyframe& k, const Eigen::Isometry3d& T_q_k, auto hopeless) {
    double o = estimatedOverlap(query, k, T_q_k, radius_m);
    for (const auto& s : shifts) {
      if (hopeless(o)) break;
      o = std::min(o, estimatedOverlap(query, k, Eigen::Translation3d(s) * T_q_k, radius_m));
    }
    return o;
  };
  struct Placed {
    const Keyframe* keyframe;
    Eigen::Isometry3d T_q_k;
    double gap_m;  // |distance from the query - target_separation_m|
  };
  std::vector<Placed> placed;
  placed.reserve(submap.size());
  for (const auto& k : submap) {
    const Eigen::Isometry3d T_q_k = T_qc * candidate.T_world_base.inverse() * k->T_world_base;
    if (outside(T_q_k)) continue;
    placed.push_back({k.get(), T_q_k, std::abs(T_q_k.translation().norm() - target_separation_m)});
  }
  if (target_separation_m > 0.0) {
    // Nearest the target first; the first whose least overlap over the shifts reaches min_overlap.
    std::vector<const Placed*> order;
    order.reserve(placed.size());
    for (const Placed& p : placed) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(), [](const Placed* a, const Placed* b) { return a->gap_m < b->gap_m; });
    for (const Placed* p : order) {
      const double o = leastOverlap(*p->keyframe, p->T_q_k, [&](double v) { return v < min_overlap; });
      if (o >= min_overlap) return FacingKeyframe{p->keyframe, o};
    }
  }
  FacingKeyframe best;
  for (const Placed& p : placed) {
    // Stops once the keyframe cannot win any more.
    const double o = leastOverlap(*p.keyframe, p.T_q_k, [&](double v) { return v <= best.overlap; });
    if (o > best.overlap) {
      best.overlap = o;
      best.keyframe = p.keyframe;
    }
  }
  return best;
}

void RescaledOdometry::add(const Keyframe& kf) {
  if (measured_position_.count(kf.id)) return;
  const double k = std::isfinite(kf.velocity_scale) && kf.velocity_scale > 0.0 ? kf.velocity_scale : 1.0;
  const Eigen::Vector3d p = kf.T_world_base.translation();
  // The first keyframe's position is where the odometry started (a chain only takes differences).
  const Eigen::Vector3d measured =
      measured_position_.empty() ? p : Eigen::Vector3d(last_measured_ + k * (p - last_position_));
  measured_position_.emplace(kf.id, measured);
  last_position_ = p;
  last_measured_ = measured;
  newest_scale_ = k;
}

Eigen::Isometry3d RescaledOdometry::relative(const Keyframe& a, const Keyframe& b, double velocity_scale) const {
  Eigen::Isometry3d T_ab = a.T_world_base.inverse() * b.T_world_base;
  const auto ia = measured_position_.find(a.id), ib = measured_position_.find(b.id);
  if (ia == measured_position_.end() || ib == measured_position_.end() || !(velocity_scale > 0.0)) return T_ab;
  T_ab.translation() = a.T_world_base.linear().transpose() * ((ib->second - ia->second) / velocity_scale);
  return T_ab;
}

namespace {
// T_qc through loop a: the odometry from the query to a's query, a's pose, the odometry from a's
// candidate to the candidate (re-integrated with the newest scale with `rescaled`).
Eigen::Isometry3d chainedThrough(const AnchorLoop& a, const Keyframe& query, const Keyframe& candidate,
                                 const RescaledOdometry* rescaled) {
  if (rescaled) {
    const double k = rescaled->newestScale();
    return rescaled->relative(query, *a.query, k) * a.T_qc * rescaled->relative(*a.candidate, candidate, k);
  }
  return query.T_world_base.inverse() * a.query->T_world_base * a.T_qc * a.candidate->T_world_base.inverse() *
         candidate.T_world_base;
}
}  // namespace

LoopConsistency loopConsistency(const LoopConsistencyConfig& config, const std::vector<AnchorLoop>& recent,
                                const Keyframe& query, const Keyframe& candidate, const Eigen::Isometry3d& T_qc,
                                const std::vector<AnchorLoop>& contenders) {
  LoopConsistency r;
  if (!(config.window_m > 0.0)) return r;
  // 0: j is not of this query or beyond the window; 1: it agrees; -1: it does not.
  const auto agrees = [&](const AnchorLoop& j) {
    const double query_path_m = std::abs(query.distance_travelled_m - j.query->distance_travelled_m);
    if (j.query == &query || query_path_m > config.window_m) return 0;
    const double path_m = query_path_m + std::abs(candidate.distance_travelled_m - j.candidate->distance_travelled_m);
    const Eigen::Isometry3d predicted = chainedThrough(j, query, candidate, nullptr);
    return (predicted.translation() - T_qc.translation()).norm() <= config.tolerance_m + config.drift_per_m * path_m
               ? 1
               : -1;
  };
  for (const AnchorLoop& j : recent) {
    const int a = agrees(j);
    r.comparable += a != 0 ? 1 : 0;
    r.consistent += a > 0 ? 1 : 0;
  }
  for (std::size_t i = 0; i < contenders.size(); ++i)
    if (agrees(contenders[i]) > 0) r.supporting_contenders.push_back(i);
  const int support = r.consistent + static_cast<int>(r.supporting_contenders.size());
  const bool judged = r.comparable >= config.min_loops;
  r.passed = !judged || support >= r.comparable - r.consistent;
  r.decided_by_contenders = judged && r.passed && 2 * r.consistent < r.comparable;
  return r;
}

AnchoredPrior anchoredPrior(const std::vector<AnchorLoop>& anchors, const Keyframe& query, const Keyframe& candidate,
                            const RescaledOdometry* rescaled) {
  AnchoredPrior best;
  const AnchorLoop* nearest = nullptr;
  for (const AnchorLoop& a : anchors) {
    const double path_m = std::abs(query.distance_travelled_m - a.query->distance_travelled_m) +
                          std::abs(candidate.distance_travelled_m - a.candidate->distance_travelled_m);
    if (!nearest || path_m < best.path_m) {
      nearest = &a;
      best.path_m = path_m;
    }
  }
  if (!nearest) return best;
  best.found = true;
  best.T_qc = chainedThrough(*nearest, query, candidate, rescaled);
  return best;
}

std::vector<double> classifierFeatures(const Classifier& classifier, const std::map<std::string, double>& measures) {
  std::vector<double> x;
  for (const auto& name : classifier.featureNames()) {
    auto it = measures.find(name);
    if (it == measures.end()) {
      std::string have;
      for (const auto& [k, v] : measures) have += (have.empty() ? "" : ", ") + k;
      throw std::runtime_error("classifier feature '" + name + "' is not measured by this node; measured: " + have);
    }
    x.push_back(it->second);
  }
  return x;
}

}  // namespace rslam::loop
