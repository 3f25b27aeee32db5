// Mine: a ladder of two long drifts joined by three ramped cross-cuts, with dead-end side tunnels
// and T-junction chambers. The route drives the outer loop, then returns through the middle
// cross-cut so that most sections are revisited in the opposite direction and one in the same.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "world_common.hpp"

namespace rslam::sim::detail {
namespace {

struct Node {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  std::vector<int> edges;
  double W_m = 0.0, H_m = 0.0, mouth_m = 0.0;
};

struct Edge {
  int a = 0, b = 0;
  double W_m = 5.0, H_m = 4.5;
  std::vector<Eigen::Vector3d> curve;  // dense centreline at floor height, a → b
  std::vector<double> cum;             // arc length along curve
};

struct ProfilePoint {
  double l, v, nl, nv;  // lateral (left +), up; outward normal
  bool floor;
};

std::vector<ProfilePoint> makeProfile(double W, double H) {
  std::vector<ProfilePoint> p;
  const double Hw = H - 1.2;  // wall height where the arched roof starts
  const int nf = 6, nw = 4, na = 10;
  for (int k = 0; k < nf; ++k) p.push_back({-W / 2 + W * k / nf, 0.0, 0.0, -1.0, true});
  for (int k = 0; k < nw; ++k) p.push_back({W / 2, Hw * k / nw, 1.0, 0.0, k == 0});
  for (int k = 0; k < na; ++k) {
    const double a = kPi * k / na;
    const double c = std::cos(a), s = std::sin(a);
    p.push_back({W / 2 * c, Hw + (H - Hw) * s, c, s, false});
  }
  for (int k = 0; k < nw; ++k) p.push_back({-W / 2, Hw - Hw * k / nw, -1.0, 0.0, false});
  return p;
}

Eigen::Vector3d atArc(const Edge& e, double s, Eigen::Vector3d* tangent) {
  s = std::clamp(s, 0.0, e.cum.back());
  const auto it = std::upper_bound(e.cum.begin(), e.cum.end(), s);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - e.cum.begin()), 1, e.cum.size() - 1);
  const double seg = e.cum[i] - e.cum[i - 1];
  const double f = seg > 0 ? (s - e.cum[i - 1]) / seg : 0.0;
  if (tangent) {
    Eigen::Vector3d t = e.curve[i] - e.curve[i - 1];
    t.z() = 0.0;
    *tangent = t.normalized();
  }
  return e.curve[i - 1] + f * (e.curve[i] - e.curve[i - 1]);
}

class MineBuilder {
 public:
  MineBuilder(const WorldConfig& cfg, std::uint64_t seed)
      : cfg_(cfg),
        rng_(makeRng(seed, "mine.layout")),
        rough_(streamSeed(seed, "mine.rough")),
        rough_fine_(streamSeed(seed, "mine.rough_fine")),
        jitter_seed_(streamSeed(seed, "mine.jitter")) {
    terrain_.seed = streamSeed(seed, "mine.floor");
    terrain_.hill_amplitude_m = 0.0;
    terrain_.bump_amplitude_m = 0.03;
    terrain_.bump_wavelength_m = 2.0;
  }

  World build() {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const double Ld = cfg_.mine_drift_length_m * cfg_.route_length_scale;
    const double Lc = cfg_.mine_crosscut_length_m * cfg_.route_length_scale;
    const double rise = cfg_.mine_ramp_rise_m;
    auto node = [&](double x, double y, double z) {
      nodes_.push_back(Node{Eigen::Vector3d(x, y, z), {}, 0, 0, 0});
      return static_cast<int>(nodes_.size()) - 1;
    };
    const int A0 = node(0, 0, 0), A1 = node(Ld, 0, U(rng_) - 0.5), A2 = node(2 * Ld, 0, 2 * U(rng_) - 1.0);
    const int B0 = node(0, Lc, rise + U(rng_) - 0.5), B1 = node(Ld, Lc, rise + U(rng_) - 0.5),
              B2 = node(2 * Ld, Lc, rise + U(rng_) - 0.5);
    // Side-tunnel junctions close to the drift ends, so the uniform sections stay long.
    const double jf = 0.15;
    const int J1 = node(Ld + jf * Ld, 0, nodes_[A1].p.z() + jf * (nodes_[A2].p.z() - nodes_[A1].p.z()));
    const int J2 = node(Ld - jf * Ld, Lc, nodes_[B1].p.z() + jf * (nodes_[B0].p.z() - nodes_[B1].p.z()));
    const int Sw = node(-30, 0, nodes_[A0].p.z()), Se = node(2 * Ld + 40, 0, nodes_[A2].p.z());
    const int Sn0 = node(0, Lc + 25, nodes_[B0].p.z()), Sn2 = node(2 * Ld, Lc + 35, nodes_[B2].p.z());
    const int Sj1 = node(Ld + jf * Ld, -30, nodes_[J1].p.z()), Sj2 = node(Ld - jf * Ld, Lc + 30, nodes_[J2].p.z());

    const double meander = cfg_.mine_meander_m;
    edge(A0, A1, meander);
    edge(A1, J1, 0.0);
    edge(J1, A2, meander);
    edge(B0, J2, meander);
    edge(J2, B1, 0.0);
    edge(B1, B2, meander);
    edge(A0, B0, 0.5 * meander);
    edge(A1, B1, 0.5 * meander);
    edge(A2, B2, 0.5 * meander);
    edge(A0, Sw, 0.0);
    edge(A2, Se, 0.0);
    edge(B0, Sn0, 0.0);
    edge(B2, Sn2, 0.0);
    edge(J1, Sj1, 0.0);
    edge(J2, Sj2, 0.0);

    for (auto& n : nodes_) {
      for (int ei : n.edges) {
        n.W_m = std::max(n.W_m, edges_[ei].W_m);
        n.H_m = std::max(n.H_m, edges_[ei].H_m);
      }
      n.mouth_m = n.edges.size() >= 2 ? 0.5 * n.W_m + 0.5 : 0.0;
    }
    for (std::size_t e = 0; e < edges_.size(); ++e) tube(static_cast<int>(e));
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      if (nodes_[n].edges.size() >= 2) chamber(static_cast<int>(n));

    World w;
    w.kind = WorldKind::Mine;
    w.name = "mine";
    w.terrain = terrain_;
    std::vector<int> seq = {A0, A1, J1, A2, B2, B1, J2, B0, A0};
    if (cfg_.laps >= 2) seq.insert(seq.end(), {A1, B1, B2, A2, J1, A1, A0});
    for (int lap = 2; lap < cfg_.laps; ++lap)  // further laps repeat the outer loop
      seq.insert(seq.end(), {A1, J1, A2, B2, B1, J2, B0, A0});
    for (std::size_t k = 1; k < seq.size(); ++k) appendRoute(w.route_local, seq[k - 1], seq[k]);
    w.nominal_route_length_m = polylineLength(w.route_local);
    w.mesh = std::move(mesh_);

    auto rng_movers = makeRng(streamSeed(jitter_seed_, "movers"), "mine.movers");
    const double L = w.nominal_route_length_m;
    for (int k = 0; k < cfg_.moving_objects; ++k) {
      const bool vehicle = k < 2;
      const double len = vehicle ? 80.0 : 30.0;
      const double s0 = (k + 0.2 + 0.6 * U(rng_movers)) / std::max(1, cfg_.moving_objects) * (L - len);
      const double lateral = (k % 2 ? 1.0 : -1.0) * 1.4;
      w.movers.push_back(makeMover(w.route_local, s0, len, lateral, vehicle ? Material::Vehicle : Material::Person,
                                   vehicle ? Eigen::Vector3d(3.5, 1.6, 1.8) : Eigen::Vector3d(0.4, 0.5, 1.8),
                                   vehicle ? 2.0 + U(rng_movers) : 1.0 + 0.4 * U(rng_movers), 2.0 * len * U(rng_movers),
                                   terrain_));
    }
    return w;
  }

 private:
  void edge(int a, int b, double meander_m) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Edge e;
    e.a = a;
    e.b = b;
    e.W_m = cfg_.tunnel_width_min_m + U(rng_) * (cfg_.tunnel_width_max_m - cfg_.tunnel_width_min_m);
    e.H_m = cfg_.tunnel_height_min_m + U(rng_) * (cfg_.tunnel_height_max_m - cfg_.tunnel_height_min_m);
    const double amp = meander_m * (0.5 + 0.5 * U(rng_)), freq = 0.5 + U(rng_), phase = 2 * kPi * U(rng_);
    const Eigen::Vector3d pa = nodes_[a].p, pb = nodes_[b].p;
    const Eigen::Vector2d d = (pb - pa).head<2>();
    const Eigen::Vector2d left = Eigen::Vector2d(-d.y(), d.x()).normalized();
    const int n = std::max(8, static_cast<int>(std::ceil(d.norm() / 0.25)));
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      // sin² keeps the bend's value and slope zero at both ends: tunnels leave junctions straight.
      const double s = std::sin(kPi * u);
      const double lat = amp * s * s * std::sin(2 * kPi * freq * u + phase);
      const double ramp = u * u * (3.0 - 2.0 * u);
      Eigen::Vector3d p;
      p.head<2>() = pa.head<2>() + u * d + lat * left;
      p.z() = pa.z() + ramp * (pb.z() - pa.z());
      e.curve.push_back(p);
    }
    e.cum.assign(1, 0.0);
    for (std::size_t k = 1; k < e.curve.size(); ++k)
      e.cum.push_back(e.cum.back() + (e.curve[k] - e.curve[k - 1]).norm());
    nodes_[a].edges.push_back(static_cast<int>(edges_.size()));
    nodes_[b].edges.push_back(static_cast<int>(edges_.size()));
    edges_.push_back(std::move(e));
  }

  double roughness(const Eigen::Vector3d& p, double amp) const {
    return amp * (0.75 * rough_.at(p.x() / 1.5, p.y() / 1.5, p.z() / 1.5) +
                  0.25 * rough_fine_.at(p.x() / 0.4, p.y() / 0.4, p.z() / 0.4));
  }

  Eigen::Vector3d ringPoint(const Eigen::Vector3d& c, const Eigen::Vector3d& t, const ProfilePoint& q) const {
    const Eigen::Vector3d lat(-t.y(), t.x(), 0.0), up = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d p = c + q.l * lat + q.v * up;
    if (q.floor) {
      p.z() += terrain_.height(p.x(), p.y());
    } else {
      p += roughness(p, cfg_.wall_roughness_m) * (q.nl * lat + q.nv * up);
    }
    return p;
  }

  void tube(int ei) {
    const Edge& e = edges_[ei];
    const auto prof = makeProfile(e.W_m, e.H_m);
    const int P = static_cast<int>(prof.size());
    const double s0 = nodes_[e.a].mouth_m, s1 = e.cum.back() - nodes_[e.b].mouth_m;
    const int rings = std::max(2, static_cast<int>(std::ceil((s1 - s0) / cfg_.tunnel_ring_spacing_m)) + 1);
    std::vector<int> prev(P), cur(P);
    Eigen::Vector3d c, t;
    for (int r = 0; r < rings; ++r) {
      const double s = s0 + (s1 - s0) * r / (rings - 1);
      c = atArc(e, s, &t);
      for (int j = 0; j < P; ++j) cur[j] = mesh_.addVertex(ringPoint(c, t, prof[j]));
      if (r > 0)
        for (int j = 0; j < P; ++j) {
          const int k = (j + 1) % P;
          const bool floor = prof[j].floor && prof[k].floor && prof[j].v == 0.0 && prof[k].v == 0.0;
          mesh_.addQuad(prev[j], prev[k], cur[k], cur[j], floor ? Material::Ground : Material::Wall);
        }
      if (r == 0 || r == rings - 1) endFace(e, r == 0 ? e.a : e.b, c, t, prof, cur);
      std::swap(prev, cur);
    }
    fixtures(e, s0, s1);
  }

  // Closes the tube end: a rough end wall at a dead end, or the face between the arched roof and
  // the flat chamber ceiling at a junction mouth.
  void endFace(const Edge& e, int node, const Eigen::Vector3d& c, const Eigen::Vector3d& t,
               const std::vector<ProfilePoint>& prof, const std::vector<int>& ring) {
    const int P = static_cast<int>(prof.size());
    const Node& n = nodes_[node];
    const Eigen::Vector3d lat(-t.y(), t.x(), 0.0);
    if (n.edges.size() < 2) {
      Eigen::Vector3d centre = c + 0.5 * e.H_m * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d out = (node == e.b ? t : Eigen::Vector3d(-t));
      centre += roughness(centre, cfg_.wall_roughness_m) * out;
      const int ci = mesh_.addVertex(centre);
      for (int j = 0; j < P; ++j) mesh_.addTriangle(ring[j], ring[(j + 1) % P], ci, Material::Wall);
      return;
    }
    const double ceiling_z = n.p.z() + n.H_m;
    Eigen::Vector3d plus = c + 0.5 * e.W_m * lat, minus = c - 0.5 * e.W_m * lat;
    plus.z() = minus.z() = ceiling_z;
    const int ip = mesh_.addVertex(plus), im = mesh_.addVertex(minus);
    const double Hw = e.H_m - 1.2;
    int apex = -1;
    for (int j = 0; j < P; ++j) {
      const int k = (j + 1) % P;
      if (prof[j].v < Hw - 1e-9 || prof[k].v < Hw - 1e-9 || prof[j].floor) continue;
      if (std::abs(prof[j].l) < 1e-9) apex = ring[j];
      const bool left_side = prof[j].l + prof[k].l < 0.0 ? false : true;
      mesh_.addTriangle(ring[j], ring[k], left_side ? ip : im, Material::Wall);
      if (std::abs(prof[k].l) < 1e-9) apex = ring[k];
    }
    if (apex >= 0) mesh_.addTriangle(apex, ip, im, Material::Wall);
  }

  void fixtures(const Edge& e, double s0, double s1) {
    if (cfg_.mine_fixture_spacing_m <= 0) return;
    std::exponential_distribution<double> gap(1.0 / cfg_.mine_fixture_spacing_m);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (double s = s0 + gap(rng_); s < s1 - 2.0; s += gap(rng_)) {
      Eigen::Vector3d t;
      const Eigen::Vector3d c = atArc(e, s, &t);
      const Eigen::Vector3d lat(-t.y(), t.x(), 0.0);
      const double side = U(rng_) < 0.5 ? -1.0 : 1.0;
      const Eigen::Vector3d h(0.3 + 0.7 * U(rng_), 0.15 + 0.25 * U(rng_), 0.3 + 0.6 * U(rng_));
      const Eigen::Vector3d centre =
          c + side * (0.5 * e.W_m - 0.6 * h.y()) * lat + (h.z() + 1.2 * U(rng_)) * Eigen::Vector3d::UnitZ();
      Eigen::Matrix3d axes;
      axes << t, lat, Eigen::Vector3d::UnitZ();
      addBox(mesh_, centre, axes, h, Material::Fixture);
    }
  }

  // The junction room: its wall runs from one tunnel mouth to the next around the node, with
  // extra corners where the angular gap is wide; flat floor and ceiling.
  void chamber(int ni) {
    const Node& n = nodes_[ni];
    struct Mouth {
      double angle;
      Eigen::Vector2d right, left;
    };
    std::vector<Mouth> mouths;
    for (int ei : n.edges) {
      const Edge& e = edges_[ei];
      const double s = (e.a == ni) ? n.mouth_m : e.cum.back() - n.mouth_m;
      const Eigen::Vector3d c = atArc(e, s, nullptr);
      const Eigen::Vector2d dir = (c - n.p).head<2>().normalized();
      const Eigen::Vector2d left(-dir.y(), dir.x());
      Mouth m;
      m.angle = std::atan2(dir.y(), dir.x());
      m.right = c.head<2>() - 0.5 * e.W_m * left;
      m.left = c.head<2>() + 0.5 * e.W_m * left;
      mouths.push_back(m);
    }
    std::sort(mouths.begin(), mouths.end(), [](const Mouth& a, const Mouth& b) { return a.angle < b.angle; });
    std::vector<Eigen::Vector2d> boundary;
    std::vector<bool> is_wall;  // segment boundary[k] → boundary[k+1] is a wall (not a mouth)
    const double rho = std::hypot(n.mouth_m, 0.5 * n.W_m);
    for (std::size_t i = 0; i < mouths.size(); ++i) {
      const Mouth& m = mouths[i];
      const Mouth& nx = mouths[(i + 1) % mouths.size()];
      boundary.push_back(m.right);
      is_wall.push_back(false);
      boundary.push_back(m.left);
      is_wall.push_back(true);
      double gap = nx.angle - m.angle;
      if (gap <= 1e-9) gap += 2 * kPi;
      const int extra = std::max(0, static_cast<int>(std::floor(gap / (0.5 * kPi) + 1e-6)) - 1);
      for (int k = 1; k <= extra; ++k) {
        const double a = m.angle + gap * k / (extra + 1);
        boundary.push_back(n.p.head<2>() + rho * Eigen::Vector2d(std::cos(a), std::sin(a)));
        is_wall.push_back(true);
      }
    }
    const double z0 = n.p.z(), z1 = n.p.z() + n.H_m;
    const int B = static_cast<int>(boundary.size());
    // Floor and ceiling fans.
    const int cf = mesh_.addVertex(Eigen::Vector3d(n.p.x(), n.p.y(), z0 + terrain_.height(n.p.x(), n.p.y())));
    const int cc = mesh_.addVertex(Eigen::Vector3d(n.p.x(), n.p.y(), z1));
    std::vector<int> bf(B), bc(B);
    for (int k = 0; k < B; ++k) {
      const auto& q = boundary[k];
      bf[k] = mesh_.addVertex(Eigen::Vector3d(q.x(), q.y(), z0 + terrain_.height(q.x(), q.y())));
      bc[k] = mesh_.addVertex(Eigen::Vector3d(q.x(), q.y(), z1));
    }
    for (int k = 0; k < B; ++k) {
      mesh_.addTriangle(cf, bf[k], bf[(k + 1) % B], Material::Ground);
      mesh_.addTriangle(cc, bc[(k + 1) % B], bc[k], Material::Wall);
    }
    // Walls, subdivided so the roughness shows.
    for (int k = 0; k < B; ++k) {
      if (!is_wall[k]) continue;
      const Eigen::Vector2d p0 = boundary[k], p1 = boundary[(k + 1) % B];
      const Eigen::Vector2d dir = p1 - p0;
      const Eigen::Vector2d out = Eigen::Vector2d(dir.y(), -dir.x()).normalized();  // away from the node (CCW)
      const int nu = std::max(1, static_cast<int>(std::ceil(dir.norm() / 0.7)));
      const int nv = std::max(2, static_cast<int>(std::ceil(n.H_m / 0.7)));
      std::vector<int> grid(static_cast<std::size_t>((nu + 1) * (nv + 1)));
      for (int iu = 0; iu <= nu; ++iu)
        for (int iv = 0; iv <= nv; ++iv) {
          const Eigen::Vector2d q = p0 + dir * (static_cast<double>(iu) / nu);
          Eigen::Vector3d p(q.x(), q.y(), z0 + (z1 - z0) * iv / nv);
          const bool edge_vertex = iu == 0 || iu == nu || iv == 0 || iv == nv;
          if (!edge_vertex) p.head<2>() += roughness(p, cfg_.wall_roughness_m) * out;
          grid[static_cast<std::size_t>(iu * (nv + 1) + iv)] = mesh_.addVertex(p);
        }
      for (int iu = 0; iu < nu; ++iu)
        for (int iv = 0; iv < nv; ++iv) {
          auto g = [&](int a, int b) { return grid[static_cast<std::size_t>(a * (nv + 1) + b)]; };
          mesh_.addQuad(g(iu, iv), g(iu + 1, iv), g(iu + 1, iv + 1), g(iu, iv + 1), Material::Wall);
        }
    }
  }

  void appendRoute(std::vector<Eigen::Vector3d>& route, int from, int to) const {
    for (const auto& e : edges_) {
      if (!((e.a == from && e.b == to) || (e.a == to && e.b == from))) continue;
      auto pts = resamplePolyline(e.curve, 0.5);
      if (e.a != from) std::reverse(pts.begin(), pts.end());
      route.insert(route.end(), pts.begin() + (route.empty() ? 0 : 1), pts.end());
      return;
    }
    throw std::logic_error("mine route: no tunnel between two consecutive route nodes");
  }

  const WorldConfig& cfg_;
  std::mt19937_64 rng_;
  ValueNoise rough_, rough_fine_;
  std::uint64_t jitter_seed_;
  Terrain terrain_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  Mesh mesh_;
};

}  // namespace

World buildMine(const WorldConfig& cfg, std::uint64_t seed) { return MineBuilder(cfg, seed).build(); }

}  // namespace rslam::sim::detail
