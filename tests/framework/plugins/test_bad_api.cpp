// Test library: exports rslam plugin metadata with a foreign API version and a factory that must
// never be called (it aborts), to prove the loader checks the version first.
#include <boost/dll/alias.hpp>
#include <cstdlib>
#include <rslam/plugin.hpp>

namespace {
rslam::Plugin* mustNotBeCalled() { std::abort(); }
void schema(rslam::ParamSchema&) { std::abort(); }
const rslam::PluginInfo info = {999,     static_cast<std::uint32_t>(sizeof(rslam::PluginInfo)),
                                0,       "test.bad_api",
                                "1.0.0", "Built against another API",
                                "9.9.9", &mustNotBeCalled,
                                &schema};
}  // namespace
BOOST_DLL_ALIAS(info, rslam_plugin_info)
