#include <gtest/gtest.h>
#include <sys/stat.h>  // mkfifo

#include <fstream>
#include <thread>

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
  EXPECT_EQ(data.find("plugin")->scalar, "test.circle_source");      // from the fragment
  EXPECT_EQ(data.find("params")->find("scans")->scalar, "30");       // overridden
  EXPECT_EQ(data.find("params")->find("radius_m")->scalar, "10.0");  // kept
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

// Issue #13: what a configuration may cost to load is bounded (kMaxConfig* in config.hpp).
TEST(ConfigLimits, AliasBombIsRefusedNamingTheFileAndTheLimit) {
  // "Billion laughs": 9 levels of 9 aliases each, 10^9 values from well under 1 KiB of YAML.
  std::string yaml = "rslam: 1\na0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string prev = "*a" + std::to_string(k - 1);
    yaml += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int j = 0; j < 9; ++j) yaml += (j ? ", " : "") + prev;
    yaml += "]\n";
  }
  ASSERT_LT(yaml.size(), 1000u);
  const std::string dir = test::tempDir("alias_bomb");
  std::ofstream(dir + "/bomb.yaml") << yaml;
  const std::string msg = messageOf([&] { loadConfigFile(dir + "/bomb.yaml"); });
  EXPECT_NE(msg.find(dir + "/bomb.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("more than 1000000 values"), std::string::npos) << msg;
  EXPECT_NE(msg.find("alias"), std::string::npos) << msg;
  // A few aliases stay fine.
  const ConfigNode ok = parseYaml("a: &v [1, 2]\nb: *v\nc: *v\n", "mem");
  EXPECT_EQ(ok.find("c")->items.size(), 2u);
}

TEST(ConfigLimits, DeepNestingIsRefused) {
  // yaml-cpp refuses deep brackets itself; a chain of aliases, each a list holding the previous
  // one, nests one level deeper per line without deep brackets.
  std::string yaml = "a0: &a0 [x]\n";
  for (int k = 1; k <= kMaxConfigDepth + 10; ++k)
    yaml += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [*a" + std::to_string(k - 1) + "]\n";
  const std::string msg = messageOf([&] { parseYaml(yaml, "deep.yaml"); });
  EXPECT_NE(msg.find("deep.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("nested more than " + std::to_string(kMaxConfigDepth)), std::string::npos) << msg;
  // An anchor used inside itself would be endless.
  const std::string self = messageOf([&] { parseYaml("a: &a [1, *a]\n", "self.yaml"); });
  EXPECT_NE(self.find("self.yaml"), std::string::npos) << self;
}

TEST(ConfigLimits, EndlessDeviceStopsAtTheByteLimit) {
  const std::string msg = messageOf([] { loadConfigFile("/dev/zero"); });
  EXPECT_NE(msg.find("'/dev/zero'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("larger than 16 MiB"), std::string::npos) << msg;
  EXPECT_NE(msg.find("kMaxConfigBytes"), std::string::npos) << msg;
}

TEST(ConfigLimits, RepeatedIncludesCountTowardsTheLimitsEachTime) {
  // Each level includes the next ten times: 10^6 reads of leaf.yaml, each 64 KiB.
  const std::string dir = test::tempDir("include_bomb");
  std::ofstream(dir + "/leaf.yaml") << "# " << std::string(65536, 'x') << "\nseed: 1\n";
  for (int k = 0; k < 6; ++k) {
    const std::string next = k == 5 ? "leaf.yaml" : "l" + std::to_string(k + 1) + ".yaml";
    std::ofstream f(dir + "/l" + std::to_string(k) + ".yaml");
    f << "include: [";
    for (int j = 0; j < 10; ++j) f << (j ? ", " : "") << next;
    f << "]\n";
  }
  const std::string msg = messageOf([&] { loadConfigFile(dir + "/l0.yaml"); });
  EXPECT_NE(msg.find("leaf.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("takes the configuration past 16 MiB"), std::string::npos) << msg;
  EXPECT_NE(msg.find("each time it is read"), std::string::npos) << msg;
}

TEST(ConfigLimits, DirectoryIsNamedAsADirectory) {
  const std::string dir = test::tempDir("config_dir");
  const std::string msg = messageOf([&] { loadConfigFile(dir); });
  EXPECT_NE(msg.find("'" + dir + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("empty"), std::string::npos) << msg;
}

TEST(ConfigLimits, PipeIsReadOnce) {
  const std::string dir = test::tempDir("config_fifo");
  const std::string fifo = dir + "/pipeline.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo) << "rslam: 1\npipeline: piped\nnodes: []\n"; });
  ConfigNode root;
  const std::string msg = messageOf([&] { root = loadConfigFile(fifo); });
  writer.join();
  EXPECT_EQ(msg, "");
  ASSERT_NE(root.find("pipeline"), nullptr);
  EXPECT_EQ(root.find("pipeline")->scalar, "piped");
}
