// Whole-pipeline runs for integration tests: a config file of the source tree with `--set`-style
// overrides, through the real loader, registry and executor, into a fresh run folder under the
// temp directory (12 random hex digits: folders of earlier runs are never reused).
#pragma once
#include <boost/filesystem.hpp>
#include <string>
#include <vector>

#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"

namespace rslam::testing {

// `config`: a path relative to the source tree (RSLAM_SOURCE_DIR) or absolute.
inline RunResult runConfig(const std::string& config, const std::vector<std::string>& overrides,
                           const std::string& folder_prefix = "rslam-run") {
  const std::string path = config.empty() || config[0] == '/' ? config : std::string(RSLAM_SOURCE_DIR) + "/" + config;
  ConfigNode root = loadConfigFile(path);
  for (const auto& o : overrides) applyOverride(root, o);
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, path)));
  PipelineSpec spec = buildPipeline(root, path, registry);
  RunOptions options;
  options.out_dir =
      (boost::filesystem::temp_directory_path() / boost::filesystem::unique_path(folder_prefix + "-%%%%-%%%%-%%%%"))
          .string();
  options.quiet = true;
  return runPipeline(spec, registry, options);
}

}  // namespace rslam::testing
