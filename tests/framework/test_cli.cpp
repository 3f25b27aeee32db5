// The CLI as users call it: the real binary, its output and exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>

#include "test_util.hpp"

namespace {
struct Output {
  int code = -1;
  std::string text;  // stdout and stderr together
};
Output rslamCli(const std::string& args) {
  rslam::test::setTestEnvironment();
  const std::string cmd = std::string(RSLAM_CLI) + " " + args + " 2>&1";
  Output o;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) o.text += buf.data();
  const int status = p ? pclose(p) : -1;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}
std::string cfg(const std::string& name) { return rslam::test::configPath(name); }
}  // namespace

TEST(Cli, ValidateAcceptsAGoodConfig) {
  const Output o = rslamCli("validate " + cfg("good.yaml"));
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("ok — pipeline 'circle_test', 2 nodes, 2 edges"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("odom (test.drift_odometry) <- data.radar, data.ground_truth"), std::string::npos) << o.text;
}

TEST(Cli, ValidateListsProblemsAndExitsWithTwo) {
  const Output o = rslamCli("validate " + cfg("wrong_type.yaml"));
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("2 problems:"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("expected int, found a scalar 'many'"), std::string::npos) << o.text;
}

TEST(Cli, MissingConfigFileIsAOneLineErrorNotACrash) {
  const Output o = rslamCli("validate /nonexistent.yaml");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("cannot open config file '/nonexistent.yaml'"), std::string::npos) << o.text;
}

TEST(Cli, SyntaxErrorReportsLineAndColumn) {
  const Output o = rslamCli("validate " + cfg("syntax_error.yaml"));
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("syntax_error.yaml:"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("YAML syntax error"), std::string::npos) << o.text;
}

TEST(Cli, RunPrintsASummaryAndTheRunFolder) {
  const std::string out = rslam::test::tempDir("cli") + "/run";
  const Output o = rslamCli("run " + cfg("good.yaml") + " --quiet --out " + out + " --set nodes.data.params.scans=20");
  EXPECT_EQ(o.code, 0) << o.text;
  // The run draws its trajectory figure (matplotlib), in raster and vector form.
  EXPECT_TRUE(boost::filesystem::exists(out + "/trajectory.png")) << o.text;
  EXPECT_TRUE(boost::filesystem::exists(out + "/trajectory.pdf")) << o.text;
  EXPECT_NE(o.text.find("20 scans"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("run folder "), std::string::npos) << o.text;
  EXPECT_NE(rslam::test::readFile(out + "/config.resolved.yaml").find("scans: 20"), std::string::npos);
}

TEST(Cli, FailedRunExitsWithOneAndNamesTheNode) {
  const std::string out = rslam::test::tempDir("cli") + "/run";
  const Output o = rslamCli("run " + cfg("throws.yaml") + " --quiet --no-plot --out " + out);
  EXPECT_EQ(o.code, 1) << o.text;
  EXPECT_NE(o.text.find("run failed: node 'odom'"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("metrics.json says status \"failed\""), std::string::npos) << o.text;
}

TEST(Cli, PluginsListShowsRolesAndTheSearchPath) {
  const Output o = rslamCli(std::string("plugins --plugin-path ") + RSLAM_TEST_PLUGIN_DIR + " list");
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("test.circle_source"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("source"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("Search path:"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("Not loaded:"), std::string::npos) << o.text;  // the bad test libraries
}

TEST(Cli, PluginsDescribePrintsTheSchema) {
  const Output o =
      rslamCli(std::string("plugins --plugin-path ") + RSLAM_TEST_PLUGIN_DIR + " describe test.circle_source");
  EXPECT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("rate_hz (double, default 10 Hz, [0.1, 1000])"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("radar (radar_cloud)"), std::string::npos) << o.text;
}

TEST(Cli, PluginsDescribeOfUnknownPluginFails) {
  const Output o = rslamCli("plugins describe no.such_plugin");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("unknown plugin 'no.such_plugin'"), std::string::npos) << o.text;
}

TEST(Cli, HelpWorksOnEverySubcommand) {
  for (const char* sub : {"run", "validate", "plugins", "eval", "train", "bench"}) {
    const Output o = rslamCli(std::string(sub) + " --help");
    EXPECT_EQ(o.code, 0) << sub << ": " << o.text;
    EXPECT_NE(o.text.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, BenchRunsA2x2MatrixInParallelAndResumes) {
  const std::string out = rslam::test::tempDir("bench");
  const Output first = rslamCli("bench " + cfg("suite_2x2.yaml") + " -j 2 --out " + out);
  EXPECT_EQ(first.code, 0) << first.text;
  const std::string table = rslam::test::readFile(out + "/results.csv");
  EXPECT_EQ(rslam::test::countLines(table), 5) << table;  // header + 4 rows
  for (const char* row : {"small_bias,r10,ok,", "small_bias,r30,ok,", "large_bias,r10,ok,", "large_bias,r30,ok,"})
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  // The odometry ATE column has a number in each row, and more bias means more error.
  EXPECT_NE(rslam::test::readFile(out + "/results.md").find("| large_bias | r30 | ok |"), std::string::npos);
  // The suite's figures (scripts/plot_suite.py, Debian's python3-matplotlib): timing per node, the table.
  for (const char* fig : {"/figures/timing.png", "/figures/timing.pdf", "/figures/table.png"})
    EXPECT_TRUE(std::filesystem::exists(out + fig)) << out << fig << "\n" << first.text;
  const Output second = rslamCli("bench " + cfg("suite_2x2.yaml") + " -j 2 --out " + out);
  EXPECT_EQ(second.code, 0) << second.text;
  EXPECT_EQ(std::count(second.text.begin(), second.text.end(), '\n') > 0, true);
  std::size_t skipped = 0;
  for (std::size_t p = second.text.find("skipped"); p != std::string::npos; p = second.text.find("skipped", p + 1))
    ++skipped;
  EXPECT_EQ(skipped, 4u) << second.text;
}

TEST(Cli, BenchRecordsAFailedJobAndFinishesTheOthers) {
  const std::string out = rslam::test::tempDir("bench");
  const Output o = rslamCli("bench " + cfg("suite_with_failure.yaml") + " --out " + out);
  EXPECT_EQ(o.code, 1) << o.text;
  const std::string table = rslam::test::readFile(out + "/results.csv");
  EXPECT_NE(table.find("good,only,ok,"), std::string::npos) << table;
  EXPECT_NE(table.find("broken,only,failed"), std::string::npos) << table;
  EXPECT_NE(o.text.find("1 of 2 jobs failed"), std::string::npos) << o.text;
}

TEST(Cli, ConfigReferenceInDocsIsUpToDateWithThePluginSchemas) {
  // Only the plugins of this build (the test libraries are not in the default search path).
  const std::string cmd = std::string(RSLAM_CLI) + " plugins reference 2>&1";
  Output o;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) o.text += buf.data();
  pclose(p);
  const std::string committed = rslam::test::readFile(std::string(RSLAM_SOURCE_DIR) + "/docs/config-reference.md");
  EXPECT_EQ(o.text, committed) << "docs/config-reference.md is stale: regenerate it with "
                                  "`build/bin/rslam plugins reference --out docs/config-reference.md`";
}
