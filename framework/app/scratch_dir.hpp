// A process-private scratch folder ($TMPDIR/hanav-PID-XXXXXX, made by mkdtemp, mode 0700) for the files a run writes before its
// plugins read them (the scenario's rasterised map). Removed by the destructor, and also when the
// process is stopped by SIGINT, SIGTERM or SIGHUP while the folder exists (issue #12: a Ctrl-C
// left it behind): the handler removes the folder's files with raw system calls, which are safe
// in a signal handler, then re-raises the signal with its default action, so the exit status says
// what stopped the process. SIGKILL cannot be caught: a folder left by it is removed by nothing.
#pragma once

#include <filesystem>

namespace hanav::framework::app {

class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace hanav::framework::app
