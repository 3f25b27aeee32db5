// descriptor.polar_fourier — a place descriptor that is invariant to yaw by construction.
//
// The submap's points (levelled, in the newest keyframe's base frame, as ScanContext builds them)
// are binned into a full-circle polar grid, rings × sectors. A yaw of the vehicle is a circular
// shift of every ring along the sectors, which changes only the phase of the ring's discrete
// Fourier transform along the azimuth: the magnitudes |F_r(k)| of the first `harmonics`
// frequencies are the descriptor (the rotation invariance of DiSCO, Xu et al., RA-L 2021, and
// FreSCo, Fan et al., 2022, without their learned / translation parts). So, unlike ScanContext:
//   - the distance needs no shift search: d = 1 − cosine(|F_q|, |F_c|) over rings × harmonics
//     (magnitudes are ≥ 0, so d ∈ [0, 1]);
//   - the yaw comes from the whole spectrum at once: the circular cross-correlation of the two
//     grids, c(s) = Σ_r Σ_j Q_r(j) C_r(j + s), is Σ_k Re(conj(F_q,k) F_c,k e^{+2πiks/S}) summed over
//     rings first, evaluated for every shift s and refined by a parabola through the peak, so the
//     yaw resolution is finer than one sector.
// The key (pre-filter) is each ring's mean, |F_r(0)| / S: yaw invariant, one value per ring.
// Yaw convention (rslam::Descriptor::Match): yaw of T_candidate_query.
#include <rslam/param_binding.hpp>
#include <rslam/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace {

using namespace rslam;

struct Options {
  int rings = 40;
  int sectors = 120;
  int harmonics = 16;
  double max_range_m = 80.0;
  std::string encoding = "sum_intensity";
  double intensity_divider = 1000.0;
  std::string intensity_field = "power_db";
};

// What compare() needs of a descriptor beyond its magnitudes: the complex spectrum (k = 0..S/2).
struct Spectrum {
  Eigen::MatrixXcd F;         // rings × (S/2 + 1)
  Eigen::VectorXf magnitude;  // rings × harmonics, flattened, unit norm (or zero)
};

class PolarFourier : public Descriptor {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    binding().declare(s);
    return s;
  }

  void configure(const Params& p, Context& /*context*/) override {
    binding().readInto(p, o_);
    if (o_.harmonics > o_.sectors / 2 + 1)
      throw std::invalid_argument("harmonics " + std::to_string(o_.harmonics) +
                                  " exceeds sectors/2 + 1 = " + std::to_string(o_.sectors / 2 + 1) +
                                  " (the distinct frequencies of " + std::to_string(o_.sectors) + " sectors)");
    const int S = o_.sectors, K = S / 2 + 1;
    // e^{-2πi k j / S}: forward DFT of a ring; the inverse twiddles are the conjugates.
    twiddle_.resize(K, S);
    for (int k = 0; k < K; ++k)
      for (int j = 0; j < S; ++j) twiddle_(k, j) = std::polar(1.0, -kTwoPi * k * j / S);
  }

  PlaceDescriptor compute(const std::vector<std::shared_ptr<const Keyframe>>& submap) const override {
    if (twiddle_.size() == 0) throw std::logic_error("descriptor.polar_fourier: compute() before configure()");
    if (submap.empty() || !submap.back())
      throw std::invalid_argument("descriptor.polar_fourier: the submap needs at least one keyframe (newest last)");
    const Keyframe& newest = *submap.back();
    const int R = o_.rings, S = o_.sectors;
    Eigen::MatrixXf cells = Eigen::MatrixXf::Zero(R, S);
    Eigen::MatrixXf count = Eigen::MatrixXf::Zero(R, S);
    const Eigen::Isometry3d T_newest_world = newest.T_world_base.inverse();
    Eigen::Isometry3d L = Eigen::Isometry3d::Identity();
    L.linear() = newest.levelling.normalized().toRotationMatrix();
    const bool sum = o_.encoding == "sum_intensity", occupancy = o_.encoding == "occupancy";
    for (const auto& kf : submap) {
      if (!kf || !kf->cloud) continue;
      const RadarCloud& cloud = *kf->cloud;
      const std::vector<float>* values = &cloud.power_db;
      if (o_.intensity_field != "power_db") {
        auto it = cloud.extra.find(o_.intensity_field);
        if (it == cloud.extra.end())
          throw std::invalid_argument("descriptor.polar_fourier: keyframe " + std::to_string(kf->id) +
                                      " has no point field '" + o_.intensity_field + "' (intensity_field)");
        values = &it->second;
      }
      if (values->size() != cloud.size())
        throw std::invalid_argument("descriptor.polar_fourier: keyframe " + std::to_string(kf->id) + ": " +
                                    std::to_string(values->size()) + " intensities for " +
                                    std::to_string(cloud.size()) + " points");
      const Eigen::Isometry3d T = L * T_newest_world * kf->T_world_base;
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3d p = T * cloud.xyz_m[i].cast<double>();
        if (!p.allFinite()) continue;
        const double range = std::hypot(p.x(), p.y());
        if (!(range < o_.max_range_m)) continue;
        const int r = std::min(R - 1, static_cast<int>(range / o_.max_range_m * R));
        double a = std::atan2(p.y(), p.x());
        if (a < 0.0) a += kTwoPi;
        const int s = std::min(S - 1, static_cast<int>(a / kTwoPi * S));
        float& c = cells(r, s);
        if (sum) {
          const float v = (*values)[i];
          if (std::isfinite(v)) c += v / static_cast<float>(o_.intensity_divider);
        } else if (occupancy) {
          count(r, s) += 1.0f;
        } else {
          c = std::max(c, static_cast<float>(p.z() + 10.0));
        }
      }
    }
    if (occupancy) cells = count.array().log1p().matrix();

    auto spec = std::make_shared<Spectrum>();
    spectrumOfCells(cells, *spec);

    PlaceDescriptor d;
    d.keyframe_id = newest.id;
    d.stamp_ns = newest.stamp_ns;
    d.key = (spec->F.col(0).real() / S).cast<float>();
    d.cells = std::move(cells);
    d.prepared = spec;
    d.prepared_by = this;
    return d;
  }

  Match compare(const PlaceDescriptor& query, const PlaceDescriptor& candidate) const override {
    Spectrum qs, cs;
    const Spectrum& q = spectrumOf(query, qs);
    const Spectrum& c = spectrumOf(candidate, cs);
    Match m;
    if (q.magnitude.squaredNorm() == 0.0f || c.magnitude.squaredNorm() == 0.0f) return m;  // distance 1
    m.distance = std::clamp(1.0 - static_cast<double>(q.magnitude.dot(c.magnitude)), 0.0, 1.0);
    // Cross-power spectrum summed over rings; correlation at every shift s (candidate column j + s
    // pairs with query column j: the query's points appear s sectors further counter-clockwise in
    // the candidate, i.e. yaw of T_candidate_query = s · sector width).
    const int S = o_.sectors, K = S / 2 + 1;
    const Eigen::VectorXcd P = (q.F.conjugate().cwiseProduct(c.F)).colwise().sum().transpose();
    std::vector<double> corr(static_cast<std::size_t>(S));
    for (int s = 0; s < S; ++s) {
      double v = 0.0;
      for (int k = 0; k < K; ++k) {
        // Real signal: the frequencies k and S − k are conjugates; count the pair once, twice.
        const double w = (k == 0 || 2 * k == S) ? 1.0 : 2.0;
        v += w * (P(k) * std::conj(twiddle_(k, s))).real();
      }
      corr[static_cast<std::size_t>(s)] = v;
    }
    const int best = static_cast<int>(std::max_element(corr.begin(), corr.end()) - corr.begin());
    const double ym = corr[static_cast<std::size_t>((best + S - 1) % S)], y0 = corr[static_cast<std::size_t>(best)],
                 yp = corr[static_cast<std::size_t>((best + 1) % S)];
    const double denom = ym - 2.0 * y0 + yp;
    const double frac = denom < 0.0 ? std::clamp(0.5 * (ym - yp) / denom, -0.5, 0.5) : 0.0;
    double yaw = (best + frac) * kTwoPi / S;
    if (yaw > kTwoPi / 2) yaw -= kTwoPi;
    m.yaw_rad = yaw;
    return m;
  }

 private:
  // Every parameter, bound once to Options (defaults: its initial values).
  static const ParamBinding<Options>& binding() {
    static const ParamBinding<Options> bound = [] {
      ParamBinding<Options> b;
      b.add(
           "rings", [](auto& o) -> auto& { return o.rings; }, "", "Range bins of the polar grid.")
          .range(1, 1000);
      b.add(
           "sectors", [](auto& o) -> auto& { return o.sectors; }, "",
           "Azimuth bins over 360 deg (the yaw is estimated below one sector).")
          .range(4, 3600);
      b.add(
           "harmonics", [](auto& o) -> auto& { return o.harmonics; }, "",
           "Fourier magnitudes per ring kept in the descriptor (k = 0 .. harmonics-1; at most sectors/2 + 1). Low "
           "frequencies are the coarse layout around the vehicle, robust to a few metres of offset.")
          .range(1, 1801);
      b.add(
           "max_range_m", [](auto& o) -> auto& { return o.max_range_m; }, "m",
           "Points farther than this (planar range) are ignored.")
          .range(0.1, 1000.0);
      b.addChoice(
          "encoding", [](auto& o) -> auto& { return o.encoding; },
          std::vector<std::pair<std::string, std::string>>{
              {"sum_intensity", "sum_intensity"}, {"occupancy", "occupancy"}, {"max_height", "max_height"}},
          "Cell value: sum_intensity = sum of intensity / intensity_divider (as TBV's ScanContext); occupancy = "
          "log(1 + points in the cell); max_height = highest point above the sensor + 10 m (0 when empty).");
      b.add(
           "intensity_divider", [](auto& o) -> auto& { return o.intensity_divider; }, "", "Divider of sum_intensity.")
          .min(1e-12);
      b.add(
          "intensity_field", [](auto& o) -> auto& { return o.intensity_field; }, "",
          "Per-point intensity: power_db or the name of an extra cloud field such as snr_db.");
      return b;
    }();
    return bound;
  }

  // The spectrum attached by this object's compute(), or rebuilt from the cells.
  const Spectrum& spectrumOf(const PlaceDescriptor& d, Spectrum& storage) const {
    if (d.prepared && d.prepared_by == this) return *std::static_pointer_cast<const Spectrum>(d.prepared);
    if (d.cells.rows() != o_.rings || d.cells.cols() != o_.sectors)
      throw std::invalid_argument("descriptor.polar_fourier: a descriptor of " + std::to_string(d.cells.rows()) + "x" +
                                  std::to_string(d.cells.cols()) + " cells, configured for " +
                                  std::to_string(o_.rings) + "x" + std::to_string(o_.sectors));
    spectrumOfCells(d.cells, storage);
    return storage;
  }

  // F(r, k) = Σ_j cells(r, j) e^{-2πikj/S} for k = 0..S/2, and the unit-norm magnitudes of the
  // first `harmonics` frequencies of every ring.
  void spectrumOfCells(const Eigen::MatrixXf& cells, Spectrum& out) const {
    out.F = cells.cast<double>() * twiddle_.transpose();
    out.magnitude.resize(o_.rings * o_.harmonics);
    for (int r = 0; r < o_.rings; ++r)
      for (int k = 0; k < o_.harmonics; ++k)
        out.magnitude(r * o_.harmonics + k) = static_cast<float>(std::abs(out.F(r, k)));
    const float n = out.magnitude.norm();
    if (n > 0.0f) out.magnitude /= n;
  }

  Options o_;
  Eigen::MatrixXcd twiddle_;  // (S/2 + 1) × S
};

}  // namespace

RSLAM_PLUGIN(PolarFourier, "descriptor.polar_fourier", "1.0.0",
             "Yaw-invariant polar descriptor: per-ring Fourier magnitudes, yaw from the cross-power spectrum.")
