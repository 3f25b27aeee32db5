// Mainly source.oxford_polar; the copy is written by sink.oxford_polar_writer.
// The built source.oxford_polar and sink.oxford_polar_writer libraries, loaded through the real
// registry and run by the real runtime: metadata, schema, ports, and a pipeline that reads a
// folder and writes a copy of it (paths relative to the config file).
#include <gtest/gtest.h>
#include <rslam/testing.hpp>

#include <fstream>

#include "oxford_test_support.hpp"
#include "rslam/framework/config.hpp"
#include "rslam/framework/executor.hpp"
#include "rslam/framework/pipeline.hpp"
#include "rslam/framework/registry.hpp"

using namespace rslam;
using namespace rslam::oxford;
using namespace rslam::oxford::test;

TEST(OxfordPlugins, SourceLoadsThroughTheRegistryAndStreams) {
  PluginRegistry reg({RSLAM_PLUGIN_DIR});
  const PluginDescriptor& d = reg.find("source.oxford_polar");
  EXPECT_EQ(d.role, Role::Source);
  for (const char* key : {"folder", "range_resolution_m", "encoder_size", "counter_clockwise", "start_s", "end_s",
                          "max_scans", "ground_truth", "read_ground_truth", "ground_truth_axes"})
    EXPECT_NE(d.schema.find(key), nullptr) << key;
  for (const auto& spec : d.schema.specs()) EXPECT_FALSE(spec.description.empty()) << spec.key;

  const auto dir = scratchDir();
  writeDataset(dir, 5, 40);
  auto source = std::dynamic_pointer_cast<Source>(reg.create("source.oxford_polar"));
  ASSERT_TRUE(source);
  const auto outs = source->outputs();
  ASSERT_EQ(outs.size(), 2u);
  EXPECT_EQ(outs[0].kind, DataKind::PolarScan);
  EXPECT_EQ(outs[1].kind, DataKind::GroundTruth);
  Params p;
  for (const auto& spec : d.schema.specs()) p.set(spec.key, spec.default_value);
  p.set("folder", dir.string());
  rslam::testing::TestContext ctx;
  source->configure(p, ctx);
  rslam::testing::RecordingEmitter out;
  while (source->next(out)) {}
  EXPECT_EQ(out.by_port[0].size(), 5u);
  EXPECT_EQ(out.by_port[1].size(), 5u);
  EXPECT_EQ(ctx.counter("scans"), 5.0);

  const PluginDescriptor& w = reg.find("sink.oxford_polar_writer");
  EXPECT_EQ(w.role, Role::Sink);
  EXPECT_EQ(w.schema.find("folder")->unit, "path");
}

TEST(OxfordPlugins, APipelineReadsAFolderAndWritesAnIdenticalCopy) {
  const auto dir = scratchDir();
  writeDataset(dir / "data", 6, 64);
  const std::string config = (dir / "copy.yaml").string();
  std::ofstream(config) << "rslam: 1\npipeline: oxford_copy\nnodes:\n"
                           "  - {name: data, plugin: source.oxford_polar, params: {folder: data}}\n"
                           "  - {name: out, plugin: sink.oxford_polar_writer, inputs: [data.polar, data.ground_truth], "
                           "params: {folder: copy}}\n";
  ConfigNode root = loadConfigFile(config);
  PluginRegistry registry({RSLAM_PLUGIN_DIR});
  PipelineSpec spec = buildPipeline(root, config, registry);
  RunOptions o;
  o.quiet = true;
  const RunResult r = runPipeline(spec, registry, o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.scans, 6u);
  EXPECT_EQ(r.ground_truth.size(), 6u);
  EXPECT_EQ(r.counters.at("data").at("scans"), 6.0);
  EXPECT_EQ(r.counters.at("out").at("scans"), 6.0);
  EXPECT_EQ(r.counters.at("out").at("ground_truth_poses"), 6.0);

  const FolderListing a = listDataset((dir / "data").string()), b = listDataset((dir / "copy").string());
  ASSERT_EQ(a.scans.size(), b.scans.size());
  for (std::size_t k = 0; k < a.scans.size(); ++k) {
    EXPECT_EQ(a.scans[k].stamp_us, b.scans[k].stamp_us);
    const PolarScan sa = readPolarPng(a.scans[k].path, PolarFormat{}).scan;
    const PolarScan sb = readPolarPng(b.scans[k].path, PolarFormat{}).scan;
    EXPECT_EQ(sa.power, sb.power);
    EXPECT_EQ(sa.azimuth_rad, sb.azimuth_rad);
    EXPECT_EQ(sa.azimuth_stamp_ns, sb.azimuth_stamp_ns);
  }
  const auto ga =
      readRadarOdometryCsv((dir / "data" / "gt" / "radar_odometry.csv").string(), GroundTruthAxes::ForwardRightDown);
  const auto gb =
      readRadarOdometryCsv((dir / "copy" / "gt" / "radar_odometry.csv").string(), GroundTruthAxes::ForwardRightDown);
  ASSERT_EQ(ga.size(), gb.size());
  for (std::size_t k = 0; k < ga.size(); ++k) EXPECT_LT(poseError(ga[k].T_world_base, gb[k].T_world_base), 1e-12);
}
