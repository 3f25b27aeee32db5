// Config loader: YAML text → config tree (parseYaml), the tree written back (toYaml) and read
// again, a `--set` override taken from the input's first line, and the pipeline validation
// (buildPipeline) against a registry with no plugin folder, so every node is "unknown plugin"
// but the file's structure, node names, edges and cycle check are all exercised.
// Expected failures are ConfigError (and std::exception from validation); anything else, or a
// sanitizer report, is a bug.
#include <rslam/framework/config.hpp>
#include <rslam/framework/pipeline.hpp>
#include <rslam/framework/registry.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rslam::ConfigNode root;
  try {
    root = rslam::parseYaml(text, "fuzz.yaml");
  } catch (const rslam::ConfigError&) {
    return 0;
  }
  // What we write we must read back: a saved resolved config is loaded again by `rslam run`.
  const std::string written = rslam::toYaml(root);
  try {
    (void)rslam::parseYaml(written, "fuzz-roundtrip.yaml");
  } catch (const rslam::ConfigError& e) {
    std::fprintf(stderr, "toYaml output does not parse: %s\n--- output ---\n%s\n", e.what(), written.c_str());
    std::abort();
  }
  const std::size_t eol = text.find('\n');
  if (eol != std::string::npos && text.find('=') < eol) {
    try {
      rslam::ConfigNode copy = root;
      rslam::applyOverride(copy, text.substr(0, eol));
    } catch (const std::exception&) {}
  }
  static rslam::PluginRegistry registry(std::vector<std::string>{});
  try {
    (void)rslam::buildPipeline(root, "fuzz.yaml", registry);
  } catch (const std::exception&) {}
  return 0;
}
