#include "riskplan/core/io/temporaries.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>

namespace riskplan {
namespace {

// A slot is free (0), being written (1) or holds a path (2). The path is absolute, so a change
// of working directory between registration and the signal does not matter.
struct Slot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
Slot g_slots[kMaxTemporaries];

struct LinuxDirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[];
};

// Removes `name` in the folder `dir_fd` with everything below it, to a depth of 16 folders.
// Returns whether it is gone.
bool RemoveAt(int dir_fd, const char* name, int depth) {
  if (::unlinkat(dir_fd, name, 0) == 0 || errno == ENOENT) return true;
  if (depth > 16) return false;
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  alignas(LinuxDirent64) char buffer[4096];
  // Passes over the listing until one removes nothing (only "." and ".." are left, or what is
  // left cannot be removed).
  for (int pass = 0; pass < 1000; ++pass) {
    bool any = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        const auto* entry = reinterpret_cast<const LinuxDirent64*>(buffer + offset);
        offset += entry->d_reclen;
        if (std::strcmp(entry->d_name, ".") == 0 || std::strcmp(entry->d_name, "..") == 0) {
          continue;
        }
        any = RemoveAt(fd, entry->d_name, depth + 1) || any;
      }
    }
    if (!any) break;
  }
  ::close(fd);
  return ::unlinkat(dir_fd, name, AT_REMOVEDIR) == 0;
}

void OnSignal(int signal_number) {
  RemoveRegisteredTemporaries();
  std::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.string();
}

}  // namespace

bool RegisterTemporary(const std::string& path) {
  const std::string absolute = Absolute(path);
  if (absolute.size() >= PATH_MAX) return false;
  for (Slot& slot : g_slots) {
    int expected = 0;
    if (!slot.state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slot.path, absolute.c_str(), absolute.size() + 1);
    slot.state.store(2);
    return true;
  }
  return false;
}

void UnregisterTemporary(const std::string& path) {
  const std::string absolute = Absolute(path);
  for (Slot& slot : g_slots) {
    if (slot.state.load() == 2 && absolute == slot.path) {
      slot.state.store(0);
      return;
    }
  }
}

void RemoveRegisteredTemporaries() {
  for (Slot& slot : g_slots) {
    int expected = 2;
    if (!slot.state.compare_exchange_strong(expected, 1)) continue;
    RemoveAt(AT_FDCWD, slot.path, 0);
    slot.state.store(0);
  }
}

void InstallTemporaryCleanup() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction old {};
    ::sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: keep ignoring
    ::sigaction(s, &action, nullptr);
  }
}

}  // namespace riskplan
