#include <gtest/gtest.h>

#include "rslam/framework/error.hpp"
#include "rslam/framework/registry.hpp"
#include "test_util.hpp"

using namespace rslam;

namespace {
std::string lib(const std::string& name) { return std::string(RSLAM_TEST_PLUGIN_DIR) + "/" + name + ".so"; }
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Registry, InspectReadsMetadataAndSchemaOfAGoodPlugin) {
  const PluginDescriptor d = PluginRegistry::inspect(lib("rslam_test_source"));
  EXPECT_EQ(d.name, "test.circle_source");
  EXPECT_EQ(d.role, Role::Source);
  EXPECT_EQ(d.version, "1.0.0");
  ASSERT_NE(d.schema.find("scans"), nullptr);
  EXPECT_EQ(d.schema.find("rate_hz")->unit, "Hz");
}

TEST(Registry, WrongApiVersionIsRefusedBeforeAnyPluginCodeRuns) {
  // The bad library's factory and schema functions abort: reaching them would kill the test.
  const std::string msg = messageOf([] { PluginRegistry::inspect(lib("rslam_test_bad_api")); });
  EXPECT_NE(msg.find("built against rslam plugin API 999"), std::string::npos) << msg;
  EXPECT_NE(msg.find("this runtime provides API " + std::to_string(kApiVersion)), std::string::npos) << msg;
  EXPECT_NE(msg.find("rebuild the plugin"), std::string::npos) << msg;
}

TEST(Registry, LibraryWithoutMetadataIsNamedAsNotAPlugin) {
  const std::string msg = messageOf([] { PluginRegistry::inspect(lib("rslam_test_no_metadata")); });
  EXPECT_NE(msg.find("exports no rslam plugin metadata"), std::string::npos) << msg;
  EXPECT_NE(msg.find("RSLAM_PLUGIN"), std::string::npos) << msg;
}

TEST(Registry, NonLibraryFileIsRejectedClearly) {
  const std::string dir = test::tempDir("fake");
  std::ofstream(dir + "/fake.so") << "not an ELF file";
  const std::string msg = messageOf([&] { PluginRegistry::inspect(dir + "/fake.so"); });
  EXPECT_NE(msg.find("is not a loadable shared library"), std::string::npos) << msg;
}

TEST(Registry, DiscoveryListsGoodPluginsAndReportsRejectedLibraries) {
  PluginRegistry r({RSLAM_TEST_PLUGIN_DIR});
  const auto names = r.names();
  EXPECT_NE(std::find(names.begin(), names.end(), "test.circle_source"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "test.drift_odometry"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "test.bad_api"), names.end());
  bool bad_api = false, no_meta = false;
  for (const auto& why : r.rejected()) {
    bad_api |= why.find("rslam_test_bad_api.so") != std::string::npos && why.find("API 999") != std::string::npos;
    no_meta |= why.find("rslam_test_no_metadata.so") != std::string::npos;
  }
  EXPECT_TRUE(bad_api);
  EXPECT_TRUE(no_meta);
}

TEST(Registry, UnknownPluginErrorListsClosestNamesAndEverySearchedFolder) {
  PluginRegistry r({RSLAM_TEST_PLUGIN_DIR, "/nonexistent/plugins"});
  const std::string msg = messageOf([&] { r.find("test.circle_sorce"); });
  EXPECT_NE(msg.find("unknown plugin 'test.circle_sorce'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'test.circle_source'?"), std::string::npos) << msg;
  const auto list_pos = msg.find("available plugins (closest first): 'test.circle_source'");
  EXPECT_NE(list_pos, std::string::npos) << msg;
  EXPECT_NE(msg.find(RSLAM_TEST_PLUGIN_DIR), std::string::npos) << msg;
  EXPECT_NE(msg.find("/nonexistent/plugins"), std::string::npos) << msg;
}

TEST(Registry, FactoryThatThrowsIsReportedNotFatal) {
  PluginRegistry r({RSLAM_TEST_PLUGIN_DIR});
  const std::string msg = messageOf([&] { r.create("test.factory_throws"); });
  EXPECT_NE(msg.find("its factory threw: constructor failed on purpose"), std::string::npos) << msg;
}

TEST(Registry, PluginObjectOutlivesTheRegistryThatLoadedIt) {
  std::shared_ptr<Plugin> p;
  {
    PluginRegistry r({RSLAM_TEST_PLUGIN_DIR});
    p = r.create("test.circle_source");
  }
  // Virtual calls into the library still work: the object's deleter keeps the library loaded.
  auto* src = dynamic_cast<Source*>(p.get());
  ASSERT_NE(src, nullptr);
  EXPECT_EQ(src->outputs().size(), 2u);
  p.reset();
}

TEST(Registry, SearchPathStartsWithTheEnvironmentVariable) {
  ::setenv("RSLAM_PLUGIN_PATH", "/a/b:/c/d", 1);
  const auto path = PluginRegistry::defaultSearchPath({"/from/config"});
  ::unsetenv("RSLAM_PLUGIN_PATH");
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path[0], "/a/b");
  EXPECT_EQ(path[1], "/c/d");
  EXPECT_EQ(path[2], "/from/config");
  EXPECT_NE(path[3].find("lib/rslam/plugins"), std::string::npos);
}
