// One plugin loaded the way the runtime loads it — dlopen of its shared library in the build's plugin
// folder (RSLAM_PLUGIN_DIR) and the exported PluginInfo — for tests of a plugin through its real
// library: its schema, its defaults as Params, new instances. Instances must be destroyed before the
// LoadedPlugin (its destructor closes the library).
#pragma once

#include <dlfcn.h>
#include <rslam/plugin.hpp>

#include <memory>
#include <string>

namespace rslam::testing {

class LoadedPlugin {
 public:
  explicit LoadedPlugin(const std::string& library_file) : path_(std::string(RSLAM_PLUGIN_DIR) + "/" + library_file) {
    lib_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib_) {
      error_ = dlerror();
      return;
    }
    auto* alias = static_cast<const rslam::PluginInfo**>(dlsym(lib_, "rslam_plugin_info"));
    if (!alias || !*alias) {
      error_ = path_ + " exports no rslam_plugin_info";
      return;
    }
    info_ = *alias;
    info_->schema(schema_);
  }
  ~LoadedPlugin() {
    if (lib_) dlclose(lib_);
  }
  LoadedPlugin(const LoadedPlugin&) = delete;
  LoadedPlugin& operator=(const LoadedPlugin&) = delete;

  bool ok() const { return info_ != nullptr; }
  const std::string& error() const { return error_; }
  const rslam::ParamSchema& schema() const { return schema_; }
  // Every declared parameter at its default, as configure() receives them from the runtime.
  rslam::Params defaults() const {
    rslam::Params p;
    for (const auto& s : schema_.specs()) p.set(s.key, s.default_value);
    return p;
  }
  std::unique_ptr<rslam::Plugin> create() const { return std::unique_ptr<rslam::Plugin>(info_->create()); }

 private:
  std::string path_, error_;
  void* lib_ = nullptr;
  const rslam::PluginInfo* info_ = nullptr;
  rslam::ParamSchema schema_;
};

}  // namespace rslam::testing
