#include "crash_record.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <cstring>

namespace rslam {
namespace {

constexpr std::array<int, 5> kCrashSignals = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// Everything the handler needs, prepared before it can run (no allocation in the handler).
struct Prepared {
  char metrics_path[4096] = {0};
  char pipeline[256] = {0};
  int log_fd = -1;
  bool active = false;
  std::array<struct sigaction, kCrashSignals.size()> old{};
  stack_t old_stack{};
};
Prepared g_prepared;
CrashSite g_site;
alignas(16) char g_alt_stack[1 << 16];  // a stack overflow needs somewhere else to run the handler

// Async-signal-safe text building into a fixed buffer.
struct Buf {
  char data[8192];
  std::size_t n = 0;
  void raw(const char* s) {
    for (; s && *s && n + 1 < sizeof data; ++s) data[n++] = *s;
  }
  void json(const char* s) {  // a JSON string literal
    raw("\"");
    for (; s && *s && n + 8 < sizeof data; ++s) {
      const unsigned char c = static_cast<unsigned char>(*s);
      if (c == '"' || c == '\\') {
        data[n++] = '\\';
        data[n++] = static_cast<char>(c);
      } else if (c < 0x20) {
        data[n++] = ' ';
      } else {
        data[n++] = static_cast<char>(c);
      }
    }
    raw("\"");
  }
  void integer(std::int64_t v) {
    char tmp[24];
    int k = 0;
    const bool neg = v < 0;
    std::uint64_t u = neg ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
    do {
      tmp[k++] = static_cast<char>('0' + u % 10);
      u /= 10;
    } while (u && k < 22);
    if (neg) tmp[k++] = '-';
    while (k > 0 && n + 1 < sizeof data) data[n++] = tmp[--k];
  }
};

const char* signalText(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGABRT:
      return "SIGABRT";
    default:
      return "signal";
  }
}

void writeAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w <= 0) return;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

// "node 'x' (plugin y 1.0.0) crashed (SIGSEGV) while processing a radar_cloud message at stamp N ns"
void describe(Buf& b, int sig) {
  const CrashSite& s = g_site;
  if (s.node) {
    b.raw("node '");
    b.raw(s.node);
    b.raw("' (plugin ");
    b.raw(s.plugin);
    b.raw(" ");
    b.raw(s.version);
    b.raw(") crashed (");
  } else {
    b.raw("the runtime crashed (");
  }
  b.raw(signalText(sig));
  b.raw(")");
  if (s.phase) {
    b.raw(" ");
    b.raw(s.phase);
  }
  if (s.has_stamp) {
    b.raw(" a ");
    b.raw(s.message_kind ? s.message_kind : "");
    b.raw(" message at stamp ");
    b.integer(s.stamp_ns);
    b.raw(" ns");
  }
}

extern "C" void onCrashSignal(int sig, siginfo_t* info, void*) {
  Buf line;
  line.raw("rslam: ");
  describe(line, sig);
  line.raw("\n");
  writeAll(STDERR_FILENO, line.data, line.n);
  if (g_prepared.log_fd >= 0) {
    Buf log;
    log.raw("[error] runtime: ");
    describe(log, sig);
    log.raw("; the run stopped here\n");
    writeAll(g_prepared.log_fd, log.data, log.n);
  }
  if (g_prepared.metrics_path[0]) {
    Buf j;
    Buf what;
    describe(what, sig);
    what.data[what.n] = '\0';
    j.raw("{\n  \"status\": \"crashed\",\n  \"signal\": ");
    j.json(signalText(sig));
    j.raw(",\n  \"error\": ");
    j.json(what.data);
    j.raw(",\n  \"failed_node\": ");
    j.json(g_site.node ? g_site.node : "");
    j.raw(",\n  \"phase\": ");
    j.json(g_site.phase ? g_site.phase : "");
    j.raw(",\n  \"stamp_ns\": ");
    if (g_site.has_stamp)
      j.integer(g_site.stamp_ns);
    else
      j.raw("null");
    j.raw(",\n  \"pipeline\": ");
    j.json(g_prepared.pipeline);
    j.raw(
        ",\n  \"note\": \"written by the crash handler: the trajectory files hold what was streamed before the "
        "crash; no metrics were computed\"\n}\n");
    const int fd = ::open(g_prepared.metrics_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) {
      writeAll(fd, j.data, j.n);
      ::close(fd);
    }
  }
  // Let the signal take its course: the previous disposition (default, or a sanitizer's), then a
  // fault re-executes and arrives there; a raised signal is raised again.
  for (std::size_t i = 0; i < kCrashSignals.size(); ++i)
    if (kCrashSignals[i] == sig) sigaction(sig, &g_prepared.old[i], nullptr);
  if (!info || info->si_code <= 0) raise(sig);
}

}  // namespace

CrashSite& crashSite() { return g_site; }

CrashGuard::CrashGuard(const std::string& metrics_path, int log_fd, const std::string& pipeline) {
  g_site = CrashSite{};
  std::memset(g_prepared.metrics_path, 0, sizeof g_prepared.metrics_path);
  std::strncpy(g_prepared.metrics_path, metrics_path.c_str(), sizeof g_prepared.metrics_path - 1);
  std::memset(g_prepared.pipeline, 0, sizeof g_prepared.pipeline);
  std::strncpy(g_prepared.pipeline, pipeline.c_str(), sizeof g_prepared.pipeline - 1);
  g_prepared.log_fd = log_fd;
  stack_t ss{};
  ss.ss_sp = g_alt_stack;
  ss.ss_size = sizeof g_alt_stack;
  sigaltstack(&ss, &g_prepared.old_stack);
  struct sigaction sa {};
  sa.sa_sigaction = onCrashSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
  for (std::size_t i = 0; i < kCrashSignals.size(); ++i) sigaction(kCrashSignals[i], &sa, &g_prepared.old[i]);
  g_prepared.active = true;
}

CrashGuard::~CrashGuard() {
  for (std::size_t i = 0; i < kCrashSignals.size(); ++i) sigaction(kCrashSignals[i], &g_prepared.old[i], nullptr);
  if (!(g_prepared.old_stack.ss_flags & SS_DISABLE) && g_prepared.old_stack.ss_sp)
    sigaltstack(&g_prepared.old_stack, nullptr);
  else {
    stack_t off{};
    off.ss_flags = SS_DISABLE;
    sigaltstack(&off, nullptr);
  }
  g_prepared.active = false;
  g_prepared.log_fd = -1;
  g_prepared.metrics_path[0] = '\0';
  g_site = CrashSite{};
}

}  // namespace rslam
