// Forest (and the small forest-like test world): a closed loop through uneven ground with tree
// trunks, rocks and undergrowth, driven `laps` times in the same direction.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "world_common.hpp"

namespace rslam::sim::detail {
namespace {

// Exact nearest distance to densely sampled route points, for clearance checks (a few metres).
class RouteIndex {
 public:
  RouteIndex(const std::vector<Eigen::Vector3d>& pts, double cell_m) : cell_(cell_m) {
    for (const auto& p : pts) cells_[key(p.x(), p.y())].push_back(p.head<2>());
  }
  double distance(double x, double y) const {
    double best = std::numeric_limits<double>::infinity();
    const auto cx = static_cast<std::int64_t>(std::floor(x / cell_)),
               cy = static_cast<std::int64_t>(std::floor(y / cell_));
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(pack(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const auto& q : it->second) best = std::min(best, (q - Eigen::Vector2d(x, y)).norm());
      }
    return best;  // infinity when farther than one cell
  }

 private:
  static std::uint64_t pack(std::int64_t a, std::int64_t b) {
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xffffffffULL);
  }
  std::uint64_t key(double x, double y) const {
    return pack(static_cast<std::int64_t>(std::floor(x / cell_)), static_cast<std::int64_t>(std::floor(y / cell_)));
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> cells_;
};

// Coarse distance-to-route raster, used to decide where geometry is worth generating.
struct DistanceGrid {
  double x0 = 0, y0 = 0, cell = 2.0;
  int nx = 0, ny = 0;
  std::vector<float> d;
  float at(double x, double y) const {
    const int i = static_cast<int>((x - x0) / cell), j = static_cast<int>((y - y0) / cell);
    if (i < 0 || j < 0 || i >= nx || j >= ny) return std::numeric_limits<float>::infinity();
    return d[static_cast<std::size_t>(j) * nx + i];
  }
};

DistanceGrid makeDistanceGrid(const std::vector<Eigen::Vector3d>& loop, double extent_m, double cell_m) {
  DistanceGrid g;
  g.cell = cell_m;
  double xmin = 1e18, xmax = -1e18, ymin = 1e18, ymax = -1e18;
  for (const auto& p : loop) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  g.x0 = xmin - extent_m - 2 * cell_m;
  g.y0 = ymin - extent_m - 2 * cell_m;
  g.nx = static_cast<int>((xmax - xmin + 2 * extent_m) / cell_m) + 5;
  g.ny = static_cast<int>((ymax - ymin + 2 * extent_m) / cell_m) + 5;
  g.d.assign(static_cast<std::size_t>(g.nx) * g.ny, std::numeric_limits<float>::infinity());
  const auto brush = resamplePolyline(loop, cell_m);
  const int r = static_cast<int>(std::ceil(extent_m / cell_m)) + 1;
  for (const auto& p : brush) {
    const int ci = static_cast<int>((p.x() - g.x0) / cell_m), cj = static_cast<int>((p.y() - g.y0) / cell_m);
    for (int j = std::max(0, cj - r); j <= std::min(g.ny - 1, cj + r); ++j)
      for (int i = std::max(0, ci - r); i <= std::min(g.nx - 1, ci + r); ++i) {
        const double cx = g.x0 + (i + 0.5) * cell_m, cy = g.y0 + (j + 0.5) * cell_m;
        const float dist = static_cast<float>(std::hypot(cx - p.x(), cy - p.y()));
        float& slot = g.d[static_cast<std::size_t>(j) * g.nx + i];
        slot = std::min(slot, dist);
      }
  }
  return g;
}

// A smooth closed curve r(θ) = R (1 + Σ a_k cos(kθ + φ_k)) with the requested perimeter.
std::vector<Eigen::Vector3d> makeLoop(double perimeter_m, bool small, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  struct Harmonic {
    int k;
    double a, phi;
  };
  std::vector<Harmonic> hs;
  auto harmonic = [&](int k, double lo, double hi) {
    const double a = std::uniform_real_distribution<double>(lo, hi)(rng);
    hs.push_back(Harmonic{k, a, phase(rng)});
  };
  if (small) {
    harmonic(2, 0.05, 0.12);
    harmonic(3, 0.01, 0.03);
  } else {
    harmonic(2, 0.10, 0.20);
    harmonic(3, 0.03, 0.07);
    harmonic(5, 0.01, 0.02);
  }
  const int n = 8192;
  std::vector<Eigen::Vector3d> unit;
  unit.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double th = 2.0 * kPi * i / n;
    double r = 1.0;
    for (const auto& h : hs) r += h.a * std::cos(h.k * th + h.phi);
    unit.emplace_back(r * std::cos(th), r * std::sin(th), 0.0);
  }
  const double scale = perimeter_m / polylineLength(unit);
  for (auto& p : unit) p *= scale;
  // Start on the curve, heading along it; shift so the start is the local origin.
  const Eigen::Vector3d start = unit.front();
  for (auto& p : unit) p -= start;
  return resamplePolyline(unit, 0.25);
}

// Ground height field, only where the radar can see it from the route.
void addGround(World& w, const WorldConfig& cfg, const DistanceGrid& dist, double extent, std::uint64_t seed) {
  const double c = cfg.ground_cell_m;
  const int nx = static_cast<int>(dist.nx * dist.cell / c), ny = static_cast<int>(dist.ny * dist.cell / c);
  std::vector<int> vid(static_cast<std::size_t>(nx + 1) * (ny + 1), -1);
  const std::uint64_t rough_seed = streamSeed(seed, "forest.ground_rough");
  auto vertex = [&](int i, int j) {
    int& v = vid[static_cast<std::size_t>(j) * (nx + 1) + i];
    if (v < 0) {
      const double x = dist.x0 + i * c, y = dist.y0 + j * c;
      const double rough = cfg.ground_roughness_m * latticeValue(rough_seed, i, j, 0) * 1.7320508;  // unit variance
      v = w.mesh.addVertex(Eigen::Vector3d(x, y, w.terrain.height(x, y) + rough));
    }
    return v;
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double cx = dist.x0 + (i + 0.5) * c, cy = dist.y0 + (j + 0.5) * c;
      if (dist.at(cx, cy) > extent + 2.0) continue;
      const int a = vertex(i, j), b = vertex(i + 1, j), cc = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      // Alternate the diagonal so the triangulation has no preferred direction.
      if ((i + j) & 1)
        w.mesh.addQuad(a, b, cc, d, Material::Ground);
      else {
        w.mesh.addTriangle(a, b, d, Material::Ground);
        w.mesh.addTriangle(b, cc, d, Material::Ground);
      }
    }
}

// Where scatterers may stand: off the track by their largest radius, within the extent.
struct ScatterArea {
  const DistanceGrid& dist;
  const RouteIndex& near;
  double extent;
  double half_track;
};

// Poisson per 2 m cell of the distance grid; emit(x, y, u) builds one scatterer.
template <class Emit>
void placeScatterers(const ScatterArea& area, double density, double radius_max, std::mt19937_64& rng,
                     std::uniform_real_distribution<double>& U01, Emit&& emit) {
  const DistanceGrid& dist = area.dist;
  std::poisson_distribution<int> count(density * dist.cell * dist.cell);
  for (int j = 0; j < dist.ny; ++j)
    for (int i = 0; i < dist.nx; ++i) {
      const double cx0 = dist.x0 + i * dist.cell, cy0 = dist.y0 + j * dist.cell;
      const int n = count(rng);
      for (int k = 0; k < n; ++k) {
        const double x = cx0 + dist.cell * U01(rng), y = cy0 + dist.cell * U01(rng);
        const double r = U01(rng);  // drawn always, so densities do not shift each other's streams
        if (dist.at(x, y) > area.extent) continue;
        if (area.near.distance(x, y) < area.half_track + radius_max) continue;
        emit(x, y, r);
      }
    }
}

// Scatterers: trunks, rocks, undergrowth.
void addScatterers(World& w, const WorldConfig& cfg, const ScatterArea& area, std::mt19937_64& rng_trees,
                   std::uniform_real_distribution<double>& U01) {
  const int sides = 8;
  placeScatterers(
      area, cfg.tree_density_per_m2, cfg.trunk_radius_max_m, rng_trees, U01, [&](double x, double y, double u) {
        const double radius = cfg.trunk_radius_min_m + u * (cfg.trunk_radius_max_m - cfg.trunk_radius_min_m);
        const double height = 6.0 + 14.0 * U01(rng_trees);
        const double lean_x = 0.3 * (U01(rng_trees) - 0.5), lean_y = 0.3 * (U01(rng_trees) - 0.5);
        const double z0 = w.terrain.height(x, y) - 0.3;
        const double rot = 2.0 * kPi * U01(rng_trees);
        int base[sides], top[sides];
        for (int s = 0; s < sides; ++s) {
          const double a = rot + 2.0 * kPi * s / sides;
          base[s] = w.mesh.addVertex(Eigen::Vector3d(x + radius * std::cos(a), y + radius * std::sin(a), z0));
          top[s] = w.mesh.addVertex(Eigen::Vector3d(x + lean_x + 0.6 * radius * std::cos(a),
                                                    y + lean_y + 0.6 * radius * std::sin(a), z0 + height));
        }
        for (int s = 0; s < sides; ++s)
          w.mesh.addQuad(base[s], base[(s + 1) % sides], top[(s + 1) % sides], top[s], Material::Trunk);
      });
  placeScatterers(area, cfg.rock_density_per_m2, 0.8, rng_trees, U01, [&](double x, double y, double u) {
    const double size = 0.2 + 0.6 * u;
    const Eigen::Vector3d h(size * (0.7 + 0.6 * U01(rng_trees)), size * (0.7 + 0.6 * U01(rng_trees)), 0.6 * size);
    addBlob(w.mesh, Eigen::Vector3d(x, y, w.terrain.height(x, y)), h, 0.3, rng_trees, Material::Rock);
  });
  placeScatterers(area, cfg.undergrowth_density_per_m2, 0.5, rng_trees, U01, [&](double x, double y, double u) {
    const double size = 0.15 + 0.35 * u;
    const Eigen::Vector3d h(size, size, size * (0.8 + 0.8 * U01(rng_trees)));
    addBlob(w.mesh, Eigen::Vector3d(x, y, w.terrain.height(x, y) + 0.6 * h.z()), h, 0.45, rng_trees,
            Material::Vegetation);
  });
}

// People walking on the track, ping-pong along 40 m stretches spread around the loop.
void addWalkers(World& w, const WorldConfig& cfg, const std::vector<Eigen::Vector3d>& loop, std::mt19937_64& rng_movers,
                std::uniform_real_distribution<double>& U01) {
  const double loop_len = polylineLength(loop);
  for (int k = 0; k < cfg.moving_objects; ++k) {
    const double len = std::min(40.0, 0.3 * loop_len);
    const double s0 = (k + 0.25 + 0.5 * U01(rng_movers)) / std::max(1, cfg.moving_objects) * (loop_len - len);
    const double lateral = (k % 2 ? 1.0 : -1.0) * (0.9 + 0.4 * U01(rng_movers));
    w.movers.push_back(makeMover(loop, s0, len, lateral, Material::Person, Eigen::Vector3d(0.4, 0.5, 1.8),
                                 0.8 + 0.7 * U01(rng_movers), 2.0 * len * U01(rng_movers), w.terrain));
  }
}

}  // namespace

World buildForest(const WorldConfig& cfg, std::uint64_t seed, bool small) {
  World w;
  w.kind = small ? WorldKind::Small : WorldKind::Forest;
  w.name = small ? "small" : "forest";
  auto rng_route = makeRng(seed, "forest.route");
  auto rng_trees = makeRng(seed, "forest.trees");
  auto rng_movers = makeRng(seed, "forest.movers");

  w.terrain.seed = streamSeed(seed, "forest.terrain");
  w.terrain.hill_amplitude_m = small ? 0.5 * cfg.hill_amplitude_m : cfg.hill_amplitude_m;
  w.terrain.hill_wavelength_m = cfg.hill_wavelength_m;
  w.terrain.bump_amplitude_m = cfg.bump_amplitude_m;
  w.terrain.bump_wavelength_m = cfg.bump_wavelength_m;

  const double perimeter = (small ? cfg.small_loop_length_m : cfg.forest_loop_length_m) * cfg.route_length_scale;
  const auto loop = makeLoop(perimeter, small, rng_route);

  // Route: the loop driven `laps` times, weaving slowly so the laps are not identical.
  std::vector<Eigen::Vector3d> laps_pts;
  for (int lap = 0; lap < std::max(1, cfg.laps); ++lap)
    laps_pts.insert(laps_pts.end(), loop.begin() + (lap == 0 ? 0 : 1), loop.end());
  w.route_local = laps_pts;  // lateral wander is added by the trajectory (vehicle behaviour)
  w.nominal_route_length_m = polylineLength(laps_pts);

  const double extent = cfg.forest_extent_m;
  const DistanceGrid dist = makeDistanceGrid(loop, extent + 2.0, 2.0);
  const RouteIndex near(resamplePolyline(loop, 0.5), 4.0);
  const double half_track = 0.5 * cfg.track_width_m;

  addGround(w, cfg, dist, extent, seed);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  addScatterers(w, cfg, ScatterArea{dist, near, extent, half_track}, rng_trees, U01);
  addWalkers(w, cfg, loop, rng_movers, U01);
  return w;
}

}  // namespace rslam::sim::detail
