// PointCloud2 decoder (decodeCloud). The input is a small header followed by the point data:
//   u32 height, u32 width, u32 point_step, u32 row_step, u8 flags (bit 0: big-endian, bit 1:
//   TI mapping velocity/intensity instead of doppler/power, bit 2: non-identity transform),
//   u8 field count, then per field: u8 name index, u32 offset, u8 datatype, u32 count;
//   the rest is data.
// Names come from a fixed list (the mapped names plus extras) so that mutations reach the decoding
// loop instead of failing the name lookup. The header is the layout an attacker controls in a
// bag; make_seeds writes valid clouds in this format.
#include <fuzzer/FuzzedDataProvider.h>
#include <rslam/bagio/cloud_codec.hpp>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kNames[] = {"x", "y", "z", "doppler", "power", "range", "intensity", "velocity", "rgb", ""};
  FuzzedDataProvider in(data, size);
  rslam::bagio::CloudView view;
  view.stamp_ns = 1;
  view.frame_id = "radar";
  view.height = in.ConsumeIntegral<std::uint32_t>();
  view.width = in.ConsumeIntegral<std::uint32_t>();
  view.point_step = in.ConsumeIntegral<std::uint32_t>();
  view.row_step = in.ConsumeIntegral<std::uint32_t>();
  const auto flags = in.ConsumeIntegral<std::uint8_t>();
  view.is_bigendian = flags & 1;
  const auto n_fields = in.ConsumeIntegral<std::uint8_t>();
  for (unsigned k = 0; k < n_fields && in.remaining_bytes() > 0; ++k) {
    rslam::bagio::FieldDesc f;
    f.name = kNames[in.ConsumeIntegral<std::uint8_t>() % (sizeof(kNames) / sizeof(kNames[0]))];
    f.offset = in.ConsumeIntegral<std::uint32_t>();
    f.datatype = in.ConsumeIntegral<std::uint8_t>();
    f.count = in.ConsumeIntegral<std::uint32_t>();
    view.fields.push_back(f);
  }
  const std::vector<std::uint8_t> bytes = in.ConsumeRemainingBytes<std::uint8_t>();
  view.data = bytes.data();
  view.data_size = bytes.size();

  rslam::bagio::DecodeOptions options;
  if (flags & 2) {
    options.fields.doppler = "velocity";
    options.fields.power = "intensity";
  }
  if (flags & 4) {
    options.T_base_sensor.translate(Eigen::Vector3d(0.1, -0.2, 0.3));
    options.T_base_sensor.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
    options.doppler_sign = -1.0;
  }
  try {
    rslam::bagio::DecodeStats stats;
    const rslam::RadarCloud cloud = rslam::bagio::decodeCloud(view, options, &stats);
    // Every point is either decoded or counted as dropped.
    if (cloud.size() + stats.nonfinite_dropped != static_cast<std::size_t>(view.width) * view.height) __builtin_trap();
  } catch (const std::runtime_error&) {}
  return 0;
}
