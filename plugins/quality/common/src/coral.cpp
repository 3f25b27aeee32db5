#include "rslam/quality/coral.hpp"
#include <rslam/geometry.hpp>
#include <rslam/param_binding.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "kdtree.hpp"
#include "rslam/quality/entropy.hpp"

namespace rslam::quality {
namespace {

// Sums of one neighbourhood, relative to the query point: centring on the query keeps the
// second moments small and avoids the cancellation of Σpp' − n·mm' far from the origin.
template <int D>
struct Moments {
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;
  int n = 0;
  Vec sum = Vec::Zero();
  Mat outer = Mat::Zero();

  void add(const Vec& d) {
    ++n;
    sum += d;
    outer.noalias() += d * d.transpose();
  }
  Moments& operator+=(const Moments& o) {
    n += o.n;
    sum += o.sum;
    outer += o.outer;
    return *this;
  }
  // Unbiased covariance; n ≥ 2.
  Mat covariance() const {
    const Vec mean = sum / n;
    return (outer - static_cast<double>(n) * mean * mean.transpose()) / static_cast<double>(n - 1);
  }
};

// Fixed-radius neighbour search on a uniform grid of cells at least `radius` wide, so the
// neighbours of a point lie in its own and the adjacent cells. Points are sorted by a packed cell
// key (x, y[, z]) with the last axis in the lowest bits, so each occupied cell is a contiguous
// run of points and the 3 cells along the last axis are a contiguous run of cells, found by one
// binary search. Queries are processed cell by cell: the ≤ 9 searches for a neighbourhood are
// shared by all points of a cell. Compared with a k-d tree there is no tree to build and no
// backtracking: on 4000 points about 1.7× faster than nanoflann here (4.5 → 2.6 ms, benchmarks/quality).
template <int D>
class CellGrid {
 public:
  using Vec = Eigen::Matrix<double, D, 1>;
  using Cell = Eigen::Matrix<std::int64_t, D, 1>;
  struct Range {
    std::uint32_t begin;
    std::uint32_t end;
  };

  CellGrid(const PointVector<D>& points, double radius_m) {
    lo_ = Vec::Constant(std::numeric_limits<double>::infinity());
    Vec hi = -lo_;
    for (const auto& p : points) {
      lo_ = lo_.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // Cell coordinates must fit kBits per axis; a huge extent widens the cells (still correct,
    // only more candidates per query) instead of overflowing the key.
    const double extent = points.empty() ? 0.0 : (hi - lo_).maxCoeff();
    inv_cell_ = 1.0 / std::max(radius_m, extent / static_cast<double>(kMaxCell - 2));
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) keyed[i] = {key(cellOf(points[i])), static_cast<std::uint32_t>(i)};
    std::sort(keyed.begin(), keyed.end());
    index_.reserve(keyed.size());
    sorted_.reserve(keyed.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      if (k == 0 || keyed[k].first != keyed[k - 1].first) {
        cell_keys_.push_back(keyed[k].first);
        cell_begin_.push_back(static_cast<std::uint32_t>(k));
      }
      index_.push_back(keyed[k].second);
      sorted_.push_back(points[keyed[k].second]);
    }
    cell_begin_.push_back(static_cast<std::uint32_t>(keyed.size()));
  }

  std::size_t cellCount() const { return cell_keys_.size(); }
  Range cellPoints(std::size_t c) const { return {cell_begin_[c], cell_begin_[c + 1]}; }
  const PointVector<D>& sortedPoints() const { return sorted_; }
  std::uint32_t originalIndex(std::uint32_t sorted_index) const { return index_[sorted_index]; }

  // Point runs of the occupied cells adjacent to (and including) cell c: a superset of every
  // radius ball around a point of c.
  void neighbourRanges(std::size_t c, std::vector<Range>& out) const {
    out.clear();
    const Cell cell = cellOf(sorted_[cell_begin_[c]]);
    if constexpr (D == 2) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) addRun(cell(0) + dx, 0, cell(1), out);
    } else {
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy) addRun(cell(0) + dx, cell(1) + dy, cell(2), out);
    }
  }

 private:
  static constexpr int kBits = 21;
  static constexpr std::int64_t kMaxCell = std::int64_t{1} << kBits;

  Cell cellOf(const Vec& p) const {
    Cell c;
    for (int k = 0; k < D; ++k)
      c(k) =
          std::clamp(static_cast<std::int64_t>(std::floor((p(k) - lo_(k)) * inv_cell_)), std::int64_t{0}, kMaxCell - 1);
    return c;
  }
  static std::uint64_t key(const Cell& c) {
    std::uint64_t k = 0;
    for (int j = 0; j < D; ++j) k = (k << kBits) | static_cast<std::uint64_t>(c(j));
    return k;
  }
  // The occupied cells (a, b, last − 1 … last + 1) (for D = 2: (a, last ± 1)), merged into one
  // point range: consecutive cells in key order are consecutive in the sorted points.
  void addRun(std::int64_t a, std::int64_t b, std::int64_t last, std::vector<Range>& out) const {
    if (a < 0 || a >= kMaxCell || b < 0 || b >= kMaxCell) return;
    Cell from, to;
    if constexpr (D == 2) {
      from << a, std::max<std::int64_t>(last - 1, 0);
      to << a, std::min<std::int64_t>(last + 1, kMaxCell - 1);
    } else {
      from << a, b, std::max<std::int64_t>(last - 1, 0);
      to << a, b, std::min<std::int64_t>(last + 1, kMaxCell - 1);
    }
    const auto first = std::lower_bound(cell_keys_.begin(), cell_keys_.end(), key(from));
    const auto last_it = std::upper_bound(first, cell_keys_.end(), key(to));
    if (first == last_it) return;
    out.push_back({cell_begin_[static_cast<std::size_t>(first - cell_keys_.begin())],
                   cell_begin_[static_cast<std::size_t>(last_it - cell_keys_.begin())]});
  }

  Vec lo_;
  double inv_cell_ = 1.0;
  std::vector<std::uint64_t> cell_keys_;   // occupied cells, ascending
  std::vector<std::uint32_t> cell_begin_;  // first sorted point of each cell, plus the end
  std::vector<std::uint32_t> index_;       // sorted point → original index
  PointVector<D> sorted_;
};

QualityMeasures degenerate() {
  QualityMeasures m;
  m.values = {{"H_j", 0.0}, {"H_s", 0.0}, {"H_o", 0.0}};
  m.valid = false;
  return m;
}

template <int D>
double entropyOf(const Eigen::Matrix<double, D, D>& cov, double epsilon_m2) {
  // Closed form for the fixed sizes used here; the general helper handles the rest.
  const Eigen::Matrix<double, D, D> c = cov + epsilon_m2 * Eigen::Matrix<double, D, D>::Identity();
  const double det = c.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) return -std::numeric_limits<double>::infinity();
  constexpr double kTwoPiE = kTwoPi * 2.71828182845904523536;
  return 0.5 * (D * std::log(kTwoPiE) + std::log(det));
}

template <int D>
QualityMeasures coralImpl(const RadarCloud& source, const RadarCloud& target, const Eigen::Isometry3d& T,
                          const CoralOptions& o) {
  // Target points first, then the mapped source points: an index below n_t is a target point.
  // Non-finite points (a sensor's invalid returns) take no part and do not count.
  PointVector<D> points;
  points.reserve(target.size() + source.size());
  for (const auto& p : target.xyz_m)
    if (p.allFinite()) points.push_back(p.cast<double>().template head<D>());
  const std::size_t n_t = points.size();
  for (const auto& p : source.xyz_m)
    if (p.allFinite()) points.push_back((T * p.cast<double>()).template head<D>());
  if (n_t == 0 || points.size() == n_t) return degenerate();

  const CellGrid<D> grid(points, o.radius_m);
  const PointVector<D>& sorted = grid.sortedPoints();
  std::vector<std::uint8_t> is_target(sorted.size());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) is_target[k] = grid.originalIndex(k) < n_t;

  const double radius_sq = o.radius_m * o.radius_m;
  double sum_hs = 0.0;
  double sum_hj = 0.0;
  std::size_t valid = 0;
  std::vector<typename CellGrid<D>::Range> ranges;
  for (std::size_t c = 0; c < grid.cellCount(); ++c) {
    grid.neighbourRanges(c, ranges);
    const auto cell = grid.cellPoints(c);
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      const auto& q = sorted[i];
      Moments<D> own;
      Moments<D> other;
      for (const auto& r : ranges)
        for (std::uint32_t k = r.begin; k < r.end; ++k) {
          const Eigen::Matrix<double, D, 1> d = sorted[k] - q;
          if (d.squaredNorm() >= radius_sq) continue;
          (is_target[k] == is_target[i] ? own : other).add(d);
        }
      if (own.n < o.min_points || other.n < o.min_other_neighbours) continue;
      Moments<D> joint = own;
      joint += other;
      const double hs = entropyOf<D>(own.covariance(), o.epsilon_m2);
      const double hj = entropyOf<D>(joint.covariance(), o.epsilon_m2);
      if (!std::isfinite(hs) || !std::isfinite(hj)) continue;
      sum_hs += hs;
      sum_hj += hj;
      ++valid;
    }
  }
  if (valid == 0) return degenerate();

  QualityMeasures m;
  const double n_valid = static_cast<double>(valid);
  const double overlap = n_valid / static_cast<double>(points.size());
  m.values = {{"H_j", sum_hj / n_valid}, {"H_s", sum_hs / n_valid}, {"H_o", overlap}};
  m.valid = overlap >= o.min_overlap;
  return m;
}

}  // namespace

QualityMeasures evaluateCoral(const RadarCloud* source, const RadarCloud* target,
                              const Eigen::Isometry3d& T_target_source, const CoralOptions& options) {
  if (!source || !target || source->empty() || target->empty()) return degenerate();
  if (options.dimension == 2) return coralImpl<2>(*source, *target, T_target_source, options);
  if (options.dimension == 3) return coralImpl<3>(*source, *target, T_target_source, options);
  throw std::invalid_argument("CorAl: dimension must be 2 or 3, got " + std::to_string(options.dimension));
}

namespace {

// CorAl's parameters, bound once to CoralOptions (defaults: its initial values).
const ParamBinding<CoralOptions>& coralBinding() {
  static const ParamBinding<CoralOptions> bound = [] {
    ParamBinding<CoralOptions> b;
    b.add(
         "radius_m", [](auto& o) -> auto& { return o.radius_m; }, "m",
         "Neighbourhood radius (1.0 for radar, 0.3-0.5 for lidar).")
        .range(1e-3, 100.0);
    b.add(
         "min_points", [](auto& o) -> auto& { return o.min_points; }, "",
         "Points of a point's own cloud needed within the radius for a covariance.")
        .range(2, 1000);
    b.add(
         "min_other_neighbours", [](auto& o) -> auto& { return o.min_other_neighbours; }, "",
         "Neighbours from the other cloud needed for a point to count as overlapping.")
        .range(1, 1000);
    b.add(
         "epsilon", [](auto& o) -> auto& { return o.epsilon_m2; }, "m^2",
         "Added to the covariance diagonal before the entropy: a variance floor (~3 cm std) that keeps "
         "collinear/coplanar neighbourhoods finite; 0 disables it (singular neighbourhoods are then dropped).")
        .range(0.0, 1.0);
    b.add(
         "dimension", [](auto& o) -> auto& { return o.dimension; }, "",
         "2: entropies of x, y only (spinning radar); 3: x, y, z (4D radar).")
        .range(2, 3);
    b.add(
         "min_overlap", [](auto& o) -> auto& { return o.min_overlap; }, "",
         "Pairs whose overlap H_o is below this are flagged invalid.")
        .range(0.0, 1.0);
    return b;
  }();
  return bound;
}

}  // namespace

ParamSchema CoralQuality::schema() {
  ParamSchema s;
  coralBinding().declare(s);
  return s;
}

CoralOptions CoralQuality::optionsFrom(const Params& p) {
  CoralOptions o;
  coralBinding().readInto(p, o);
  if (o.dimension != 2 && o.dimension != 3)
    throw std::invalid_argument("quality.coral: dimension must be 2 or 3, got " + std::to_string(o.dimension));
  return o;
}

void CoralQuality::configure(const Params& params, Context&) { options_ = optionsFrom(params); }

QualityMeasures CoralQuality::evaluate(const AlignmentInput& source, const AlignmentInput& target,
                                       const Eigen::Isometry3d& T_target_source) const {
  return evaluateCoral(source.cloud.get(), target.cloud.get(), T_target_source, options_);
}

}  // namespace rslam::quality
