// Runs the `hanav` binary as a user would (tests that call the command line share this).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hanav::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  // what the command printed (stdout, and stderr unless redirected in `args`)
};

// `args` is appended to the binary's path; stderr is merged into stdout unless `args` redirects it.
inline CliResult run_hanav(const std::string& args) {
  const bool redirects_stderr = args.find("2>") != std::string::npos;
  const std::string command = std::string(HANAV_BINARY) + " " + args + (redirects_stderr ? "" : " 2>&1");
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) r.out += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A file's bytes ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace hanav::testing
