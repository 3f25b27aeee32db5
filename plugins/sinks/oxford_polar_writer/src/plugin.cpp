// sink.oxford_polar_writer — polar scans and ground truth into an Oxford Radar RobotCar dataset
// folder: radar/<stamp_us>.png per scan (the 11-byte row metadata, power rounded to uint8),
// radar.timestamps, and at the end gt/radar_odometry.csv (relative poses between consecutive
// scans, Oxford axes by default) plus gt/ground_truth.tum (absolute, rslam axes), both from the
// ground truth interpolated at the scan stamps. source.oxford_polar reads the folder back.
#include <rslam/param_binding.hpp>
#include <rslam/sdk.hpp>

#include <memory>

#include "rslam/oxford/polar_png.hpp"

namespace {

using namespace rslam;

// Every parameter, bound once: the defaults are these initial values.
struct Options {
  std::string folder;
  oxford::PolarFormat format;  // encoder_size, counter_clockwise
  oxford::GroundTruthAxes ground_truth_axes = oxford::GroundTruthAxes::ForwardRightDown;
  int png_compression = 1;
};

class OxfordPolarWriter : public Sink {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    const Options defaults;
    binding().declare(s, defaults);
    return s;
  }

  void configure(const Params& p, Context& ctx) override {
    ctx_ = &ctx;
    Options o;
    binding().readInto(p, o);
    if (o.folder.empty()) throw std::invalid_argument("'folder' is required (the dataset folder to write)");
    axes_ = o.ground_truth_axes;
    writer_ = std::make_unique<oxford::FolderWriter>(ctx.resolvePath(o.folder), o.format, o.png_compression);
    if (writer_->removedStaleScans() > 0)
      ctx.log(LogLevel::Info, "removed " + std::to_string(writer_->removedStaleScans()) +
                                  " polar PNGs of an earlier sequence from '" + writer_->folder() + "/radar'");
  }

  std::vector<PortSpec> inputs() const override {
    return {{"polar", DataKind::PolarScan, "polar scans (power in 0-255 image units)"},
            {"ground_truth", DataKind::GroundTruth, "ground-truth poses, interpolated at the scan stamps", true}};
  }

  void process(std::size_t port, const Message& msg, Emitter&) override {
    if (port == 0) {
      const PolarScan& scan = *msg.get<PolarScan>();
      if (resolution_m_ == 0.0) resolution_m_ = scan.range_resolution_m;
      if (writer_->write(scan)) {
        ctx_->count("scans");
      } else {
        ctx_->count("dropped_duplicate_stamp");
        ctx_->log(LogLevel::Warn, "a scan within 1 us of the previous one is not written (file names are us stamps)");
      }
    } else {
      ground_truth_.push_back(*msg.get<GroundTruthPose>());
    }
  }

  void finish(Emitter&) override {
    const auto s = writer_->finish(std::move(ground_truth_), axes_);
    ctx_->count("ground_truth_poses", static_cast<double>(s.ground_truth_poses));
    if (s.scans_without_ground_truth > 0 && s.ground_truth_poses > 0)
      ctx_->count("scans_without_ground_truth", static_cast<double>(s.scans_without_ground_truth));
    ctx_->log(LogLevel::Info, "wrote " + std::to_string(s.scans) + " polar PNGs and " +
                                  std::to_string(s.ground_truth_poses) + " ground-truth poses to '" +
                                  writer_->folder() +
                                  "'; read it with range_resolution_m: " + std::to_string(resolution_m_));
  }

 private:
  static const ParamBinding<Options>& binding() {
    static const ParamBinding<Options> bound = [] {
      ParamBinding<Options> b;
      b.add(
          "folder", [](auto& o) -> auto& { return o.folder; }, "path",
          "Dataset folder to write (radar/, radar.timestamps, gt/); <timestamp_us>.png files already in radar/ are "
          "deleted first.");
      b.add(
           "encoder_size", [](auto& o) -> auto& { return o.format.encoder_size; }, "",
           "Encoder ticks per revolution written in each row.")
          .range(1, 65536);
      b.add(
          "counter_clockwise", [](auto& o) -> auto& { return o.format.counter_clockwise; }, "",
          "Write the encoder angle of a counter-clockwise radar (the reader's parameter of the same name).");
      b.addChoice(
          "ground_truth_axes", [](auto& o) -> auto& { return o.ground_truth_axes; },
          std::vector<std::pair<std::string, oxford::GroundTruthAxes>>{
              {"x_forward_y_right_z_down", oxford::GroundTruthAxes::ForwardRightDown},
              {"x_forward_y_left_z_up", oxford::GroundTruthAxes::ForwardLeftUp}},
          "Axes of the radar_odometry.csv poses: Oxford's x forward, y right, z down, or x forward, y left, z up.");
      b.add(
           "png_compression", [](auto& o) -> auto& { return o.png_compression; }, "",
           "zlib level of the PNGs: 0 none, 1 fast (default), 9 smallest.")
          .range(0, 9);
      return b;
    }();
    return bound;
  }

  Context* ctx_ = nullptr;
  std::unique_ptr<oxford::FolderWriter> writer_;
  oxford::GroundTruthAxes axes_ = oxford::GroundTruthAxes::ForwardRightDown;
  std::vector<GroundTruthPose> ground_truth_;
  double resolution_m_ = 0.0;
};

}  // namespace

RSLAM_PLUGIN(
    OxfordPolarWriter, "sink.oxford_polar_writer", "1.0.0",
    "Writes polar scans and ground truth as an Oxford Radar RobotCar folder (radar/*.png, radar.timestamps, gt/)")
