// Prints what the simulator produces for a world (mesh size, route, points per scan, outlier
// fractions, power by material, timing): the numbers quoted in docs/simulator.md.
//   sim_probe [world] [scans] [key=value ...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "rslam/sim/params.hpp"
#include "rslam/sim/simulator.hpp"

using namespace rslam::sim;

static double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  rslam::Params p = simDefaultParams();
  p.set("world", std::string(argc > 1 ? argv[1] : "forest"));
  p.set("seed", std::int64_t{1});
  const int scans = argc > 2 ? std::atoi(argv[2]) : 50;
  for (int i = 3; i < argc; ++i) {
    std::string kv = argv[i];
    const auto eq = kv.find('=');
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    const auto& cur = p.values().at(k);
    if (std::holds_alternative<double>(cur))
      p.set(k, std::stod(v));
    else if (std::holds_alternative<std::int64_t>(cur))
      p.set(k, static_cast<std::int64_t>(std::stoll(v)));
    else if (std::holds_alternative<bool>(cur))
      p.set(k, v == "true" || v == "1");
    else
      p.set(k, v);
  }
  const auto t0 = std::chrono::steady_clock::now();
  Simulator sim(simConfigFromParams(p, 0));
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("world %s: %zu triangles, %zu movers, build %.2f s\n", sim.world().name.c_str(),
              sim.world().mesh.triangleCount(), sim.world().movers.size(),
              std::chrono::duration<double>(t1 - t0).count());
  const auto& tr = sim.trajectory();
  const auto T0 = tr.pose(0), T1 = tr.pose(tr.duration_s());
  std::printf("route: nominal %.1f m, driven %.1f m, duration %.1f s, start-end %.2f m, scans %zu\n",
              sim.world().nominal_route_length_m, tr.length_m(), tr.duration_s(),
              (T0.translation() - T1.translation()).norm(), sim.radarScanCount());
  std::vector<double> counts, outl, ms;
  std::map<std::string, std::vector<double>> power;
  std::map<int, double> label_count;
  std::map<int, std::vector<double>> residual;  // |doppler - static-world prediction| per label
  double total = 0;
  const std::size_t step = std::max<std::size_t>(1, sim.radarScanCount() / scans);
  for (std::size_t k = 0; k < sim.radarScanCount() && counts.size() < static_cast<std::size_t>(scans); k += step) {
    ScanTruth truth;
    const auto a = std::chrono::steady_clock::now();
    const auto c = sim.radarScan(k, &truth);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
    counts.push_back(static_cast<double>(c.size()));
    std::size_t bad = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int l = static_cast<int>(truth.labels[i]);
      const double pred = -c.xyz_m[i].cast<double>().normalized().dot(truth.velocity_sensor_mps);
      residual[l].push_back(std::abs(c.doppler_mps[i] - pred));
      label_count[l] += 1;
      total += 1;
      if (l != 0) ++bad;
      if (l == 0 || l == 1) power[toString(truth.materials[i])].push_back(c.power_db[i]);
    }
    outl.push_back(c.size() ? static_cast<double>(bad) / c.size() : 0);
  }
  std::sort(counts.begin(), counts.end());
  std::printf("points/scan: median %.0f, min %.0f, max %.0f; outlier fraction median %.3f; ms/scan median %.2f\n",
              median(counts), counts.front(), counts.back(), median(outl), median(ms));
  std::printf("labels: static %.3f moving %.4f ghost %.3f clutter %.3f\n", label_count[0] / total,
              label_count[1] / total, label_count[2] / total, label_count[3] / total);
  for (auto& [l, v] : residual) {
    std::sort(v.begin(), v.end());
    std::printf("  |doppler - static prediction| label %d: median %.3f p90 %.3f m/s\n", l, v[v.size() / 2],
                v[v.size() * 9 / 10]);
  }
  for (auto& [m, v] : power) std::printf("  power %-10s n=%7zu median %.1f dB\n", m.c_str(), v.size(), median(v));
  return 0;
}
