// The keyframe keys of every odometry (keyframe_distance_m, keyframe_rotation_deg), bound once
// onto a KeyframePolicy member (rslam/param_binding.hpp). The defaults are the owner's policy.
//   bindKeyframeParams(b, [](auto& o) -> auto& { return o.keyframe_policy_; });
#pragma once
#include "rslam/keyframes.hpp"
#include "rslam/param_binding.hpp"

namespace rslam {

template <typename Owner, typename Get>
void bindKeyframeParams(ParamBinding<Owner>& b, Get get) {
  b.add(
       "keyframe_distance_m", [get](auto& o) -> auto& { return get(o).min_distance_m; }, "m",
       "A new keyframe when the motion since the last exceeds this distance.")
      .range(0.0, 1e6);
  b.addAngle(
       "keyframe_rotation_deg", [get](auto& o) -> auto& { return get(o).min_rotation_rad; }, "... or this rotation.")
      .range(0.0, 180.0);
}

}  // namespace rslam
