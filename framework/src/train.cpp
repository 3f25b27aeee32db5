// rslam train: learning the two classifiers of the paper's introspection from a pipeline run.
//   alignment — the run's odometry keyframes feed the train.alignment sink (self-supervised:
//               odometry-aligned pairs vs the same pairs disturbed), which fits and saves the model,
//               or with --evaluate scores a trained model on this run's data (a held-out seed).
//   loops     — the run's loop node records every candidate without a verifier; candidates are
//               labelled from ground truth by the TBV rule (true within 6 m, or with --label
//               across_axis within 6 m across a tunnel's unobservable axis; a true candidate is
//               kept only when its registration lands within 4 m (across an axis the registration
//               reported unobservable, if any) and 2.5° of the true relative
//               pose), and a classifier over [d_odom, d_sc, d_align] is fitted and saved. With
//               --seeds the collection runs once per seed (the source's seed) and all are pooled.
#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <iomanip>
#include <map>
#include <iostream>
#include <set>
#include <sstream>

#include "rslam/eval/metrics.hpp"
#include "rslam/io/roc.hpp"
#include "rslam/framework/commands.hpp"
#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/framework/registry.hpp"
#include "model_provenance.hpp"

namespace fs = boost::filesystem;

namespace rslam {
namespace {

// A context for a component created outside a run (the classifier trained from loops.csv data).
class CommandContext : public Context {
 public:
  explicit CommandContext(std::string dir) : dir_(std::move(dir)) {}
  std::uint64_t seed() const override { return 0; }
  const std::string& nodeName() const override { return name_; }
  void log(LogLevel, const std::string& message) override { std::cerr << "rslam train: " << message << "\n"; }
  std::string resolvePath(const std::string& p) const override { return p; }
  std::string runDirectory() const override { return dir_; }
  std::shared_ptr<Plugin> createPlugin(const std::string&, Role, const std::string&) override {
    throw std::runtime_error("nested components are not available here");
  }
  void count(const std::string&, double) override {}

 private:
  std::string dir_;
  std::string name_ = "train";
};

std::string yamlList(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "]";
}

std::string firstNodeOfRole(const PipelineSpec& spec, Role role) {
  for (const auto& n : spec.nodes)
    if (n.descriptor->role == role) return n.name;
  return "";
}

// Keeps only `keep` and the nodes it depends on (a training run needs no back end).
void pruneTo(ConfigNode& root, const PipelineSpec& spec, const std::string& keep) {
  std::set<std::string> needed{keep};
  for (auto it = spec.nodes.rbegin(); it != spec.nodes.rend(); ++it) {
    if (!needed.count(it->name)) continue;
    // A feedback edge (e.g. the pose graph's estimate) is not a dependency: the node runs without it.
    for (const auto& e : spec.edges)
      if (!e.feedback && spec.nodes[e.consumer].name == it->name) needed.insert(spec.nodes[e.producer].name);
  }
  ConfigNode* nodes = root.find("nodes");
  std::vector<ConfigNode> kept;
  for (const auto& n : nodes->items)
    if (n.find("name") && needed.count(n.find("name")->scalar)) kept.push_back(n);
  for (auto& n : kept) {
    auto& entries = n.entries;
    entries.erase(std::remove_if(entries.begin(), entries.end(), [](const auto& kv) { return kv.first == "feedback"; }),
                  entries.end());
  }
  nodes->items = kept;
}

std::string provenanceOf(const TrainArgs& a) {
  std::ostringstream os;
  os << "rslam train " << a.kind << " " << a.config;
  // Everything that changes what is trained, so that the recorded command remakes the model.
  if (!a.node.empty()) os << " --node " << a.node;
  if (a.kind == "loops" && a.label != "distance") os << " --label " << a.label;
  if (a.kind == "loops" && a.features != std::vector<std::string>{"d_odom", "d_sc", "d_align"})
    for (const auto& f : a.features) os << " --features " << f;
  for (const auto& o : a.overrides) os << " --set " << o;
  for (std::size_t i = 0; i < a.seeds.size(); ++i) os << (i ? "," : " --seeds ") << a.seeds[i];
  return os.str();
}

// What the model's samples were made from, appended to its provenance after the first line
// (Classifier::save takes one string): the data node's source, world, sensor profile, detection
// model and seeds, read from the validated pipeline (`probe`: overrides applied), so the record is
// what ran, not what the command line spelled.
std::string dataProvenance(const PipelineSpec& probe, const std::string& source,
                           const std::vector<std::uint64_t>& seeds) {
  const detail::DataDescription d = detail::describeData(probe, source);
  std::vector<std::string> seed_text;
  for (const std::uint64_t s : seeds) seed_text.push_back(std::to_string(s));
  if (seeds.empty() && !d.seed.empty()) seed_text.push_back(d.seed);
  return "\ndata: " + detail::dataYaml(d, seed_text);
}

// Ground truth interpolated at every stamp asked for, in one association pass.
std::map<StampNs, Eigen::Isometry3d> gtPosesAt(const std::vector<StampedPose>& gt, std::vector<StampNs> stamps) {
  std::sort(stamps.begin(), stamps.end());
  stamps.erase(std::unique(stamps.begin(), stamps.end()), stamps.end());
  std::vector<StampedPose> query;
  for (StampNs t : stamps) query.push_back({t, Eigen::Isometry3d::Identity()});
  eval::AssociationOptions o;
  o.method = eval::AssociationMethod::Interpolate;
  std::map<StampNs, Eigen::Isometry3d> out;
  for (const auto& p : eval::associate(gt, query, o).pairs) out[p.stamp_ns] = p.T_world_base_gt;
  return out;
}

// The data run's folder: --run-dir, or beside the output ("model.yaml" → "model.run").
// A recorded candidate feature, or 0 when the node did not record it.
double featureOr(const LoopCandidate& c, const std::string& name) {
  auto it = std::find_if(c.features.begin(), c.features.end(), [&](const auto& kv) { return kv.first == name; });
  return it == c.features.end() ? 0.0 : it->second;
}

RunOptions runOptionsFor(const TrainArgs& a) {
  RunOptions options;
  const fs::path out(a.out);
  options.out_dir = a.run_dir.empty() ? (out.parent_path() / (out.stem().string() + ".run")).string() : a.run_dir;
  options.quiet = a.quiet;
  // The data run is a by-product of training, replaced on every training (emptied first, and only
  // if it looks like a run folder), so a re-run never mixes with the previous one.
  options.overwrite = true;
  if (!a.cache_dir.empty()) options.cache_dir = fs::absolute(a.cache_dir).lexically_normal().string();
  return options;
}

// `--set` paths under this node name reach the appended train.alignment sink (e.g. its
// min_pair_distance_m): they are applied after the sink is added, the others to the config first.
constexpr const char* kAlignmentTrainerNode = "train_alignment";

bool targetsAlignmentTrainer(const std::string& override_text) {
  return override_text.rfind(std::string("nodes.") + kAlignmentTrainerNode + ".", 0) == 0;
}

int trainAlignment(const TrainArgs& a, ConfigNode root, std::ostream& out, std::ostream& err) {
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, a.config)));
  PipelineSpec probe = buildPipeline(root, a.config, registry);
  const std::string odom = firstNodeOfRole(probe, Role::Odometry);
  if (odom.empty()) throw ConfigError(a.config + ": train alignment needs a pipeline with an odometry node");
  pruneTo(root, probe, odom);
  // One classifier per feature set; with several sets --out (and --evaluate) name folders.
  const bool evaluate = !a.evaluate_model.empty();
  std::vector<std::pair<std::string, std::vector<std::string>>> sets = a.feature_sets;
  const bool many = !sets.empty();
  if (!many) sets.push_back({"", a.features});
  std::ostringstream classifiers, outs;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const auto& [name, features] = sets[k];
    const std::string model = many ? (fs::absolute(a.evaluate_model) / ("alignment_" + name + ".yaml")).string()
                                   : fs::absolute(a.evaluate_model).string();
    const std::string file =
        many ? (fs::absolute(a.out) / ((evaluate ? "roc_" : "alignment_") + name + (evaluate ? ".json" : ".yaml")))
                   .string()
             : fs::absolute(a.out).string();
    classifiers << (k ? ", " : "") << "{plugin: " << a.classifier << ", params: {features: " << yamlList(features)
                << (evaluate ? ", model: \"" + model + "\"" : "") << "}}";
    outs << (k ? ", " : "") << "\"" << file << "\"";
  }
  if (many) fs::create_directories(a.out);
  std::ostringstream node;
  node << "{name: " << kAlignmentTrainerNode << ", plugin: train.alignment, inputs: [" << odom
       << ".keyframe], params: {"
       << "mode: " << (evaluate ? "evaluate" : "train") << ", out: [" << outs.str() << "], "
       << "provenance: " << detail::yamlDoubleQuoted(provenanceOf(a) + dataProvenance(probe, "", {}))
       << ", quality: " << yamlList(a.quality) << ", "
       << (a.samples_csv.empty() ? "" : "samples_csv: \"" + fs::absolute(a.samples_csv).string() + "\", ")
       << "classifiers: [" << classifiers.str() << "]}}";
  root.find("nodes")->items.push_back(parseYaml(node.str(), "rslam train alignment"));
  for (const auto& o : a.overrides)
    if (targetsAlignmentTrainer(o)) applyOverride(root, o);
  PipelineSpec spec = buildPipeline(root, a.config, registry);
  const RunOptions options = runOptionsFor(a);
  const RunResult r = runPipeline(spec, registry, options);
  if (!r.ok) {
    err << "rslam: training run failed: " << r.error << "\n";
    return r.signal ? 128 + r.signal : r.output_folder_error ? 2 : 1;
  }
  out << (evaluate ? "evaluated " : "trained ") << sets.size() << " classifier(s) on "
      << r.counters.at(kAlignmentTrainerNode).at("samples") << " samples; " << (evaluate ? "reports in " : "models in ")
      << a.out << " (AUROC per classifier in " << r.run_dir << "/log.txt)\nrun folder " << r.run_dir << "\n";
  return 0;
}

// Loop candidates labelled by the TBV rule, pooled over the collection runs.
struct LabelledCandidates {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  std::size_t dropped_bad_registration = 0, no_truth = 0;
};

// Labels the candidates node `loop` recorded in run `r` (true within 6 m of ground truth — with
// `across_axis`, measured across the registration's unobservable translation axis where it reported
// one; a true candidate whose registration landed > 4 m / 2.5° off is dropped) and appends them to
// `out`.
void labelCandidates(const RunResult& r, const std::string& loop, const std::vector<std::string>& features,
                     bool across_axis, LabelledCandidates& out) {
  std::vector<StampedPose> gt = r.ground_truth;
  std::sort(gt.begin(), gt.end(), [](const auto& x, const auto& y) { return x.stamp_ns < y.stamp_ns; });
  std::vector<StampNs> stamps;
  for (const auto& [node, c] : r.loop_candidates) stamps.insert(stamps.end(), {c.query_stamp_ns, c.candidate_stamp_ns});
  const auto truth = gtPosesAt(gt, stamps);
  for (const auto& [node, c] : r.loop_candidates) {
    if (node != loop) continue;  // another loop node's candidates (it kept its own verifier)
    const auto q = truth.find(c.query_stamp_ns), k = truth.find(c.candidate_stamp_ns);
    if (q == truth.end() || k == truth.end()) {
      ++out.no_truth;
      continue;
    }
    const Eigen::Isometry3d T_true = q->second.inverse() * k->second;
    // The unobservable translation axis the registration reported (candidate frame), if any.
    const Eigen::Vector3d axis(featureOr(c, "reg_unobservable_axis_x"), featureOr(c, "reg_unobservable_axis_y"),
                               featureOr(c, "reg_unobservable_axis_z"));
    const bool has_axis = axis.norm() > 0.5;
    Eigen::Vector3d t_true = T_true.translation();  // query frame
    if (across_axis && has_axis) {
      const Eigen::Vector3d a = T_true.linear() * axis.normalized();  // the axis in the query frame
      t_true -= t_true.dot(a) * a;
    }
    const bool near = t_true.norm() < 6.0;
    if (near) {
      const Eigen::Isometry3d E = T_true.inverse() * c.T_query_candidate;
      const double rot_deg = Eigen::AngleAxisd(E.linear()).angle() * 180.0 / M_PI;
      // Along an axis the registration reported unobservable (a tunnel's) it kept its guess and
      // claims nothing: judge the translation error only across it.
      Eigen::Vector3d e = E.translation();
      if (has_axis) e -= e.dot(axis.normalized()) * axis.normalized();
      if (e.norm() > 4.0 || rot_deg > 2.5) {
        ++out.dropped_bad_registration;
        continue;
      }
    }
    std::vector<double> row;
    for (const auto& f : features) {
      auto it = std::find_if(c.features.begin(), c.features.end(), [&](const auto& kv) { return kv.first == f; });
      if (it == c.features.end())
        throw std::runtime_error("candidate feature '" + f + "' was not recorded by node '" + node + "'");
      row.push_back(it->second);
    }
    out.x.push_back(row);
    out.y.push_back(near ? 1 : 0);
  }
}

// The source node whose `seed` --seeds sets (the simulator has one; a recording does not).
std::string seededSource(const PipelineSpec& probe, const std::string& config) {
  std::string have;
  for (const auto& n : probe.nodes) {
    if (n.descriptor->role != Role::Source) continue;
    if (n.descriptor->schema.find("seed")) return n.name;
    have += (have.empty() ? "" : ", ") + n.name + " (" + n.descriptor->name + ")";
  }
  throw ConfigError(config + ": --seeds needs a source node with a 'seed' parameter; source nodes: " +
                    (have.empty() ? "none" : have));
}

// The classifier plugin a.classifier over a.features, configured, untrained.
std::shared_ptr<Classifier> makeClassifier(const TrainArgs& a, PluginRegistry& registry, Context& ctx) {
  const PluginDescriptor& d = registry.find(a.classifier);
  std::vector<std::string> problems;
  const ConfigNode params = parseYaml("{features: " + yamlList(a.features) + "}", "rslam train loops");
  Params validated = validateParams(&params, d.schema, "classifier " + a.classifier, problems, registry);
  if (!problems.empty()) throw ConfigError(problems);
  auto classifier = std::dynamic_pointer_cast<Classifier>(registry.create(a.classifier));
  if (!classifier) throw PluginError("'" + a.classifier + "' is not a classifier");
  classifier->configure(validated, ctx);
  return classifier;
}

int trainLoops(const TrainArgs& a, ConfigNode root, std::ostream& out, std::ostream& err) {
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, a.config)));
  PipelineSpec probe = buildPipeline(root, a.config, registry);
  const std::string loop = a.node.empty() ? firstNodeOfRole(probe, Role::LoopDetector) : a.node;
  if (loop.empty()) throw ConfigError(a.config + ": train loops needs a pipeline with a loop node");
  if (!a.node.empty()) {
    const auto& nodes = probe.nodes;
    const bool found = std::any_of(nodes.begin(), nodes.end(), [&](const auto& n) {
      return n.name == a.node && n.descriptor->role == Role::LoopDetector;
    });
    if (!found) {
      std::string have;
      for (const auto& n : nodes)
        if (n.descriptor->role == Role::LoopDetector) have += (have.empty() ? "" : ", ") + n.name;
      throw ConfigError(a.config + ": --node " + a.node + ": no loop node of that name; loop nodes: " + have);
    }
  }
  const std::string source = a.seeds.empty() ? "" : seededSource(probe, a.config);
  applyOverride(root, "nodes." + loop + ".params.verifier=none");
  LabelledCandidates data;
  std::vector<std::string> run_dirs;
  const RunOptions base = runOptionsFor(a);
  const std::vector<std::uint64_t> seeds = a.seeds.empty() ? std::vector<std::uint64_t>{0} : a.seeds;
  for (const std::uint64_t seed : seeds) {
    ConfigNode seeded = root;
    RunOptions options = base;
    if (!a.seeds.empty()) {
      applyOverride(seeded, "nodes." + source + ".params.seed=" + std::to_string(seed));
      options.out_dir = (fs::path(base.out_dir) / ("seed-" + std::to_string(seed))).string();
    }
    PipelineSpec spec = buildPipeline(seeded, a.config, registry);
    const RunResult r = runPipeline(spec, registry, options);
    const std::string which = a.seeds.empty() ? "" : " (seed " + std::to_string(seed) + ")";
    if (!r.ok) {
      err << "rslam: collection run" << which << " failed: " << r.error << "\n";
      return r.signal ? 128 + r.signal : r.output_folder_error ? 2 : 1;
    }
    if (r.ground_truth.empty()) {
      err << "rslam: train loops needs ground truth, and the run" << which << " had none\n";
      return 2;
    }
    labelCandidates(r, loop, a.features, a.label == "across_axis", data);
    run_dirs.push_back(r.run_dir);
  }
  const auto& x = data.x;
  const auto& y = data.y;
  const auto positives = static_cast<std::size_t>(std::count(y.begin(), y.end(), 1));
  if (positives == 0 || positives == y.size()) {
    err << "rslam: train loops: " << y.size() << " labelled candidates with " << positives
        << " true loops: both classes are needed (use a longer run or another sequence)\n";
    return 1;
  }
  CommandContext ctx(run_dirs.front());
  const std::shared_ptr<Classifier> classifier = makeClassifier(a, registry, ctx);
  classifier->train(x, y);
  std::vector<double> scores;
  std::vector<bool> pos;
  for (std::size_t i = 0; i < x.size(); ++i) {
    scores.push_back(classifier->score(x[i]));
    pos.push_back(y[i] == 1);
  }
  const double auroc = io::computeRoc(scores, pos).auroc;
  // The verifier's threshold that accepts no false candidate of the training data: a class-
  // balanced model need not put true loops above the paper's 0.9, and the threshold is then chosen
  // here, on the training seed, never on evaluation data.
  double max_negative_p = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (y[i] == 0) max_negative_p = std::max(max_negative_p, classifier->probability(x[i]));
  classifier->save(a.out, provenanceOf(a) + " (" + std::to_string(x.size()) + " candidates, " +
                              std::to_string(positives) + " true; training AUROC " + std::to_string(auroc) + ")" +
                              dataProvenance(probe, source, a.seeds));
  out << "trained " << a.classifier << " " << yamlList(a.features) << " on " << x.size() << " candidates (" << positives
      << " true loops; " << data.dropped_bad_registration << " true candidates dropped: registration > 4 m / 2.5° off; "
      << data.no_truth << " without ground truth"
      << (a.seeds.size() > 1 ? "; " + std::to_string(a.seeds.size()) + " seeds" : "") << "); training AUROC " << auroc
      << "\nno false candidate of the training data above probability " << max_negative_p << "\nmodel " << a.out
      << "\nrun folder " << (run_dirs.size() > 1 ? fs::path(base.out_dir).string() : run_dirs.front()) << "\n";
  return 0;
}

}  // namespace

int commandTrain(const TrainArgs& args, std::ostream& out, std::ostream& err) {
  try {
    ConfigNode root = loadConfigFile(args.config);
    for (const auto& o : args.overrides)
      if (!(args.kind == "alignment" && targetsAlignmentTrainer(o))) applyOverride(root, o);
    if (!args.out.empty() && !fs::path(args.out).parent_path().empty())
      fs::create_directories(fs::path(args.out).parent_path());
    if (args.kind == "alignment") return trainAlignment(args, root, out, err);
    if (args.kind == "loops") return trainLoops(args, root, out, err);
    err << "rslam: train: unknown kind '" << args.kind << "' (alignment or loops)\n";
    return 2;
  } catch (const ConfigError& e) {
    err << "rslam: " << args.config << ":\n";
    for (const auto& p : e.problems()) err << "  - " << p << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "rslam: train " << args.kind << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rslam
