// ARCHITECTURE.md §2: plugins depend on hanav::interfaces only. Fails when any file under plugins/
// includes a framework/ header.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace fs = std::filesystem;

TEST(PluginIsolation, NoPluginIncludesAFrameworkHeader) {
  const fs::path plugins = fs::path(HANAV_SOURCE_DIR) / "plugins";
  ASSERT_TRUE(fs::is_directory(plugins));
  const std::regex include_framework(R"(^\s*#\s*include\s*[<"](\.\./)*framework/)");
  int files = 0;
  std::string offenders;
  for (const auto& entry : fs::recursive_directory_iterator(plugins)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cc")) continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (std::regex_search(line, include_framework)) offenders += entry.path().string() + ":" + std::to_string(n) + ": " + line + "\n";
    }
  }
  EXPECT_GT(files, 0) << "found no plugin sources under " << plugins;
  EXPECT_TRUE(offenders.empty()) << "plugins must not include framework headers:\n" << offenders;
}

TEST(PluginIsolation, TheCheckRecognisesAFrameworkInclude) {
  // Guards the regex above against silently matching nothing.
  const std::regex include_framework(R"(^\s*#\s*include\s*[<"](\.\./)*framework/)");
  EXPECT_TRUE(std::regex_search("#include \"framework/core/log.hpp\"", include_framework));
  EXPECT_TRUE(std::regex_search("  # include <../../framework/x.hpp>", include_framework));
  EXPECT_FALSE(std::regex_search("#include \"hanav/layer.hpp\"", include_framework));
}
