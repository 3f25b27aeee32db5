// A record of where a run died, for failures no C++ handler sees: a plugin that dereferences a
// bad pointer (SIGSEGV), divides by zero (SIGFPE), aborts (SIGABRT: assert, std::terminate) or
// overflows its stack. While a run goes, the executor keeps `crashSite()` up to date (the node,
// plugin, phase and message stamp being executed); the handlers installed by CrashGuard then write
// metrics.json (status "crashed", failed_node, phase, stamp, signal) and a log line with
// async-signal-safe calls only (open/write/close on prepared text), and let the signal take its
// course (the exit status stays 128 + signal; a sanitizer's handler still reports).
#pragma once
#include <cstdint>
#include <string>

namespace rslam {

struct CrashSite {
  const char* node = nullptr;  // NUL-terminated, alive for the run (the pipeline's strings)
  const char* plugin = nullptr;
  const char* version = nullptr;
  const char* phase = nullptr;  // "while configuring", "while processing", "while finishing", ...
  const char* message_kind = nullptr;
  std::int64_t stamp_ns = 0;
  bool has_stamp = false;
};

// The site the handlers report; the executor sets it around every call into a plugin (one thread).
CrashSite& crashSite();

class CrashGuard {
 public:
  // metrics_path empty: nothing written but the message on stderr. log_fd < 0: no log line.
  CrashGuard(const std::string& metrics_path, int log_fd, const std::string& pipeline);
  ~CrashGuard();
  CrashGuard(const CrashGuard&) = delete;
  CrashGuard& operator=(const CrashGuard&) = delete;
};

}  // namespace rslam
