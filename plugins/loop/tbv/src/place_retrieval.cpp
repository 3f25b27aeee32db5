#include "rslam/loop/place_retrieval.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace rslam::loop {

Coupling couplingFromString(const std::string& name) {
  if (name == "odometry") return Coupling::Odometry;
  if (name == "none") return Coupling::None;
  throw std::invalid_argument("retrieval: unknown coupling '" + name + "' (expected odometry or none)");
}

KeyIndex keyIndexFromString(const std::string& name) {
  if (name == "auto") return KeyIndex::Auto;
  if (name == "kdtree") return KeyIndex::KdTree;
  if (name == "brute_force") return KeyIndex::BruteForce;
  throw std::invalid_argument("retrieval: unknown key_index '" + name + "' (expected auto, kdtree or brute_force)");
}

void RetrievalConfig::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("retrieval: " + what); };
  if (!(exclusion_distance_m >= 0.0)) fail("exclusion_distance_m must be >= 0");
  if (!(odom_slack_m >= 0.0)) fail("odom_slack_m must be >= 0");
  if (!(odom_sigma > 0.0)) fail("odom_sigma must be > 0");
  if (!(odom_key_weight >= 0.0)) fail("odom_key_weight must be >= 0");
  if (key_candidates < 1) fail("key_candidates must be >= 1");
  if (candidates < 1) fail("candidates must be >= 1");
  if (!(max_d_odom >= 0.0)) fail("max_d_odom must be >= 0");
  if (kd_min_size < 0) fail("kd_min_size must be >= 0");
  if (kd_rebuild_min < 1) fail("kd_rebuild_min must be >= 1");
}

double odometrySimilarity(const Eigen::Vector3d& t_now_m, const Eigen::Vector3d& t_candidate_m, double traveled_m,
                          double slack_m, double sigma) {
  const double err_m = std::max((t_now_m - t_candidate_m).norm() - slack_m, 0.0);
  if (err_m <= 0.0) return 0.0;
  if (!(traveled_m > 0.0)) return 1.0;
  const double ratio = err_m / traveled_m;
  return 1.0 - std::exp(-(ratio * ratio) / (2.0 * sigma * sigma));
}

namespace {

// nanoflann dataset over the flat key array; `count` fixes how many entries the tree holds.
struct KeyCloud {
  const std::vector<float>* keys = nullptr;
  std::size_t dim = 0;
  std::size_t count = 0;
  std::size_t kdtree_get_point_count() const { return count; }
  float kdtree_get_pt(std::size_t idx, std::size_t d) const { return (*keys)[idx * dim + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Adaptor<float, KeyCloud, float>, KeyCloud, -1, std::uint32_t>;

// The `capacity` smallest hits, kept sorted; linear insertion wins for the ~10 kept here.
class TopK {
 public:
  explicit TopK(std::size_t capacity) : capacity_(capacity) { hits_.reserve(capacity + 1); }
  bool full() const { return hits_.size() >= capacity_; }
  double worst() const { return full() ? hits_.back().key_distance_sq : std::numeric_limits<double>::infinity(); }
  void insert(const KeyHit& h) {
    if (capacity_ == 0 || (full() && !before(h, hits_.back()))) return;
    auto it = std::upper_bound(hits_.begin(), hits_.end(), h, before);
    hits_.insert(it, h);
    if (hits_.size() > capacity_) hits_.pop_back();
  }
  std::vector<KeyHit>& hits() { return hits_; }

 private:
  static bool before(const KeyHit& a, const KeyHit& b) {
    return a.key_distance_sq < b.key_distance_sq ||
           (a.key_distance_sq == b.key_distance_sq && a.database_index < b.database_index);
  }
  std::size_t capacity_;
  std::vector<KeyHit> hits_;
};

}  // namespace

struct PlaceRetriever::Impl {
  Impl(const Descriptor& d, RetrievalConfig c) : descriptor(&d), config(std::move(c)) {
    config.validate();
    cloud.keys = &keys;
  }

  struct Entry {
    PlaceDescriptor descriptor;
    Eigen::Vector3d position_m;
  };

  const Descriptor* descriptor;
  RetrievalConfig config;
  std::size_t dim = 0;  // key size, fixed by the first entry
  bool have_dim = false;
  std::vector<Entry> entries;
  std::vector<double> travelled_m;  // non-decreasing, separate for the binary search
  std::vector<float> keys;          // descriptor keys, entry-major
  KeyCloud cloud;
  std::unique_ptr<KdTree> tree;

  std::size_t indexed() const { return tree ? cloud.count : 0; }

  void rebuild() {
    tree.reset();
    cloud.count = entries.size();
    if (cloud.count == 0 || dim == 0) return;  // no key: nothing to index
    tree = std::make_unique<KdTree>(dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  }

  std::size_t eligible(double travelled_now_m) const {
    // Eligible ⇔ travelled_now − travelled_e ≥ exclusion; a prefix since travelled is sorted.
    const double limit = travelled_now_m - config.exclusion_distance_m;
    return static_cast<std::size_t>(std::upper_bound(travelled_m.begin(), travelled_m.end(), limit) -
                                    travelled_m.begin());
  }

  double dOdom(std::size_t idx, const Eigen::Vector3d& position_m, double travelled_now_m) const {
    return odometrySimilarity(position_m, entries[idx].position_m, travelled_now_m - travelled_m[idx],
                              config.odom_slack_m, config.odom_sigma);
  }

  // Squared key distance, abandoned (returning a value ≥ bound) once the partial sum
  // reaches bound: most entries are rejected after a few key entries.
  double keyDistanceSq(std::size_t idx, const float* key,
                       double bound = std::numeric_limits<double>::infinity()) const {
    const float* k = keys.data() + idx * dim;
    const float limit = bound < static_cast<double>(std::numeric_limits<float>::max())
                            ? static_cast<float>(bound)
                            : std::numeric_limits<float>::infinity();
    using Block = Eigen::Map<const Eigen::Matrix<float, 8, 1>, Eigen::Unaligned>;
    float s = 0.0f;
    std::size_t d = 0;
    for (; d + 8 <= dim; d += 8) {
      s += (Block(key + d) - Block(k + d)).squaredNorm();
      if (s >= limit) return s;
    }
    for (; d < dim; ++d) {
      const float diff = key[d] - k[d];
      s += diff * diff;
    }
    return s;
  }

  // Full retrieval-key distance: the descriptor key part plus TBV's odometry coordinate (the query
  // has 0 there).
  KeyHit hit(std::size_t idx, double key_sq, const Eigen::Vector3d& position_m, double travelled_now_m) const {
    KeyHit h;
    h.database_index = idx;
    h.key_distance_sq = key_sq;
    if (config.coupling == Coupling::Odometry) {
      h.d_odom = dOdom(idx, position_m, travelled_now_m);
      const double o = config.odom_key_weight * h.d_odom;
      h.key_distance_sq += o * o;
    }
    return h;
  }

  std::vector<KeyHit> search(const Eigen::VectorXf& query_key, const Eigen::Vector3d& position_m,
                             double travelled_now_m, std::size_t count, KeyIndex index) const {
    if (have_dim && static_cast<std::size_t>(query_key.size()) != dim)
      throw std::invalid_argument("retrieval: query key of size " + std::to_string(query_key.size()) +
                                  ", the database's keys have size " + std::to_string(dim));
    const std::size_t n_eligible = eligible(travelled_now_m);
    const float* key = query_key.data();
    // A descriptor without a compact key: every eligible entry is compared in full.
    if (dim == 0) count = n_eligible;
    bool use_tree = tree != nullptr && count > 0;
    if (index == KeyIndex::BruteForce) use_tree = false;
    // Auto never uses the tree with odometry coupling: the exact joint search has to expand the
    // key neighbourhood until the odometry term is bounded, which measured 5-13x slower
    // than brute force at every database size (see README.md).
    if (index == KeyIndex::Auto &&
        (config.coupling == Coupling::Odometry || n_eligible < static_cast<std::size_t>(config.kd_min_size)))
      use_tree = false;

    if (!use_tree) {
      TopK top(count);
      for (std::size_t i = 0; i < n_eligible; ++i) {
        const double key_sq = keyDistanceSq(i, key, top.worst());
        // The odometry term only adds, so skip its exp() when the key part alone cannot enter.
        if (key_sq >= top.worst()) continue;
        top.insert(hit(i, key_sq, position_m, travelled_now_m));
      }
      return std::move(top.hits());
    }

    // Entries added after the last build: brute force.
    const std::size_t n_tree = indexed();
    TopK tail(count);
    for (std::size_t i = n_tree; i < n_eligible; ++i)
      tail.insert(hit(i, keyDistanceSq(i, key), position_m, travelled_now_m));

    // The tree orders by the descriptor key only, while the retrieval key adds a non-negative odometry
    // coordinate and some tree entries may be excluded. Ask for k key neighbours, doubling k
    // until the k-th key distance is no smaller than the current count-th key distance: every
    // entry not returned then has a key distance at least that large, so the result is exact.
    std::size_t k = std::min(n_tree, std::max<std::size_t>(count, 16));
    std::vector<std::uint32_t> idx;
    std::vector<float> dist_sq;
    while (true) {
      idx.resize(k);
      dist_sq.resize(k);
      const std::size_t found = tree->knnSearch(key, k, idx.data(), dist_sq.data());
      TopK top = tail;
      for (std::size_t r = 0; r < found; ++r)
        if (idx[r] < n_eligible) top.insert(hit(idx[r], dist_sq[r], position_m, travelled_now_m));
      const bool exhausted = found < k || k >= n_tree;
      if (exhausted || (top.full() && static_cast<double>(dist_sq[found - 1]) >= top.worst()))
        return std::move(top.hits());
      k = std::min(n_tree, 2 * k);
    }
  }
};

PlaceRetriever::PlaceRetriever(const Descriptor& descriptor, RetrievalConfig config)
    : impl_(std::make_unique<Impl>(descriptor, std::move(config))) {}
PlaceRetriever::~PlaceRetriever() = default;
PlaceRetriever::PlaceRetriever(PlaceRetriever&&) noexcept = default;
PlaceRetriever& PlaceRetriever::operator=(PlaceRetriever&&) noexcept = default;

const RetrievalConfig& PlaceRetriever::config() const { return impl_->config; }
std::size_t PlaceRetriever::size() const { return impl_->entries.size(); }
std::size_t PlaceRetriever::eligibleCount(double travelled_now_m) const { return impl_->eligible(travelled_now_m); }
void PlaceRetriever::rebuildIndex() { impl_->rebuild(); }

void PlaceRetriever::add(PlaceDescriptor d, const Eigen::Vector3d& position_m, double distance_travelled_m) {
  Impl& m = *impl_;
  const std::size_t key_size = static_cast<std::size_t>(d.key.size());
  if (m.have_dim && key_size != m.dim)
    throw std::invalid_argument("retrieval: a descriptor key of size " + std::to_string(key_size) +
                                " after keys of size " + std::to_string(m.dim) +
                                " (one descriptor configuration per database)");
  if (!std::isfinite(distance_travelled_m) || (!m.travelled_m.empty() && distance_travelled_m < m.travelled_m.back()))
    throw std::invalid_argument(
        "retrieval: keyframes must be added in odometry order (distance "
        "travelled " +
        std::to_string(distance_travelled_m) + " m after " +
        (m.travelled_m.empty() ? std::string("none") : std::to_string(m.travelled_m.back())) + " m)");
  if (!m.have_dim) {
    m.dim = key_size;
    m.cloud.dim = key_size;
    m.have_dim = true;
  }
  m.keys.insert(m.keys.end(), d.key.data(), d.key.data() + d.key.size());
  m.travelled_m.push_back(distance_travelled_m);
  m.entries.push_back({std::move(d), position_m});

  if (m.config.index == KeyIndex::BruteForce || m.dim == 0) return;
  const std::size_t n = m.entries.size();
  if (m.config.index == KeyIndex::Auto &&
      (m.config.coupling == Coupling::Odometry || n < static_cast<std::size_t>(m.config.kd_min_size)))
    return;  // auto would not search the tree: do not pay for building it
  const std::size_t tail = n - m.indexed();
  if (tail >= std::max<std::size_t>(static_cast<std::size_t>(m.config.kd_rebuild_min), m.indexed() / 8)) m.rebuild();
}

std::vector<KeyHit> PlaceRetriever::keySearch(const Eigen::VectorXf& key, const Eigen::Vector3d& position_m,
                                              double travelled_now_m, std::size_t count, KeyIndex index) const {
  return impl_->search(key, position_m, travelled_now_m, count, index);
}

std::vector<LoopCandidate> PlaceRetriever::query(const PlaceDescriptor& q, const Eigen::Vector3d& position_m,
                                                 double travelled_now_m) const {
  return query(std::vector<PlaceDescriptor>{q}, position_m, travelled_now_m);
}

std::vector<LoopCandidate> PlaceRetriever::query(const std::vector<PlaceDescriptor>& queries,
                                                 const Eigen::Vector3d& position_m, double travelled_now_m) const {
  const Impl& m = *impl_;
  const bool coupled = m.config.coupling == Coupling::Odometry;
  auto rankOf = [coupled](const LoopCandidate& c) { return coupled ? c.joint_cost : c.d_sc; };

  std::map<std::size_t, LoopCandidate> best;  // per database entry: its best augmentation
  for (const PlaceDescriptor& q : queries) {
    const auto hits =
        m.search(q.key, position_m, travelled_now_m, static_cast<std::size_t>(m.config.key_candidates), m.config.index);
    for (const KeyHit& h : hits) {
      const auto& e = m.entries[h.database_index];
      const Descriptor::Match match = m.descriptor->compare(q, e.descriptor);
      LoopCandidate c;
      c.keyframe_id = e.descriptor.keyframe_id;
      c.stamp_ns = e.descriptor.stamp_ns;
      c.database_index = h.database_index;
      c.d_sc = match.distance;
      c.d_odom = m.dOdom(h.database_index, position_m, travelled_now_m);  // reported in both modes
      c.joint_cost = c.d_sc + c.d_odom;
      c.key_distance = std::sqrt(h.key_distance_sq);
      c.yaw_rad = match.yaw_rad;
      c.lateral_offset_m = q.lateral_offset_m;
      c.T_query_candidate = Eigen::Translation3d(0.0, q.lateral_offset_m, 0.0) *
                            Eigen::AngleAxisd(-match.yaw_rad, Eigen::Vector3d::UnitZ());
      auto it = best.find(h.database_index);
      if (it == best.end() || rankOf(c) < rankOf(it->second)) best[h.database_index] = c;
    }
  }

  std::vector<LoopCandidate> out;
  out.reserve(best.size());
  for (auto& [idx, c] : best)
    if (!coupled || c.d_odom <= m.config.max_d_odom) out.push_back(c);
  std::sort(out.begin(), out.end(), [&](const LoopCandidate& a, const LoopCandidate& b) {
    const double ra = rankOf(a), rb = rankOf(b);
    return ra < rb || (ra == rb && a.database_index < b.database_index);
  });
  if (out.size() > static_cast<std::size_t>(m.config.candidates))
    out.resize(static_cast<std::size_t>(m.config.candidates));
  return out;
}

void addRetrievalParams(ParamSchema& s) {
  const RetrievalConfig r;
  s.add("coupling", "odometry", "",
        "odometry: TBV's joint key [descriptor key, w·d_odom] and cost d_sc + d_odom (d_sc: the descriptor's "
        "distance); none: original ScanContext (key neighbours ranked by d_sc).")
      .choices({"odometry", "none"});
  s.add("exclusion_distance_m", r.exclusion_distance_m, "m",
        "Keyframes become candidates once this distance has been travelled since them.")
      .min(0.0);
  s.add("odom_slack_m", r.odom_slack_m, "m", "Displacement from the odometry prior that costs nothing.").min(0.0);
  s.add("odom_sigma", r.odom_sigma, "", "Drift per distance travelled that d_odom tolerates (TBV 0.05).").min(1e-9);
  s.add("odom_key_weight", r.odom_key_weight, "", "Weight of d_odom in the retrieval key (TBV 10).").min(0.0);
  s.add("key_candidates", r.key_candidates, "", "Retrieval-key neighbours compared with the full descriptor.")
      .range(1, 100000);
  s.add("candidates", r.candidates, "", "Candidates returned per query (1 or 3 in the paper).").range(1, 1000);
  s.add("max_d_odom", r.max_d_odom, "", "Candidates with d_odom above this are dropped (1 keeps all).").range(0.0, 1.0);
  s.add("key_index", "auto", "",
        "Descriptor-key search: auto (brute force below kd_min_size entries), kdtree, brute_force.")
      .choices({"auto", "kdtree", "brute_force"});
  s.add("kd_min_size", r.kd_min_size, "",
        "Eligible entries from which auto uses the KD-tree with coupling none (no crossover measured up to 10 000).")
      .min(0);
}

RetrievalConfig retrievalConfigFromParams(const Params& p) {
  RetrievalConfig r;
  r.coupling = couplingFromString(p.getString("coupling"));
  r.exclusion_distance_m = p.getDouble("exclusion_distance_m");
  r.odom_slack_m = p.getDouble("odom_slack_m");
  r.odom_sigma = p.getDouble("odom_sigma");
  r.odom_key_weight = p.getDouble("odom_key_weight");
  r.key_candidates = p.getInt("key_candidates");
  r.candidates = p.getInt("candidates");
  r.max_d_odom = p.getDouble("max_d_odom");
  r.index = keyIndexFromString(p.getString("key_index"));
  r.kd_min_size = p.getInt("kd_min_size");
  r.validate();
  return r;
}

}  // namespace rslam::loop
