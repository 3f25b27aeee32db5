#include "rslam/scancontext/params.hpp"

namespace rslam::scancontext {

void addDescriptorParams(ParamSchema& s) {
  const DescriptorConfig d;
  s.add("rings", d.rings, "", "Range bins of the descriptor (TBV 40, original ScanContext 20).").range(1, 1000);
  s.add("sectors", d.sectors, "", "Azimuth bins over the encoded span (TBV 120, original 60).").range(2, 3600);
  s.add("max_range_m", d.max_range_m, "m", "Points farther than this (planar range) are ignored.").range(0.1, 1000.0);
  s.add("encoding", toString(d.encoding), "",
        "Cell value: sum_intensity = Σ intensity / intensity_divider (TBV), z_max = max height + "
        "sensor_height_m (original), p_max = max intensity (Zhang 2023).")
      .choices({"sum_intensity", "z_max", "p_max"});
  s.add("intensity_divider", d.intensity_divider, "", "Divider of sum_intensity (TBV's balancing weight 1000).")
      .min(1e-12);
  s.add("intensity_field", d.intensity_field, "",
        "Per-point intensity: power_db or the name of an extra cloud field such as snr_db.");
  s.add("sensor_height_m", d.sensor_height_m, "m", "Added to z by z_max so that heights are positive.");
  s.add("empty_value", static_cast<double>(d.empty_value), "",
        "Value of cells without points: -1 as the TBV paper states, 0 as TBV's code ran.");
  s.add("fov_only", d.fov_only, "",
        "Encode only the sensor's azimuth FoV (narrower sectors, no wrap-around) instead of the full 360°.");
  s.add("fov_deg", 113.0, "deg", "Azimuth FoV used when fov_only (113° = ±56.5°).").range(1.0, 360.0);
  s.add("search_radius_sectors", d.search_radius_sectors, "",
        "Column shifts searched around the sector-key alignment (TBV 6, original 3 = ratio 0.1 of 60).")
      .range(0, 3600);
  s.add("exhaustive", d.exhaustive, "", "Search every column shift instead (slower, immune to a wrong coarse shift).");
  s.add("augmentation_offsets_m", std::vector<double>{}, "m",
        "Lateral origin offsets of extra query descriptors (computeQueries) (spinning radar, TBV: [0, -2, 2, -4, 4]); "
        "empty = off.");
}

DescriptorConfig descriptorConfigFromParams(const Params& p) {
  DescriptorConfig d;
  d.rings = p.getInt("rings");
  d.sectors = p.getInt("sectors");
  d.max_range_m = p.getDouble("max_range_m");
  d.encoding = encodingFromString(p.getString("encoding"));
  d.intensity_divider = p.getDouble("intensity_divider");
  d.intensity_field = p.getString("intensity_field");
  d.sensor_height_m = p.getDouble("sensor_height_m");
  d.empty_value = static_cast<float>(p.getDouble("empty_value"));
  d.fov_only = p.getBool("fov_only");
  d.fov_deg = p.getDouble("fov_deg");
  d.search_radius_sectors = p.getInt("search_radius_sectors");
  d.exhaustive = p.getBool("exhaustive");
  d.augmentation_offsets_m = p.get<std::vector<double>>("augmentation_offsets_m");
  d.validate();
  return d;
}

}  // namespace rslam::scancontext
