// The forced quit's registry and its async-signal-safe clean-up (quit_cleanup.hpp).
#include "propopt/runtime/quit_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>

namespace propopt {
namespace {

constexpr int kSlots = 32;  // a run registers a staging folder and the few folders above --out it made
constexpr int kChildren = 8;

// A slot's state goes free -> filling (one registering thread owns it) -> ready (the handler may
// read it) -> free. The handler reads only ready slots; their path is never written while ready.
enum State : int { free_slot = 0, filling = 1, ready = 2 };

struct Slot {
  std::atomic<int> state{free_slot};
  QuitCleanup::Kind kind = QuitCleanup::file;
  unsigned long order = 0;  // registration order: folders are removed newest first
  char path[PATH_MAX] = {};
};

Slot slots[kSlots];
std::atomic<unsigned long> registrations{0};
std::atomic<pid_t> children[kChildren];

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free,
              "the signal handler reads these: they must be lock-free");

// Removes everything inside the open folder `fd` (closed here); depth-limited, fixed buffers.
void empty_folder(int fd, int depth) noexcept {
  alignas(8) char buffer[2048];
  for (;;) {
    const ssize_t n = getdents64(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    bool removed = false;
    for (ssize_t at = 0; at < n;) {
      const auto* entry = reinterpret_cast<const dirent64*>(buffer + at);
      at += entry->d_reclen;
      const char* name = entry->d_name;
      if (strcmp(name, ".") == 0 || strcmp(name, "..") == 0) continue;
      if (unlinkat(fd, name, 0) == 0) {
        removed = true;
        continue;
      }
      if (depth > 0) {  // a folder (EISDIR): empty it, then remove it
        const int sub = openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub >= 0) empty_folder(sub, depth - 1);
      }
      if (unlinkat(fd, name, AT_REMOVEDIR) == 0) removed = true;
    }
    // Removing entries while reading may skip some: read again from the start.
    if (removed) lseek(fd, 0, SEEK_SET);
    else break;
  }
  close(fd);
}

// Renames the folder aside first (other threads writing into it by name then fail instead of
// refilling it), then empties and removes it. The aside name keeps the staging prefix, so a tree
// that could not be removed entirely is still found by the next run's clean-up.
void remove_tree(const char* path) noexcept {
  char aside[PATH_MAX];
  const size_t length = strlen(path);
  const char suffix[] = ".quit";
  const char* target = path;
  if (length + sizeof suffix <= sizeof aside) {
    memcpy(aside, path, length);
    memcpy(aside + length, suffix, sizeof suffix);
    if (rename(path, aside) == 0) target = aside;
  }
  const int fd = open(target, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) empty_folder(fd, 16);
  rmdir(target);
}

}  // namespace

QuitCleanup::QuitCleanup(Kind kind, const std::filesystem::path& path) noexcept {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = free_slot;
    if (!slots[i].state.compare_exchange_strong(expected, filling, std::memory_order_acquire)) continue;
    slots[i].kind = kind;
    slots[i].order = registrations.fetch_add(1);
    memcpy(slots[i].path, text.c_str(), text.size() + 1);
    slots[i].state.store(ready, std::memory_order_release);
    slot_ = i;
    return;
  }
}

void QuitCleanup::release() noexcept {
  if (slot_ < 0) return;
  slots[slot_].state.store(free_slot, std::memory_order_release);
  slot_ = -1;
}

QuitKillsChild::QuitKillsChild(pid_t pid) noexcept {
  for (int i = 0; i < kChildren; ++i) {
    pid_t expected = 0;
    if (children[i].compare_exchange_strong(expected, pid)) {
      slot_ = i;
      return;
    }
  }
}

QuitKillsChild::~QuitKillsChild() {
  if (slot_ >= 0) children[slot_].store(0);
}

void run_quit_cleanup() noexcept {
  for (auto& child : children)
    if (const pid_t pid = child.load(); pid > 0) kill(pid, SIGKILL);
  for (auto& s : slots) {
    if (s.state.load(std::memory_order_acquire) != ready) continue;
    if (s.kind == QuitCleanup::file) unlink(s.path);
    else if (s.kind == QuitCleanup::tree) remove_tree(s.path);
  }
  // The created folders, newest (innermost) first: each is empty once what was inside is gone.
  bool done[kSlots] = {};
  for (;;) {
    int newest = -1;
    for (int i = 0; i < kSlots; ++i)
      if (!done[i] && slots[i].state.load(std::memory_order_acquire) == ready && slots[i].kind == QuitCleanup::folder &&
          (newest < 0 || slots[i].order > slots[newest].order))
        newest = i;
    if (newest < 0) break;
    done[newest] = true;
    rmdir(slots[newest].path);
  }
}

}  // namespace propopt
