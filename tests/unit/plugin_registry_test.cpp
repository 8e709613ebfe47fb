// Loader tests: load, list, refuse wrong ABI / non-plugins / duplicates, exceptions at the
// boundary, and unload + reload with the library really unmapped (/proc/self/maps).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/guard.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/layer.hpp"
#include "hanav/sink.hpp"

namespace hf = hanav::framework;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = HANAV_FIXTURE_PLUGIN_DIR;
const fs::path kGood = kFixtures / "good" / "libfixture_good.so";

bool mapped(const fs::path& library) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find(fs::canonical(library).string()) != std::string::npos;
}

hanav::Params sink_params(bool throw_on_configure) {
  hanav::Params p;
  p.set("throw_on_configure", throw_on_configure);
  return p;
}

}  // namespace

TEST(PluginRegistry, LoadsAndListsEveryPluginOfALibrary) {
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(kGood)) << registry.load_library(kGood).message();
  const auto list = registry.list();
  ASSERT_EQ(list.size(), 2u);
  // Sorted by kind (layer before sink), then name.
  EXPECT_EQ(list[0]->descriptor.name, "fixture_fill");
  EXPECT_EQ(list[0]->descriptor.kind, hanav::PluginKind::kLayer);
  EXPECT_EQ(list[1]->descriptor.name, "fixture_sink");
  EXPECT_EQ(list[1]->descriptor.version, "1.2.3");
  EXPECT_EQ(list[1]->library_path, fs::canonical(kGood));
  ASSERT_NE(list[0]->descriptor.schema.find("value"), nullptr);
  EXPECT_EQ(std::get<std::int64_t>(*list[0]->descriptor.schema.find("value")->default_value), 7);
}

TEST(PluginRegistry, CreatesWorkingInstances) {
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(kGood));
  hf::PluginPtr<hanav::Layer> layer;
  ASSERT_TRUE(registry.create<hanav::Layer>("fixture_fill", layer));
  hf::PluginHostImpl host("test.fill", hanav::RobotLimits{});
  hanav::Params p;
  p.set("value", std::int64_t{42});
  ASSERT_TRUE(layer->configure(p, host));
  hanav::Costmap map(hanav::GridGeometry{4, 3, 0.5, 0.0, 0.0});
  hanav::WorldBounds bounds;
  hanav::WorldSnapshot world;
  layer->update_bounds({&world, true}, bounds);
  layer->update_costs({&world, true}, map, map.to_cells(bounds));
  EXPECT_EQ(map.at(0, 0), 42);
  EXPECT_EQ(map.at(3, 2), 42);
}

TEST(PluginRegistry, UnknownPluginIsNotFound) {
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(kGood));
  hf::PluginPtr<hanav::Sink> sink;
  const hanav::Status s = registry.create<hanav::Sink>("no_such_sink", sink);
  EXPECT_EQ(s.code(), hanav::StatusCode::kNotFound);
  EXPECT_NE(s.message().find("sink 'no_such_sink'"), std::string::npos) << s.message();
}

TEST(PluginRegistry, RefusesWrongAbiNamingBothVersions) {
  hf::PluginRegistry registry;
  const fs::path lib = kFixtures / "wrong_abi" / "libfixture_wrong_abi.so";
  const hanav::Status s = registry.load_library(lib);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("libfixture_wrong_abi.so"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("99.0"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(std::to_string(hanav::kAbiMajor) + "." + std::to_string(hanav::kAbiMinor)),
            std::string::npos) << s.message();
  EXPECT_TRUE(registry.list().empty());
  EXPECT_EQ(registry.find(hanav::PluginKind::kSink, "future_sink"), nullptr);
}

TEST(PluginRegistry, RefusesALibraryThatIsNotAHanavPlugin) {
  hf::PluginRegistry registry;
  const fs::path lib = kFixtures / "not_a_plugin" / "libfixture_not_a_plugin.so";
  const hanav::Status s = registry.load_library(lib);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("libfixture_not_a_plugin.so"), std::string::npos);
  EXPECT_NE(s.message().find("not a hanav plugin"), std::string::npos) << s.message();
  EXPECT_FALSE(mapped(lib)) << "a non-plugin must not even be dlopen'ed";
}

TEST(PluginRegistry, NonPluginsInAFolderAreSkippedButNamedFilesAreErrors) {
  hf::PluginRegistry registry;
  hf::PluginSearchPath path;
  path.entries = {kFixtures / "not_a_plugin", kFixtures / "good"};
  EXPECT_TRUE(registry.load_search_path(path).empty());
  EXPECT_EQ(registry.list().size(), 2u);
  path.entries = {kFixtures / "not_a_plugin" / "libfixture_not_a_plugin.so"};
  EXPECT_EQ(registry.load_search_path(path).size(), 1u);
}

// Issue #12: a corrupt library in a plugin folder (its section-header offset zeroed, or pointing
// past the end) crashed every command in Boost.DLL's section reader. Now: skipped with a warning,
// the good plugin beside it loads; named directly, it is an error naming the file.
TEST(PluginRegistry, ACorruptLibraryInAFolderIsSkippedAndTheOthersLoad) {
  const fs::path dir = fs::path(::testing::TempDir()) / "corrupt_plugins";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(kGood, dir / "libfixture_good.so");
  for (const auto& [name, offset] : {std::pair{"libzeroed.so", std::uint64_t{0}}, std::pair{"libpastend.so", ~std::uint64_t{0} - 64}}) {
    fs::copy_file(kGood, dir / name);
    std::fstream f(dir / name, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(0x28);  // e_shoff in a 64-bit ELF header
    f.write(reinterpret_cast<const char*>(&offset), sizeof offset);
  }
  hf::PluginRegistry registry;
  hf::PluginSearchPath path;
  path.entries = {dir};
  EXPECT_TRUE(registry.load_search_path(path).empty());
  EXPECT_EQ(registry.list().size(), 2u) << "the good library's two plugins";
  hf::PluginRegistry named;
  const hanav::Status s = named.load_library(dir / "libzeroed.so");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("libzeroed.so"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("section table"), std::string::npos) << s.message();
  fs::remove_all(dir);
}

TEST(PluginRegistry, RefusesDuplicateKindAndNameNamingBothLibraries) {
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(kGood));
  const fs::path dup = kFixtures / "duplicate" / "libfixture_duplicate.so";
  const hanav::Status s = registry.load_library(dup);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("duplicate plugin sink 'fixture_sink'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("libfixture_duplicate.so"), std::string::npos);
  EXPECT_NE(s.message().find("libfixture_good.so"), std::string::npos);
  EXPECT_EQ(registry.find(hanav::PluginKind::kSink, "fixture_sink")->descriptor.version, "1.2.3");
}

// Issue #13: the same plugin in two entries of the search path (a build tree before an install):
// the earlier entry's is used, the later is shadowed (a warning), and nothing is refused.
TEST(PluginRegistry, AnEarlierSearchPathEntryShadowsTheSamePluginInALaterOne) {
  const fs::path later = fs::path(::testing::TempDir()) / "hanav_shadow_later";
  fs::remove_all(later);
  fs::create_directories(later);
  fs::copy_file(kFixtures / "duplicate" / "libfixture_duplicate.so", later / "libfixture_duplicate.so");
  hf::PluginSearchPath path;
  path.entries = {kGood.parent_path(), later};
  hf::PluginRegistry registry;
  EXPECT_TRUE(registry.load_search_path(path).empty()) << "shadowing is not a problem";
  const hf::RegisteredPlugin* sink = registry.find(hanav::PluginKind::kSink, "fixture_sink");
  ASSERT_NE(sink, nullptr);
  EXPECT_EQ(sink->descriptor.version, "1.2.3") << "the earlier entry's";
  EXPECT_EQ(sink->library_path.filename(), "libfixture_good.so");
  // Within one folder the same plugin twice stays a problem.
  fs::copy_file(kGood, later / "libfixture_good.so");
  hf::PluginSearchPath one;
  one.entries = {later};
  hf::PluginRegistry same;
  const auto problems = same.load_search_path(one);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message().find("duplicate plugin sink 'fixture_sink'"), std::string::npos) << problems[0].message();
  fs::remove_all(later);
}

TEST(PluginRegistry, MissingLibraryIsNotFound) {
  hf::PluginRegistry registry;
  const hanav::Status s = registry.load_library(kFixtures / "nope" / "libnope.so");
  EXPECT_EQ(s.code(), hanav::StatusCode::kNotFound);
  EXPECT_NE(s.message().find("libnope.so"), std::string::npos);
}

TEST(PluginRegistry, ExceptionsFromRegistrationAreReportedWithTheLibrary) {
  hf::PluginRegistry registry;
  const hanav::Status s = registry.load_library(kFixtures / "throwing_register" / "libfixture_throwing_register.so");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("libfixture_throwing_register.so"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("registration exploded on purpose"), std::string::npos) << s.message();
}

TEST(PluginRegistry, ExceptionsFromConfigureAreCaughtAtTheBoundary) {
  hf::PluginRegistry registry;
  ASSERT_TRUE(registry.load_library(kGood));
  hf::PluginPtr<hanav::Sink> sink;
  ASSERT_TRUE(registry.create<hanav::Sink>("fixture_sink", sink));
  hf::PluginHostImpl host("test.sink", hanav::RobotLimits{});
  const hanav::Status s = hf::guarded("fixture_sink", [&] { return sink->configure(sink_params(true), host); });
  EXPECT_EQ(s.code(), hanav::StatusCode::kInternal);
  EXPECT_NE(s.message().find("plugin 'fixture_sink' threw an exception: configure exploded on purpose"), std::string::npos)
      << s.message();
}

TEST(PluginRegistry, UnloadReallyUnmapsAndReloadWorks) {
  {
    hf::PluginRegistry registry;
    ASSERT_TRUE(registry.load_library(kGood));
    EXPECT_TRUE(mapped(kGood));
    {
      hf::PluginPtr<hanav::Sink> sink;
      ASSERT_TRUE(registry.create<hanav::Sink>("fixture_sink", sink));
      registry.clear();
      // The object still holds its library: it must stay mapped until the object is gone.
      EXPECT_TRUE(mapped(kGood));
      EXPECT_TRUE(sink->consume({}));
    }
    EXPECT_FALSE(mapped(kGood)) << "dlclose did not unmap the plugin (BOOST_DLL_USE_STD_FS missing?)";
  }
  hf::PluginRegistry again;
  ASSERT_TRUE(again.load_library(kGood));
  EXPECT_TRUE(mapped(kGood));
  hf::PluginPtr<hanav::Sink> sink;
  ASSERT_TRUE(again.create<hanav::Sink>("fixture_sink", sink));
  hf::PluginHostImpl host("test.sink", hanav::RobotLimits{});
  EXPECT_TRUE(sink->configure(sink_params(false), host));
}
