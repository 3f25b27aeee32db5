// train.alignment — collects odometry keyframes and, at the end of the run, builds the paper's
// self-supervised alignment samples (consecutive keyframes aligned by odometry = positive; the
// same pair with small / medium / large disturbances = negative), evaluates the configured
// quality measures on them, and either trains the classifier and saves the model (mode train) or
// scores a trained model on them and writes ROC/AUROC (mode evaluate: use another seed or
// sequence than the one trained on).
#include <rslam/param_binding.hpp>
#include <rslam/sdk.hpp>

#include <fstream>

#include "rslam/io/json.hpp"
#include "rslam/io/roc.hpp"
#include "rslam/quality/training_samples.hpp"

namespace {

using namespace rslam;

class TrainAlignment : public Sink {
 public:
  static ParamSchema schema() {
    ParamSchema s;
    const TrainAlignment defaults;
    binding().declare(s, defaults);
    return s;
  }

  void configure(const Params& p, Context& ctx) override {
    ctx_ = &ctx;
    binding().readInto(p, *this);
    for (const auto& q : quality_specs_) qualities_.push_back(ctx.create<Quality>(q.plugin, q.params_yaml));
    for (const auto& c : classifier_specs_) classifiers_.push_back(ctx.create<Classifier>(c.plugin, c.params_yaml));
    if (classifiers_.empty() || outs_.size() != classifiers_.size())
      throw std::invalid_argument("'out' needs one file per classifier: " + std::to_string(classifiers_.size()) +
                                  " classifiers, " + std::to_string(outs_.size()) + " files");
    for (auto& o : outs_) o = ctx.resolvePath(o);
    if (!samples_csv_.empty()) samples_csv_ = ctx.resolvePath(samples_csv_);
  }

  std::vector<PortSpec> inputs() const override { return {{"keyframe", DataKind::Keyframe, "odometry keyframes"}}; }

  void process(std::size_t, const Message& msg, Emitter&) override {
    const auto kf = msg.share<Keyframe>();
    quality::TrainingKeyframe t;
    t.id = kf->id;
    t.T_world_base = kf->T_world_base;
    t.data.surface_points = kf->surface_points;
    t.data.cloud = kf->cloud;
    keyframes_.push_back(std::move(t));
  }

  void finish(Emitter&) override {
    std::vector<std::shared_ptr<const Quality>> qualities(qualities_.begin(), qualities_.end());
    const quality::SampleSet set = quality::generateAlignmentSamples(keyframes_, qualities, options_);
    if (!samples_csv_.empty()) quality::writeSamplesCsv(samples_csv_, set);
    if (set.samples.empty())
      throw std::runtime_error("no training samples: the run produced fewer than two usable keyframes");
    ctx_->count("samples", static_cast<double>(set.samples.size()));
    for (std::size_t k = 0; k < classifiers_.size(); ++k) fitOrScore(*classifiers_[k], outs_[k], set);
  }

  // The classifier's features, picked by name from the generated measures; then train and save,
  // or score and report.
  void fitOrScore(Classifier& classifier, const std::string& out, const quality::SampleSet& set) {
    std::vector<std::size_t> columns;
    for (const auto& name : classifier.featureNames()) {
      auto it = std::find(set.feature_names.begin(), set.feature_names.end(), name);
      if (it == set.feature_names.end()) {
        std::string have;
        for (const auto& f : set.feature_names) have += (have.empty() ? "" : ", ") + f;
        throw std::runtime_error("classifier feature '" + name + "' is not among the measures (" + have +
                                 "): add the quality plugin that computes it");
      }
      columns.push_back(static_cast<std::size_t>(it - set.feature_names.begin()));
    }
    std::vector<std::vector<double>> x;
    std::vector<int> y;
    for (const auto& s : set.samples) {
      std::vector<double> row;
      for (std::size_t c : columns) row.push_back(s.features[c]);
      x.push_back(std::move(row));
      y.push_back(s.label);
    }
    if (!evaluate_) classifier.train(x, y);
    std::vector<double> scores;
    std::vector<bool> positive;
    for (std::size_t i = 0; i < x.size(); ++i) {
      scores.push_back(classifier.score(x[i]));
      positive.push_back(y[i] == 1);
    }
    const auto roc = io::computeRoc(scores, positive);
    std::string names;
    for (const auto& f : classifier.featureNames()) names += (names.empty() ? "" : ",") + f;
    if (!evaluate_) {
      // The summary ends the origin, the provenance's first line; what follows it (the training
      // data's description, which `rslam train` appends) is passed on as it came.
      const std::size_t nl = std::min(provenance_.find('\n'), provenance_.size());
      classifier.save(out, provenance_.substr(0, nl) + " (" + std::to_string(x.size()) + " samples, training AUROC " +
                               std::to_string(roc.auroc) + ")" + provenance_.substr(nl));
      ctx_->log(LogLevel::Info, "[" + names + "] trained on " + std::to_string(x.size()) + " samples (" +
                                    std::to_string(roc.positives) + " aligned), training AUROC " +
                                    std::to_string(roc.auroc) + "; model " + out);
      return;
    }
    io::JsonWriter j(2);
    j.beginObject();
    j.field("auroc", roc.auroc);
    j.field("samples", x.size());
    j.field("positives", roc.positives);
    j.field("negatives", roc.negatives);
    j.field("features", classifier.featureNames());
    j.key("roc").beginArray();
    for (const auto& pt : roc.points) {
      j.beginObject();
      j.field("fpr", pt.false_positive_rate);
      j.field("tpr", pt.true_positive_rate);
      j.endObject();
    }
    j.endArray();
    j.endObject();
    std::ofstream f(out);
    if (!f) throw std::runtime_error("cannot write '" + out + "'");
    f << j.str() << "\n";
    ctx_->log(LogLevel::Info, "[" + names + "] held-out AUROC " + std::to_string(roc.auroc) + " over " +
                                  std::to_string(x.size()) + " samples; report " + out);
  }

 private:
  // Every parameter, components included, bound to this plugin's members (defaults: their initial
  // values).
  static const ParamBinding<TrainAlignment>& binding() {
    static const ParamBinding<TrainAlignment> bound = [] {
      ParamBinding<TrainAlignment> b;
      b.addChoice(
          "mode", [](auto& o) -> auto& { return o.evaluate_; },
          std::vector<std::pair<std::string, bool>>{{"train", false}, {"evaluate", true}},
          "train: fit and save the classifier; evaluate: score a trained model.");
      b.addComponentList(
          "quality", [](auto& o) -> auto& { return o.quality_specs_; }, Role::Quality,
          "Measures computed for each sample.");
      b.addComponentList(
          "classifiers", [](auto& o) -> auto& { return o.classifier_specs_; }, Role::Classifier,
          "The classifiers (e.g. CorAl-only, CFEAR-only, combined): each one's `features` choose among "
          "the measures; in evaluate mode each one's `model` is scored. All see the same samples.");
      b.add(
          "out", [](auto& o) -> auto& { return o.outs_; }, "path",
          "One file per classifier — train: the model to write; evaluate: the JSON report (AUROC, ROC points).");
      b.add(
          "samples_csv", [](auto& o) -> auto& { return o.samples_csv_; }, "path",
          "Also write every sample (features, label, pair, perturbation) here; empty: no.");
      b.add(
           "min_pair_distance_m", [](auto& o) -> auto& { return o.options_.min_pair_distance_m; }, "m",
           "Consecutive keyframes closer than this are not paired.")
          .min(0.0);
      b.add(
          "provenance", [](auto& o) -> auto& { return o.provenance_; }, "",
          "Free text stored in the model: how it was made (the command adds it).");
      return b;
    }();
    return bound;
  }

  Context* ctx_ = nullptr;
  bool evaluate_ = false;
  // The components as configured, created in configure(); the initial plugin names are the defaults.
  std::vector<ComponentRef> quality_specs_ = {ComponentRef{"quality.cfear", ""}, ComponentRef{"quality.coral", ""}};
  std::vector<ComponentRef> classifier_specs_ = {ComponentRef{"classifier.logistic_regression", ""}};
  std::vector<std::shared_ptr<Quality>> qualities_;
  std::vector<std::shared_ptr<Classifier>> classifiers_;
  std::vector<std::string> outs_;
  std::string samples_csv_, provenance_;
  quality::SampleGeneratorOptions options_;
  std::vector<quality::TrainingKeyframe> keyframes_;
};

}  // namespace

RSLAM_PLUGIN(TrainAlignment, "train.alignment", "1.0.0",
             "Self-supervised alignment classifier: train from odometry keyframes, or evaluate ROC/AUROC")
