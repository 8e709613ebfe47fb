#include "framework/app/scratch_dir.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace hanav::framework::app {
namespace {

constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};

// The folder the handler removes: written before the handlers are installed, cleared after they
// are restored; one ScratchDir at a time (hanav's commands have one).
char g_folder[4096];
std::array<struct sigaction, kSignals.size()> g_previous{};

// Removes the files of the flat folder `g_folder`, then the folder: open, getdents64, unlinkat,
// rmdir and close are async-signal-safe (readdir and std::filesystem allocate).
void remove_folder_from_handler() {
  const int dir = ::open(g_folder, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir >= 0) {
    alignas(8) char buffer[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, dir, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        // struct linux_dirent64: d_ino (8), d_off (8), d_reclen (2), d_type (1), d_name.
        unsigned short reclen = 0;
        std::memcpy(&reclen, buffer + at + 16, sizeof reclen);
        const char* name = buffer + at + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(dir, name, 0);
        at += reclen;
      }
    }
    ::close(dir);
  }
  ::rmdir(g_folder);
}

extern "C" void on_fatal_signal(int signal) {
  if (g_folder[0] != '\0') remove_folder_from_handler();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

}  // namespace

ScratchDir::ScratchDir() {
  // A fresh folder of our own (mode 0700, a name nobody could have planted beforehand).
  std::error_code ec;
  std::string pattern =
      (std::filesystem::temp_directory_path(ec) / fmt::format("hanav-{}-XXXXXX", static_cast<long>(::getpid()))).string();
  if (::mkdtemp(pattern.data()) == nullptr) {  // no usable temp folder: the run reports the failed write
    path_ = std::filesystem::path(pattern).parent_path() / fmt::format("hanav-{}", static_cast<long>(::getpid()));
    return;
  }
  path_ = pattern;
  const std::string text = path_.string();
  if (g_folder[0] != '\0' || text.size() >= sizeof g_folder) return;  // a second one, or a path too long: no handler
  std::memcpy(g_folder, text.c_str(), text.size() + 1);
  struct sigaction action{};
  action.sa_handler = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    // A signal the caller ignores (nohup) stays ignored.
    struct sigaction current{};
    ::sigaction(kSignals[i], nullptr, &current);
    g_previous[i] = current;
    if (current.sa_handler != SIG_IGN) ::sigaction(kSignals[i], &action, nullptr);
  }
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);  // first: a signal until the handlers are restored still removes nothing left
  if (g_folder[0] != '\0' && path_ == g_folder) {
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &g_previous[i], nullptr);
    g_folder[0] = '\0';
  }
}

}  // namespace hanav::framework::app
