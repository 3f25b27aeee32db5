// Where a model's training data came from, and whether a run reads data like it (issue #20: a
// model trained on one sensor profile says so, and a run on another is warned). The runtime owns
// both halves because only it sees the whole pipeline: a classifier gets its own parameters and a
// Context, never the data node's settings. Internal to the framework (not an installed header).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rslam/framework/pipeline.hpp"

namespace rslam::detail {

// The data a pipeline reads, in the keys of a model file's `training.data`: for source.sim
// `source: sim`, its world, which radar the pipeline consumes (`radar: 4d`, or `spinning` when it
// reads only the polar port) and, for the 4D radar, radar_profile and radar_detection_model; for
// any other source its plugin name and its non-empty path parameters (the file it reads: a
// recording's sensor profile cannot be known from the config).
struct DataDescription {
  std::string node;  // the data node; empty when the pipeline has no source
  std::string seed;  // the data node's `seed` parameter as configured; empty when it has none
  std::vector<std::pair<std::string, std::string>> entries;
};

// A YAML double-quoted scalar of any text (quotes, backslashes and line breaks escaped).
std::string yamlDoubleQuoted(const std::string& s);

// The node named `node`, or the first source node when `node` is empty.
DataDescription describeData(const PipelineSpec& spec, const std::string& node = "");

// `{source: sim, world: forest, ..., seeds: [101]}`: what `rslam train` appends to a model's
// provenance (seeds empty: not written).
std::string dataYaml(const DataDescription& data, const std::vector<std::string>& seeds);

// The keys compared between a model's training data and a run's data; the seeds and the files a
// recording was read from are not: other seeds and other recordings of one sensor are the point.
const std::vector<std::string>& comparedDataKeys();

struct DataMismatch {
  std::string trained_on;           // the model's values of the compared keys, "{key: value, ...}"
  std::string run_uses;             // the run's values of the same keys
  std::vector<std::string> differ;  // the keys that differ (or that the run does not have)
  // The run reads a recording, not the simulator: its sensor profile is not in the config.
  bool other_source = false;
};

// Reads `training.data` of the YAML model file `path` and compares it with `run`. Nothing when the
// file records no training data (older models), is not a YAML map, or agrees with the run.
std::optional<DataMismatch> compareModelData(const std::string& path, const DataDescription& run);

}  // namespace rslam::detail
