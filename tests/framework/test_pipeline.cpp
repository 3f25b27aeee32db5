#include <gtest/gtest.h>

#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "rslam/framework/pipeline.hpp"
#include "test_util.hpp"

using namespace rslam;

namespace {
// Builds a pipeline from a fixture (with an optional --set override) and returns all problems
// joined ("" when valid).
std::string problemsOf(const std::string& fixture, const std::string& override_text = "") {
  test::setTestEnvironment();
  const std::string path = test::configPath(fixture);
  try {
    ConfigNode root = loadConfigFile(path);
    if (!override_text.empty()) applyOverride(root, override_text);
    PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, path)));
    buildPipeline(root, path, registry);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Pipeline, GoodConfigValidatesWithTypedEdgesInTopologicalOrder) {
  test::setTestEnvironment();
  const std::string path = test::configPath("good.yaml");
  ConfigNode root = loadConfigFile(path);
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, path)));
  PipelineSpec spec = buildPipeline(root, path, registry);
  ASSERT_EQ(spec.nodes.size(), 2u);
  EXPECT_EQ(spec.nodes[0].name, "data");
  EXPECT_EQ(spec.seed, 7u);
  ASSERT_EQ(spec.edges.size(), 2u);
  EXPECT_EQ(spec.nodes[1].params.getInt("fail_at_scan"), -1);          // default filled in
  EXPECT_DOUBLE_EQ(spec.nodes[0].params.getDouble("radius_m"), 15.0);  // configured
}

TEST(Pipeline, TypoedParameterGetsDidYouMeanWithFileLineAndNode) {
  const std::string p = problemsOf("typo_key.yaml");
  EXPECT_NE(p.find("typo_key.yaml:7:14"), std::string::npos) << p;
  EXPECT_NE(p.find("node 'data' (test.circle_source)"), std::string::npos) << p;
  EXPECT_NE(p.find("unknown parameter 'scanz'; did you mean 'scans'?"), std::string::npos) << p;
}

TEST(Pipeline, WrongTypeAndOutOfRangeAreBothReported) {
  const std::string p = problemsOf("wrong_type.yaml");
  EXPECT_NE(p.find("parameter 'scans': expected int, found a scalar 'many'"), std::string::npos) << p;
  EXPECT_NE(p.find("parameter 'rate_hz': value 0.0 is out of range [0.1, 1000]"), std::string::npos) << p;
  EXPECT_NE(p.find("wrong_type.yaml:7:"), std::string::npos) << p;
  EXPECT_NE(p.find("wrong_type.yaml:8:"), std::string::npos) << p;
}

TEST(Pipeline, UnknownPluginListsWhatExistsAndWhereItLooked) {
  const std::string p = problemsOf("unknown_plugin.yaml");
  EXPECT_NE(p.find("unknown_plugin.yaml:5:13"), std::string::npos) << p;
  EXPECT_NE(p.find("unknown plugin 'test.circle_sorce'; did you mean 'test.circle_source'?"), std::string::npos) << p;
  EXPECT_NE(p.find("Searched:"), std::string::npos) << p;
  EXPECT_NE(p.find(RSLAM_TEST_PLUGIN_DIR), std::string::npos) << p;
}

TEST(Pipeline, EdgeOfTheWrongKindIsRejected) {
  const std::string p = problemsOf("type_mismatch.yaml");
  EXPECT_NE(p.find("input 'radar' expects radar_cloud, but 'data.ground_truth' produces ground_truth"),
            std::string::npos)
      << p;
}

TEST(Pipeline, CycleIsRejectedNamingItsNodes) {
  const std::string p = problemsOf("cycle.yaml");
  EXPECT_NE(p.find("the graph has a cycle through the nodes 'a', 'b'"), std::string::npos) << p;
}

TEST(Pipeline, InputFromUnknownNodeSuggestsTheRightOne) {
  const std::string p = problemsOf("missing_producer.yaml");
  EXPECT_NE(p.find("input 'dta.radar': no node named 'dta'; did you mean 'data'?"), std::string::npos) << p;
  // And the required inputs that stay unconnected are named with the producers that would fit.
  EXPECT_NE(p.find("input 'radar' (radar_cloud) has no producer; outputs of that kind: 'data.radar'"),
            std::string::npos)
      << p;
}

TEST(Pipeline, TwoNodesWithOneNameAreRejected) {
  const std::string p = problemsOf("duplicate_names.yaml");
  EXPECT_NE(p.find("two nodes are named 'data' (the first is at"), std::string::npos) << p;
}

TEST(Pipeline, EmptyPipelineIsRejected) {
  const std::string p = problemsOf("empty.yaml");
  EXPECT_NE(p.find("the pipeline is empty"), std::string::npos) << p;
}

TEST(Pipeline, UnknownNodeKeyGetsDidYouMean) {
  const std::string p = problemsOf("unknown_node_key.yaml");
  EXPECT_NE(p.find("unknown key 'parms'; did you mean 'params'?"), std::string::npos) << p;
}

TEST(Pipeline, MissingVersionAndUnknownTopLevelKeyAreReported) {
  test::setTestEnvironment();
  const std::string dir = test::tempDir("top");
  std::ofstream(dir + "/p.yaml") << "pipelin: x\nnodes:\n  - {name: d, plugin: test.circle_source}\nplugin_paths: ["
                                 << RSLAM_TEST_PLUGIN_DIR << "]\n";
  const std::string path = dir + "/p.yaml";
  std::string p;
  try {
    ConfigNode root = loadConfigFile(path);
    PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, path)));
    buildPipeline(root, path, registry);
  } catch (const ConfigError& e) {
    p = e.what();
  }
  EXPECT_NE(p.find("unknown top-level key 'pipelin'; did you mean 'pipeline'?"), std::string::npos) << p;
  EXPECT_NE(p.find("missing key 'rslam'"), std::string::npos) << p;
}

TEST(Pipeline, OverrideValueIsValidatedWithItsCommandLineOrigin) {
  test::setTestEnvironment();
  const std::string path = test::configPath("good.yaml");
  ConfigNode root = loadConfigFile(path);
  applyOverride(root, "nodes.data.params.scans=-5");
  PluginRegistry registry(PluginRegistry::defaultSearchPath(configPluginPaths(root, path)));
  std::string p;
  try {
    buildPipeline(root, path, registry);
  } catch (const ConfigError& e) {
    p = e.what();
  }
  EXPECT_NE(p.find("--set nodes.data.params.scans=-5"), std::string::npos) << p;
  EXPECT_NE(p.find("value -5 is out of range [0, 1000000]"), std::string::npos) << p;
}

TEST(Pipeline, ComponentParametersAreCheckedAgainstTheComponentsSchema) {
  const std::string p = problemsOf("component_bad.yaml");
  EXPECT_NE(p.find("component_bad.yaml:9:"), std::string::npos) << p;
  EXPECT_NE(p.find("parameter 'registration' (test.offset_registration): unknown parameter 'offset_m'; did you mean "
                   "'offset_x_m'?"),
            std::string::npos)
      << p;
  EXPECT_NE(p.find("plugin 'test.circle_source' 1.0.0 is a source plugin, expected one of role 'registration'"),
            std::string::npos)
      << p;
}

TEST(Pipeline, PathParametersResolveAgainstTheFileThatWroteThem) {
  test::setTestEnvironment();
  const std::string dir = test::tempDir("paths");
  boost::filesystem::create_directories(dir + "/fragments/data");
  std::ofstream(dir + "/fragments/bag.yaml")
      << "nodes:\n  - {name: data, plugin: source.rosbag, params: {path: data/x.bag}}\n";
  std::ofstream(dir + "/main.yaml") << "rslam: 1\ninclude: fragments/bag.yaml\n";
  ConfigNode root = loadConfigFile(dir + "/main.yaml");
  PluginRegistry registry(PluginRegistry::defaultSearchPath());
  PipelineSpec spec = buildPipeline(root, dir + "/main.yaml", registry);
  EXPECT_EQ(spec.nodes[0].params.getString("path"), dir + "/fragments/data/x.bag");
}

namespace {
std::string problemsWith(const std::string& override_text) { return problemsOf("good.yaml", override_text); }
}  // namespace

// Issue #13: YAML's .inf read as 0 (strtod does not know YAML's spelling), and a 100 000-digit
// number crashed std::regex. Numbers are scanned linearly; non-finite parameter values are refused.
TEST(Pipeline, YamlInfinityAndNanAreRefusedAsParameterValues) {
  for (const std::string v : {".inf", "-.inf", "+.Inf", ".nan", ".NaN"}) {
    const std::string p = problemsWith("nodes.data.params.radius_m=" + v);
    EXPECT_NE(p.find("parameter 'radius_m'"), std::string::npos) << v << ": " << p;
  }
  EXPECT_NE(problemsWith("nodes.data.params.radius_m=.inf").find("expected a finite number, found .inf"),
            std::string::npos);
  EXPECT_EQ(problemsWith("nodes.data.params.radius_m=1.5e1"), "");
  EXPECT_EQ(problemsWith("nodes.data.params.radius_m=2."), "");
  EXPECT_NE(problemsWith("nodes.data.params.radius_m=.5").find("value .5 is out of range"), std::string::npos);
}

TEST(Pipeline, HugeNumbersAreAnErrorNotACrash) {
  const std::string digits(100000, '7');
  EXPECT_NE(problemsWith("nodes.data.params.radius_m=" + digits).find("parameter 'radius_m'"), std::string::npos);
  EXPECT_NE(problemsWith("nodes.data.params.scans=" + digits).find("parameter 'scans'"), std::string::npos);
  EXPECT_NE(problemsWith("nodes.data.params.radius_m=1e999").find("parameter 'radius_m'"), std::string::npos);
}
