// The surface-point keys shared by every plugin that fits CFEAR surface points (surface_radius_m,
// surface_voxel_factor, surface_min_points, surface_intensity_weighting), bound once onto a
// SurfacePointOptions member (rslam/param_binding.hpp). The defaults are the owner's options (the
// spinning odometry's r = 3 m, the 4D odometry's own).
//   surface::bindSurfaceParams(b, [](auto& o) -> auto& { return o.surface_; });
#pragma once
#include "rslam/param_binding.hpp"
#include "rslam/surface_points/surface_points.hpp"

namespace rslam::surface {

template <typename Owner, typename Get>
void bindSurfaceParams(ParamBinding<Owner>& b, Get get) {
  b.add(
       "surface_radius_m", [get](auto& o) -> auto& { return get(o).radius_m; }, "m",
       "Surface point neighbourhood radius r (CFEAR-3: 3 m).")
      .range(0.01, 1000.0);
  b.add(
       "surface_voxel_factor", [get](auto& o) -> auto& { return get(o).voxel_factor; }, "",
       "Surface point grid: voxel size r/f.")
      .range(0.1, 100.0);
  b.add(
       "surface_min_points", [get](auto& o) -> auto& { return get(o).min_points; }, "",
       "Neighbourhoods with fewer points give no surface point.")
      .range(3, 1e6);
  b.add(
      "surface_intensity_weighting", [get](auto& o) -> auto& { return get(o).intensity_weighting; }, "",
      "Weight points by max(power - the least power, 0) (spinning: z_min; 4D: surface_intensity_min); false: "
      "uniform weights.");
}

}  // namespace rslam::surface
