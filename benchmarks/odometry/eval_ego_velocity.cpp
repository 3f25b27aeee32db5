// Ego-velocity accuracy over seeds (issue #17: the single-seed table of docs/results.md with its
// spread): the Doppler RANSAC estimator with its published defaults against the simulator's ground
// truth, the first N scans of each seed, per seed and as mean ± sample standard deviation.
//   build/bin/eval_ego_velocity forest 201-210 [--scans 600]
// Not a timing benchmark: the measurement is rslam::testing::measureEgoVelocity, the one the test
// test_ego_velocity_sim bounds.
#include <rslam/testing/ego_velocity_accuracy.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

int usage() {
  std::fprintf(stderr, "usage: eval_ego_velocity forest|mine|small|indoor SEED[-SEED] ... [--scans N]\n");
  return 2;
}

void meanSd(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string w = argv[1];
  rslam::sim::WorldKind world;
  if (w == "forest")
    world = rslam::sim::WorldKind::Forest;
  else if (w == "mine")
    world = rslam::sim::WorldKind::Mine;
  else if (w == "small")
    world = rslam::sim::WorldKind::Small;
  else if (w == "indoor")
    world = rslam::sim::WorldKind::Indoor;
  else {
    std::fprintf(stderr, "eval_ego_velocity: unknown world '%s' (expected forest, mine, small or indoor)\n", w.c_str());
    return 2;
  }
  std::size_t scans = 600;
  std::vector<std::uint64_t> seeds;
  try {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--scans" && i + 1 < argc) {
        scans = std::stoul(argv[++i]);
        continue;
      }
      const auto dash = a.find('-');
      const std::uint64_t lo = std::stoull(a.substr(0, dash));
      const std::uint64_t hi = dash == std::string::npos ? lo : std::stoull(a.substr(dash + 1));
      if (hi < lo) throw std::invalid_argument("range " + a + " runs backwards");
      for (std::uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eval_ego_velocity: bad argument (%s)\n", e.what());
    return usage();
  }
  if (seeds.empty()) return usage();
  std::printf("| world | seed | median m/s | 95th percentile m/s | RMSE m/s | scans with an estimate |\n");
  std::printf("| --- | --- | --- | --- | --- | --- |\n");
  std::vector<double> med, p95, rmse;
  for (const std::uint64_t seed : seeds) {
    const rslam::testing::EgoVelocityErrors e = rslam::testing::measureEgoVelocity(world, seed, scans);
    std::printf("| %s | %llu | %.3f | %.3f | %.3f | %zu / %zu |\n", w.c_str(), static_cast<unsigned long long>(seed),
                e.median_mps, e.p95_mps, e.rmse_mps, e.ok, e.scans);
    std::fflush(stdout);
    med.push_back(e.median_mps);
    p95.push_back(e.p95_mps);
    rmse.push_back(e.rmse_mps);
  }
  double m1, s1, m2, s2, m3, s3;
  meanSd(med, m1, s1);
  meanSd(p95, m2, s2);
  meanSd(rmse, m3, s3);
  std::printf("| %s | mean ± sd over %zu seeds | %.4f ± %.4f | %.3f ± %.3f | %.3f ± %.3f | |\n", w.c_str(),
              seeds.size(), m1, s1, m2, s2, m3, s3);
  return 0;
}
