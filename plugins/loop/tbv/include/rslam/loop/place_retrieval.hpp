// Loop-candidate retrieval over a database of place descriptors from any `Descriptor` plugin,
// with TBV's coupling of appearance and odometry (Adolfsson et al. 2023):
//   d_odom(q, c) = 1 − exp(−(err/traveled)² / (2σ²)),  err = max(‖t_q − t_c‖ − slack, 0),
//   retrieval key = [descriptor key, w·d_odom], top `key_candidates` by L2,
//   cost = d_desc + d_odom, best `candidates` returned.
// d_desc is the descriptor's own distance (`Descriptor::compare`; for ScanContext TBV's d_sc).
// coupling = None reproduces the original ScanContext retrieval (key nearest neighbours, ranked by
// d_desc alone) so that the benefit of the coupling can be measured on the same database.
//
// The compact key (`PlaceDescriptor::key`, rotation invariant, e.g. ScanContext's ring key)
// pre-filters: only the `key_candidates` nearest entries are compared in full. A descriptor
// without a key (empty) is compared with every eligible entry.
//
// Recent keyframes are excluded until exclusion_distance_m has been travelled since them. The
// database must be filled in odometry order (non-decreasing distance travelled), which makes the
// eligible entries a prefix of the database.
#pragma once
#include <rslam/params.hpp>
#include <rslam/roles.hpp>
#include <rslam/types.hpp>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace rslam::loop {

enum class Coupling { Odometry, None };
Coupling couplingFromString(const std::string& name);  // "odometry" | "none"
enum class KeyIndex { Auto, KdTree, BruteForce };
KeyIndex keyIndexFromString(const std::string& name);  // "auto" | "kdtree" | "brute_force"

struct RetrievalConfig {
  Coupling coupling = Coupling::Odometry;
  double exclusion_distance_m = 10.0;
  double odom_slack_m = 5.0;
  double odom_sigma = 0.05;
  double odom_key_weight = 10.0;
  int key_candidates = 10;
  int candidates = 1;  // 1 (simple) or 3 (top-3 verified)
  // Candidates with d_odom above this are dropped (TBV 0.7); 1 keeps all (d_odom < 1 always).
  // Only with coupling = Odometry: None uses no odometry at all.
  double max_d_odom = 0.7;
  // Auto: brute force below kd_min_size eligible entries, a nanoflann KD-tree above, and always
  // brute force with odometry coupling. bench_scancontext found no size up to 10 000 where the
  // 40-D KD-tree beats the early-abandoning brute force (README.md), hence the large default.
  KeyIndex index = KeyIndex::Auto;
  int kd_min_size = 50000;
  // Entries added since the last tree build are searched by brute force; the tree is rebuilt
  // when they exceed max(kd_rebuild_min, indexed/8), which keeps rebuilds amortised O(log N).
  int kd_rebuild_min = 64;

  void validate() const;  // throws std::invalid_argument
};

// The retrieval parameters of a loop node (one declaration: schema and reader together).
void addRetrievalParams(ParamSchema& schema);
RetrievalConfig retrievalConfigFromParams(const Params& params);

// TBV's odometry similarity; 0 = consistent with odometry, → 1 = implausible.
// traveled_m ≤ 0 gives 0 if err = 0, else 1 (no path to explain any displacement).
double odometrySimilarity(const Eigen::Vector3d& t_now_m, const Eigen::Vector3d& t_candidate_m, double traveled_m,
                          double slack_m, double sigma);

struct LoopCandidate {
  std::int64_t keyframe_id = 0;  // the candidate (database) keyframe
  StampNs stamp_ns = 0;
  std::size_t database_index = 0;
  double d_sc = 1.0;              // the descriptor's distance (named after TBV's d_sc, the verifier feature)
  double d_odom = 0.0;            // computed in both couplings (reported), used for ranking only in Odometry
  double joint_cost = 2.0;        // d_sc + d_odom
  double key_distance = 0.0;      // L2 retrieval-key distance the candidate was found with
  double yaw_rad = 0.0;           // Descriptor::Match convention: yaw of T_candidate_query
  double lateral_offset_m = 0.0;  // lateral origin offset of the query variant that matched
  // Initial guess for registration: Trans(0, offset, 0)·Rz(−yaw_rad); in the levelled frames
  // (the keyframes' roll/pitch are not included), zero translation without augmentation.
  Eigen::Isometry3d T_query_candidate = Eigen::Isometry3d::Identity();
};

// One retrieval-key neighbour (benchmarks and diagnostics).
struct KeyHit {
  std::size_t database_index = 0;
  double key_distance_sq = 0.0;
  double d_odom = 0.0;
};

class PlaceRetriever {
 public:
  // `descriptor` compares query and database entries; it must outlive the retriever.
  PlaceRetriever(const Descriptor& descriptor, RetrievalConfig config);
  ~PlaceRetriever();
  PlaceRetriever(PlaceRetriever&&) noexcept;
  PlaceRetriever& operator=(PlaceRetriever&&) noexcept;

  const RetrievalConfig& config() const;

  // Appends a keyframe descriptor with its odometry position and distance travelled. Throws
  // std::invalid_argument if distance_travelled_m decreases or the key's size differs from the
  // first entry's.
  void add(PlaceDescriptor descriptor, const Eigen::Vector3d& position_m, double distance_travelled_m);
  std::size_t size() const;
  // Entries that may be returned to a query made after travelling travelled_now_m.
  std::size_t eligibleCount(double travelled_now_m) const;
  // Builds the KD-tree over every entry now (otherwise it happens lazily in add()).
  void rebuildIndex();

  // Top candidates for a query at odometry position position_m after travelling travelled_now_m,
  // sorted by the ranking cost (joint cost, or d_sc with coupling None).
  std::vector<LoopCandidate> query(const PlaceDescriptor& query, const Eigen::Vector3d& position_m,
                                   double travelled_now_m) const;
  // Query variants (Descriptor::computeQueries, e.g. ScanContext's origin augmentation): each
  // retrieves its own key candidates and every database entry keeps its best-scoring variant.
  std::vector<LoopCandidate> query(const std::vector<PlaceDescriptor>& query_variants,
                                   const Eigen::Vector3d& position_m, double travelled_now_m) const;

  // The key search alone: the `count` nearest eligible entries by the coupling's retrieval key
  // (exact in both index modes), ascending.
  std::vector<KeyHit> keySearch(const Eigen::VectorXf& key, const Eigen::Vector3d& position_m, double travelled_now_m,
                                std::size_t count, KeyIndex index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rslam::loop
