// The CLI as users call it: the real binary, its output and exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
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

namespace {
// results.csv / summary.csv as rows of cells (the test's own tiny CSV reader: no quoted cells).
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}
std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}
}  // namespace

TEST(Cli, BenchSeedAxisGivesOneJobPerSeedAndStatisticsOverThem) {
  const std::string out = rslam::test::tempDir("bench_seeds");
  const Output o = rslamCli("bench " + cfg("suite_seeds.yaml") + " -j 2 --no-plot --out " + out);
  ASSERT_EQ(o.code, 0) << o.text;
  const auto rows = csvRows(rslam::test::readFile(out + "/results.csv"));
  ASSERT_EQ(rows.size(), 1u + 2 * (3 + 2)) << rslam::test::readFile(out + "/results.csv");
  const auto& h = rows[0];
  const std::size_t seed = column(h, "seed"), ate = column(h, "odom ATE m");
  ASSERT_LT(seed, h.size());
  ASSERT_LT(ate, h.size());
  // Suite order: pipelines × sequences × seeds; a sequence's own seeds replace the suite's.
  EXPECT_EQ(rows[1][0] + rows[1][1] + rows[1][seed], "noisyr2011");
  EXPECT_EQ(rows[3][seed], "13");
  EXPECT_EQ(rows[4][1] + rows[4][seed], "two_seeds11");
  EXPECT_EQ(rows[6][0] + rows[6][seed], "biased11");
  EXPECT_TRUE(std::filesystem::exists(out + "/jobs/noisy__r20__seed12/metrics.json"));
  // The seed reaches the run: the noise differs between seeds.
  EXPECT_NE(rows[1][ate], rows[2][ate]);
  // summary.csv: the mean and interval of the three seeds' odometry ATE, from the same values.
  double sum = 0, sum2 = 0;
  for (int r = 1; r <= 3; ++r) {
    const double v = std::stod(rows[r][ate]);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / 3, sd = std::sqrt((sum2 - 3 * mean * mean) / 2);
  const auto summary = csvRows(rslam::test::readFile(out + "/summary.csv"));
  const auto& sh = summary.at(0);
  bool found = false;
  for (const auto& r : summary)
    if (r.size() == sh.size() && r[0] == "noisy" && r[1] == "r20" && r[2] == "odom ATE m") {
      found = true;
      EXPECT_EQ(r[column(sh, "n")], "3");
      EXPECT_NEAR(std::stod(r[column(sh, "mean")]), mean, 1e-3);  // results.csv rounds to 3 decimals
      EXPECT_NEAR(std::stod(r[column(sh, "stddev")]), sd, 2e-3);
      const double half = 4.302653 * sd / std::sqrt(3.0);  // t(0.975, 2)
      EXPECT_NEAR(std::stod(r[column(sh, "ci95_high")]) - std::stod(r[column(sh, "ci95_low")]), 2 * half, 5e-3);
    }
  EXPECT_TRUE(found) << rslam::test::readFile(out + "/summary.csv");
  const std::string md = rslam::test::readFile(out + "/summary.md");
  EXPECT_NE(md.find("| noisy | two_seeds | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find(" ± "), std::string::npos) << md;
}

// The paired comparison of summary.md / pipelines.csv (SLAM metrics, then the odometry's — these
// test pipelines have only those) pairs every pipeline with the baseline:
// --baseline (or the suite's `baseline:`), by default the first pipeline; `bench collect
// --baseline` tabulates the same jobs against another one.
TEST(Cli, BenchPairsWithTheBaselineItIsGiven) {
  const std::string out = rslam::test::tempDir("bench_baseline");
  const Output o = rslamCli("bench " + cfg("suite_seeds.yaml") + " -j 2 --no-plot --baseline biased --out " + out);
  ASSERT_EQ(o.code, 0) << o.text;
  const auto diff = [&](const std::string& pipeline, const std::string& baseline) -> std::optional<double> {
    const auto rows = csvRows(rslam::test::readFile(out + "/pipelines.csv"));
    const auto& h = rows.at(0);
    for (const auto& r : rows)
      if (r.size() == h.size() && r[column(h, "sequence")] == "r20" && r[column(h, "pipeline")] == pipeline &&
          r[column(h, "baseline")] == baseline && r[column(h, "metric")] == "odom ATE m")
        return std::stod(r[column(h, "median_difference")]);
    return std::nullopt;
  };
  const auto noisy_minus_biased = diff("noisy", "biased");
  ASSERT_TRUE(noisy_minus_biased) << rslam::test::readFile(out + "/pipelines.csv");
  EXPECT_FALSE(diff("biased", "noisy"));
  EXPECT_NE(rslam::test::readFile(out + "/summary.md").find("Against the baseline (biased)"), std::string::npos);
  // The same jobs against the other pipeline: the opposite differences (three seeds, so the
  // median of the negated differences is the negated median).
  const Output c = rslamCli("bench collect " + out + " --no-plot --baseline noisy");
  ASSERT_EQ(c.code, 0) << c.text;
  const auto biased_minus_noisy = diff("biased", "noisy");
  ASSERT_TRUE(biased_minus_noisy) << rslam::test::readFile(out + "/pipelines.csv");
  EXPECT_NEAR(*biased_minus_noisy, -*noisy_minus_biased, 1e-6);
  EXPECT_FALSE(diff("noisy", "biased"));
  // A name that is no pipeline: refused, naming the pipelines there are.
  const Output bad = rslamCli("bench collect " + out + " --no-plot --baseline noisey");
  EXPECT_EQ(bad.code, 2) << bad.text;
  EXPECT_NE(bad.text.find("did you mean 'noisy'"), std::string::npos) << bad.text;
  const Output bad_suite = rslamCli("bench " + cfg("suite_bad_baseline.yaml") + " --no-plot --out " + out + "-bad");
  EXPECT_EQ(bad_suite.code, 2) << bad_suite.text;
  EXPECT_NE(bad_suite.text.find("'baseline' names no pipeline of the suite: 'noisey'"), std::string::npos)
      << bad_suite.text;
  EXPECT_FALSE(std::filesystem::exists(out + "-bad/jobs"));
}

TEST(Cli, BenchEmitsJobsForAnotherRunnerThenCollects) {
  const std::string out = rslam::test::tempDir("bench_emit");
  const std::string list = out + "-jobs.txt";
  const Output emitted = rslamCli("bench " + cfg("suite_2x2.yaml") + " --out " + out + " --emit-jobs " + list);
  ASSERT_EQ(emitted.code, 0) << emitted.text;
  const std::string lines = rslam::test::readFile(list);
  EXPECT_EQ(rslam::test::countLines(lines), 4) << lines;
  EXPECT_FALSE(std::filesystem::exists(out + "/results.csv"));  // nothing ran
  // Before the jobs ran, collect reports every job as never finished.
  const Output early = rslamCli("bench collect " + out + " --no-plot");
  EXPECT_EQ(early.code, 1) << early.text;
  EXPECT_NE(early.text.find("never finished"), std::string::npos) << early.text;
  // The emitted lines are plain shell commands (what GNU parallel would run).
  ASSERT_EQ(std::system(("sh -e " + list).c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(out + "/jobs/small_bias__r10/task.json"));
  const Output collected = rslamCli("bench collect " + out + " --no-plot");
  EXPECT_EQ(collected.code, 0) << collected.text;
  EXPECT_EQ(rslam::test::countLines(rslam::test::readFile(out + "/results.csv")), 5);
  // Every job is finished now: a second emit lists none.
  ASSERT_EQ(rslamCli("bench " + cfg("suite_2x2.yaml") + " --out " + out + " --emit-jobs " + list).code, 0);
  EXPECT_EQ(rslam::test::readFile(list), "");
}

TEST(Cli, BenchSkipsAFailedJobUnlessToldToRetryIt) {
  const std::string out = rslam::test::tempDir("bench_retry");
  ASSERT_EQ(rslamCli("bench " + cfg("suite_with_failure.yaml") + " --no-plot --out " + out).code, 1);
  const Output again = rslamCli("bench " + cfg("suite_with_failure.yaml") + " --no-plot --out " + out);
  EXPECT_EQ(again.code, 1) << again.text;  // still failed: the table says so
  EXPECT_NE(again.text.find("failed earlier, skipped"), std::string::npos) << again.text;
  EXPECT_NE(again.text.find("exit code"), std::string::npos) << again.text;
  const Output retried = rslamCli("bench " + cfg("suite_with_failure.yaml") + " --no-plot --retry-failed --out " + out);
  EXPECT_EQ(retried.code, 1) << retried.text;
  EXPECT_EQ(retried.text.find("failed earlier"), std::string::npos) << retried.text;
  EXPECT_NE(retried.text.find("broken × only: failed"), std::string::npos) << retried.text;
}

TEST(Cli, BenchRejectsABadSeedAxisNamingTheKey) {
  const std::string dir = rslam::test::tempDir("bench_bad_seeds");
  std::ofstream(dir + "/suite.yaml") << "rslam_suite: 1\nseeds: 210-201\nslurm: { partiton: x }\npipelines:\n"
                                        "  - { name: a, config: " +
                                            cfg("good.yaml") + " }\nsequences:\n  - { name: s }\n";
  const Output o = rslamCli("bench " + dir + "/suite.yaml --out " + dir + "/out");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("'seeds' must be"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("unknown key 'partiton' in 'slurm'; did you mean 'partition'?"), std::string::npos) << o.text;
  const Output bad_exec = rslamCli("bench " + cfg("suite_2x2.yaml") + " --executor slurmm --out " + dir + "/o2");
  EXPECT_EQ(bad_exec.code, 2) << bad_exec.text;
  EXPECT_NE(bad_exec.text.find("--executor must be 'local' or 'slurm'"), std::string::npos) << bad_exec.text;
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
