// source.oxford_polar: an Oxford Radar RobotCar dataset folder (radar/<stamp_us>.png, optional
// radar.timestamps, optional gt/radar_odometry.csv) as a stream of PolarScan messages on `polar`
// and ground-truth poses on `ground_truth`, in non-decreasing stamp order. The file format lives
// in polar_png.hpp; this class maps parameters to it, picks the time window, reads one PNG per
// next() and reports counters.
//
// Damaged data. Scans are sorted by their file-name stamp; PNGs with the same stamp are dropped
// but the first (`dropped_duplicate_stamp`). Rows whose valid flag is not 255 are dropped
// (`dropped_invalid_rows`, with a warning); a scan with no valid row is skipped (`dropped_empty_scans`).
// More invalid rows than max_invalid_row_fraction of all rows read is an error: a folder of
// mostly invalid rows (a dead sensor, a wrong export) otherwise runs on and gives a wrong trajectory. A PNG
// whose width differs from the first scan's is an error naming the file and both widths: the
// range bins would silently change meaning.
#pragma once
#include <rslam/sdk.hpp>

#include <cstddef>
#include <vector>

#include "rslam/oxford/polar_png.hpp"

namespace rslam::oxford {

class OxfordPolarSource : public Source {
 public:
  enum Port : std::size_t { kPolarPort = 0, kGroundTruthPort = 1 };

  static ParamSchema schema();
  void configure(const Params& params, Context& context) override;
  std::vector<PortSpec> outputs() const override;
  bool next(Emitter& out) override;
  double progress() const override;

  // The scans that will be read (after the window, max_scans and the radar.timestamps flags).
  const std::vector<ScanFile>& scans() const { return scans_; }
  const std::vector<StampedPose>& groundTruth() const { return ground_truth_; }

 private:
  void report();
  // Throws when the invalid rows so far exceed max_invalid_row_fraction (see above).
  void checkInvalidRows(bool at_end) const;

  Context* ctx_ = nullptr;
  PolarFormat format_;
  std::vector<ScanFile> scans_;
  std::vector<StampedPose> ground_truth_;  // within the scans' span, sorted
  std::size_t next_scan_ = 0;
  std::size_t next_gt_ = 0;
  int width_ = 0;  // of the first scan read
  std::size_t emitted_scans_ = 0;
  std::size_t rows_read_ = 0, invalid_rows_ = 0, scans_read_ = 0;  // every PNG read, valid or not
  double max_invalid_row_fraction_ = 1.0;
  bool reported_ = false;
};

}  // namespace rslam::oxford
