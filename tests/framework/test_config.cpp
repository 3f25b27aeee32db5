#include <gtest/gtest.h>

#include "rslam/framework/config.hpp"
#include "rslam/framework/error.hpp"
#include "test_util.hpp"

using namespace rslam;

namespace {
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, RemembersFileLineAndColumnOfEveryValue) {
  const ConfigNode n = parseYaml("a: 1\nb:\n  c: [x, y]\n", "mem.yaml");
  const ConfigNode* c = n.find("b")->find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->loc.file, "mem.yaml");
  EXPECT_EQ(c->loc.line, 3);
  EXPECT_EQ(c->items[1].scalar, "y");
}

TEST(Config, QuotedScalarsAreMarkedAsStrings) {
  const ConfigNode n = parseYaml("a: \"12\"\nb: 12\n", "mem");
  EXPECT_TRUE(n.find("a")->quoted);
  EXPECT_FALSE(n.find("b")->quoted);
}

TEST(Config, YamlSyntaxErrorNamesFileLineAndColumn) {
  const std::string msg = messageOf([] { loadConfigFile(test::configPath("syntax_error.yaml")); });
  EXPECT_NE(msg.find("syntax_error.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST(Config, MissingFileIsAClearError) {
  const std::string msg = messageOf([] { loadConfigFile("/nonexistent/pipeline.yaml"); });
  EXPECT_NE(msg.find("cannot open config file '/nonexistent/pipeline.yaml'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

TEST(Config, DuplicateKeysAreRejected) {
  const std::string msg = messageOf([] { parseYaml("a: 1\na: 2\n", "dup.yaml"); });
  EXPECT_NE(msg.find("dup.yaml:2:1: key 'a' appears twice"), std::string::npos) << msg;
}

TEST(Config, IncludeMergesNodesByNameAndOverridesParams) {
  test::setTestEnvironment();
  const ConfigNode root = loadConfigFile(test::configPath("with_include.yaml"));
  EXPECT_EQ(root.find("include"), nullptr);
  const ConfigNode* nodes = root.find("nodes");
  ASSERT_EQ(nodes->items.size(), 2u);
  const ConfigNode& data = nodes->items[0];
  EXPECT_EQ(data.find("plugin")->scalar, "test.circle_source");             // from the fragment
  EXPECT_EQ(data.find("params")->find("scans")->scalar, "30");               // overridden
  EXPECT_EQ(data.find("params")->find("radius_m")->scalar, "10.0");          // kept
  EXPECT_NE(data.find("params")->find("radius_m")->loc.file.find("fragment_source.yaml"), std::string::npos);
}

TEST(Config, OverrideAddressesNodesByName) {
  ConfigNode root = parseYaml("nodes:\n  - {name: sc, params: {keyframes: 5}}\n", "mem");
  applyOverride(root, "nodes.sc.params.keyframes=1");
  applyOverride(root, "nodes.sc.params.rings=[1, 2]");
  const ConfigNode* p = root.find("nodes")->items[0].find("params");
  EXPECT_EQ(p->find("keyframes")->scalar, "1");
  EXPECT_EQ(p->find("keyframes")->loc.file, "--set nodes.sc.params.keyframes=1");
  EXPECT_EQ(p->find("rings")->items.size(), 2u);
}

TEST(Config, OverrideOfUnknownNodeListsTheNodes) {
  ConfigNode root = parseYaml("nodes:\n  - {name: odom}\n  - {name: sc}\n", "mem");
  const std::string msg = messageOf([&] { applyOverride(root, "nodes.odm.params.x=1"); });
  EXPECT_NE(msg.find("no node named 'odm'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'odom'?"), std::string::npos) << msg;
}

TEST(Config, OverrideWithoutEqualsIsRejected) {
  ConfigNode root = parseYaml("a: 1\n", "mem");
  const std::string msg = messageOf([&] { applyOverride(root, "nodes.x"); });
  EXPECT_NE(msg.find("expected path=value"), std::string::npos) << msg;
}

TEST(Config, UnsetEnvironmentVariableIsAnErrorNamingIt) {
  const std::string dir = test::tempDir("env");
  std::ofstream(dir + "/p.yaml") << "rslam: 1\nplugin_paths: [\"${RSLAM_SURELY_UNSET_VAR}\"]\nnodes: []\n";
  ::unsetenv("RSLAM_SURELY_UNSET_VAR");
  const std::string msg = messageOf([&] { loadConfigFile(dir + "/p.yaml"); });
  EXPECT_NE(msg.find("environment variable 'RSLAM_SURELY_UNSET_VAR' is not set"), std::string::npos) << msg;
  EXPECT_NE(msg.find("p.yaml:2:"), std::string::npos) << msg;
}

TEST(Config, IncludeCycleIsDetected) {
  const std::string dir = test::tempDir("cycle");
  std::ofstream(dir + "/a.yaml") << "include: b.yaml\nrslam: 1\n";
  std::ofstream(dir + "/b.yaml") << "include: a.yaml\n";
  const std::string msg = messageOf([&] { loadConfigFile(dir + "/a.yaml"); });
  EXPECT_NE(msg.find("include cycle"), std::string::npos) << msg;
}

TEST(Config, ResolvedYamlRoundTrips) {
  const ConfigNode n = parseYaml("a: 1\nb: \"text\"\nc: [1, 2]\nd: {e: x}\n", "mem");
  const ConfigNode back = parseYaml(toYaml(n), "again");
  EXPECT_EQ(back.find("a")->scalar, "1");
  EXPECT_TRUE(back.find("b")->quoted);
  EXPECT_EQ(back.find("c")->items.size(), 2u);
  EXPECT_EQ(back.find("d")->find("e")->scalar, "x");
}
