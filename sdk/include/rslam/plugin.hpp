// Plugin registration. Every plugin library defines exactly one plugin and ends its .cpp with
//   RSLAM_PLUGIN(MyClass, "features.my_filter", "1.0.0", "One line: what it does.")
// which exports a PluginInfo under the Boost.DLL alias `rslam_plugin_info`. The loader reads the
// first two fields (API version, struct size) and refuses a mismatch before it touches anything
// else in the library; the role comes from the class's base, so it cannot be declared wrongly.
#pragma once
#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <cstdint>
#include <type_traits>

#include "rslam/params.hpp"
#include "rslam/roles.hpp"
#include "rslam/version.hpp"

namespace rslam {

// Layout is part of the ABI: append fields only, and bump kApiVersion when changing it.
struct PluginInfo {
  std::uint32_t api_version;  // must be first
  std::uint32_t info_size;    // sizeof(PluginInfo) as the plugin saw it; must be second
  std::uint32_t role;         // rslam::Role
  const char* name;           // "<family>.<name>", e.g. "odometry.doppler_imu"
  const char* version;        // the plugin's own version
  const char* description;    // one line
  const char* sdk_version;    // rslam::kSdkVersion it was built with
  Plugin* (*create)();
  void (*schema)(ParamSchema& out);
};

}  // namespace rslam

// The class must be default-constructible and provide `static rslam::ParamSchema schema();`.
#define RSLAM_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION)                                      \
  namespace rslam_plugin_registration {                                                      \
  static ::rslam::Plugin* create() { return new CLASS(); }                                   \
  static void schema(::rslam::ParamSchema& out) { out = CLASS::schema(); }                   \
  const ::rslam::PluginInfo info = {::rslam::kApiVersion,                                    \
                                    static_cast<std::uint32_t>(sizeof(::rslam::PluginInfo)), \
                                    static_cast<std::uint32_t>(::rslam::roleOf<CLASS>()),    \
                                    NAME,                                                    \
                                    VERSION,                                                 \
                                    DESCRIPTION,                                             \
                                    ::rslam::kSdkVersion,                                    \
                                    &create,                                                 \
                                    &schema};                                                \
  }                                                                                          \
  BOOST_DLL_ALIAS(rslam_plugin_registration::info, rslam_plugin_info)
