// rslam SDK version. kApiVersion changes whenever a type, role interface or PluginInfo layout
// changes incompatibly; the loader refuses plugins built against another API version before it
// calls any of their code.
#pragma once
#include <cstdint>

namespace rslam {
constexpr std::uint32_t kApiVersion = 8;  // 8: Keyframe::velocity_scale
constexpr const char* kSdkVersion = "0.1.0";
}  // namespace rslam

// Interface classes keep default visibility so RTTI (dynamic_cast between a plugin's objects and
// the runtime's interfaces) works when plugins are built with -fvisibility=hidden.
#define RSLAM_API __attribute__((visibility("default")))
