#include "vsim/files/cleanup.hpp"

#include <array>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace vsim::files {

namespace {

enum Kind : int { kFree = 0, kUnlink, kRestore, kRmdir };

struct Entry {
  std::atomic<int> kind{kFree};
  char* a = nullptr;  ///< strdup'ed; owned while kind != kFree
  char* b = nullptr;
};

constexpr int kSlots = 512;
std::array<Entry, kSlots> g_entries;
std::mutex g_mutex;         // between threads that register; the handler only reads
std::atomic<int> g_top{0};  // slots in use are below g_top

void run_all() {
  // Newest first: a restore registered after a remove of the same path wins.
  for (int i = g_top.load() - 1; i >= 0; --i) {
    Entry& e = g_entries[static_cast<std::size_t>(i)];
    switch (e.kind.load()) {
      case kUnlink:
        unlink(e.a);
        break;
      case kRestore:
        unlink(e.a);
        rename(e.b, e.a);
        break;
      case kRmdir:
        rmdir(e.a);
        break;
      default:
        break;
    }
  }
}

extern "C" void on_signal(int sig) {
  run_all();
  _exit(128 + sig);
}

int add(Kind kind, const std::filesystem::path& a, const std::filesystem::path* b) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  int top = g_top.load();
  int slot = -1;
  for (int i = 0; i < top; ++i)
    if (g_entries[static_cast<std::size_t>(i)].kind.load() == kFree) {
      slot = i;
      break;
    }
  if (slot < 0) {
    if (top == kSlots) return -1;
    slot = top;
  }
  Entry& e = g_entries[static_cast<std::size_t>(slot)];
  e.a = strdup(a.c_str());
  e.b = b ? strdup(b->c_str()) : nullptr;
  if (!e.a || (b && !e.b)) {
    std::free(e.a);
    std::free(e.b);
    e.a = e.b = nullptr;
    return -1;
  }
  e.kind.store(kind);
  if (slot == top) g_top.store(top + 1);
  return slot;
}

}  // namespace

void Cleanup::install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGXFSZ, SIG_IGN);
  });
}

int Cleanup::remove_on_signal(const std::filesystem::path& file) {
  return add(kUnlink, file, nullptr);
}

int Cleanup::restore_on_signal(const std::filesystem::path& target,
                               const std::filesystem::path& backup) {
  return add(kRestore, target, &backup);
}

int Cleanup::remove_dir_on_signal(const std::filesystem::path& dir) {
  return add(kRmdir, dir, nullptr);
}

void Cleanup::forget(int ticket) {
  if (ticket < 0 || ticket >= kSlots) return;
  const std::lock_guard<std::mutex> lock(g_mutex);
  Entry& e = g_entries[static_cast<std::size_t>(ticket)];
  // Blocked while the strings are freed, so the handler never reads a freed one.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  e.kind.store(kFree);
  std::free(e.a);
  std::free(e.b);
  e.a = e.b = nullptr;
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

}  // namespace vsim::files
