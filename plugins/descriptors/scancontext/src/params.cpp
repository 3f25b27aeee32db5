#include "rslam/scancontext/params.hpp"

#include <rslam/param_binding.hpp>

namespace rslam::scancontext {

namespace {

// The descriptor's parameters, bound once to DescriptorConfig (defaults: its initial values).
const ParamBinding<DescriptorConfig>& descriptorBinding() {
  static const ParamBinding<DescriptorConfig> bound = [] {
    ParamBinding<DescriptorConfig> b;
    b.add(
         "rings", [](auto& d) -> auto& { return d.rings; }, "",
         "Range bins of the descriptor (TBV 40, original ScanContext 20).")
        .range(1, 1000);
    b.add(
         "sectors", [](auto& d) -> auto& { return d.sectors; }, "",
         "Azimuth bins over the encoded span (TBV 120, original 60).")
        .range(2, 3600);
    b.add(
         "max_range_m", [](auto& d) -> auto& { return d.max_range_m; }, "m",
         "Points farther than this (planar range) are ignored.")
        .range(0.1, 1000.0);
    b.addChoice(
        "encoding", [](auto& d) -> auto& { return d.encoding; },
        std::vector<std::pair<std::string, Encoding>>{{toString(Encoding::SumIntensity), Encoding::SumIntensity},
                                                      {toString(Encoding::ZMax), Encoding::ZMax},
                                                      {toString(Encoding::PMax), Encoding::PMax}},
        "Cell value: sum_intensity = Σ intensity / intensity_divider (TBV), z_max = max height + "
        "sensor_height_m (original), p_max = max intensity (Zhang 2023).");
    b.add(
         "intensity_divider", [](auto& d) -> auto& { return d.intensity_divider; }, "",
         "Divider of sum_intensity (TBV's balancing weight 1000).")
        .min(1e-12);
    b.add(
        "intensity_field", [](auto& d) -> auto& { return d.intensity_field; }, "",
        "Per-point intensity: power_db or the name of an extra cloud field such as snr_db.");
    b.add(
        "sensor_height_m", [](auto& d) -> auto& { return d.sensor_height_m; }, "m",
        "Added to z by z_max so that heights are positive.");
    b.add(
        "empty_value", [](auto& d) -> auto& { return d.empty_value; }, "",
        "Value of cells without points: -1 as the TBV paper states, 0 as TBV's code ran.");
    b.add(
        "fov_only", [](auto& d) -> auto& { return d.fov_only; }, "",
        "Encode only the sensor's azimuth FoV (narrower sectors, no wrap-around) instead of the full 360°.");
    b.add(
         "fov_deg", [](auto& d) -> auto& { return d.fov_deg; }, "deg",
         "Azimuth FoV used when fov_only (113° = ±56.5°).")
        .range(1.0, 360.0);
    b.add(
         "search_radius_sectors", [](auto& d) -> auto& { return d.search_radius_sectors; }, "",
         "Column shifts searched around the sector-key alignment (TBV 6, original 3 = ratio 0.1 of 60).")
        .range(0, 3600);
    b.add(
        "exhaustive", [](auto& d) -> auto& { return d.exhaustive; }, "",
        "Search every column shift instead (slower, immune to a wrong coarse shift).");
    b.add(
        "augmentation_offsets_m", [](auto& d) -> auto& { return d.augmentation_offsets_m; }, "m",
        "Lateral origin offsets of extra query descriptors (computeQueries) (spinning radar, TBV: [0, -2, 2, -4, "
        "4]); empty = off.");
    return b;
  }();
  return bound;
}

}  // namespace

void addDescriptorParams(ParamSchema& s) { descriptorBinding().declare(s); }

DescriptorConfig descriptorConfigFromParams(const Params& p) {
  DescriptorConfig d;
  descriptorBinding().readInto(p, d);
  d.validate();
  return d;
}

}  // namespace rslam::scancontext
