// Finds, checks, loads and registers plugin libraries (Boost.DLL; ARCHITECTURE.md §4).
//
// A library is a hanav plugin when it has the private ELF section `hanav` holding the two aliases
// `hanav_abi` and `hanav_register` (see interfaces/include/hanav/register.hpp). Loading:
//   1. a checked ELF pre-filter (elf_probe.hpp: no dlopen, no static constructors run, no offset
//      from the file trusted) for the `hanav` section. Scanning a folder, a foreign library is
//      skipped quietly and a malformed one with a warning; neither stops the scan;
//   2. dlopen with rtld_now | rtld_local (a missing symbol fails here, not mid-run);
//   3. read `hanav_abi` and compare with the host's; refuse a mismatch naming both versions;
//   4. call `hanav_register` with a registrar that copies every descriptor into the host;
//   5. refuse a kind+name already registered, naming both libraries.
// The registry holds each library through a shared_ptr that every created object also holds, so
// `clear()` unmaps a library once its last object is gone.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "framework/plugin_host/plugin_ptr.hpp"
#include "hanav/register.hpp"

namespace hanav::framework {

struct RegisteredPlugin {
  PluginDescriptor descriptor;
  std::filesystem::path library_path;  // empty for statically registered plugins
  std::shared_ptr<const boost::dll::shared_library> library;
};

// Where plugin libraries are searched, in order (ARCHITECTURE.md §4).
struct PluginSearchPath {
  std::vector<std::filesystem::path> entries;  // folders or library files
  // --plugin-path entries, then HANAV_PLUGIN_PATH (colon-separated), then the build tree's plugin
  // folder when this executable runs from the build tree, else the install prefix's.
  static PluginSearchPath standard(const std::vector<std::string>& command_line_entries);
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads one library file. Non-ok with a message naming the file for: a file that does not exist,
  // a library that is not a hanav plugin, a wrong ABI, a failed dlopen, a registration that throws,
  // a duplicate kind+name.
  Status load_library(const std::filesystem::path& path);
  // Loads every `*.so` of the folders (non-recursive, sorted by name, so deterministic) and every
  // library file named on the path. In folders, libraries without the `hanav` section are skipped;
  // files named directly must be hanav plugins. A plugin that an earlier entry of the path already
  // registered is shadowed: the earlier one is used and a warning names both (a build tree before
  // an install); the same plugin twice within one entry is a problem. Returns one message per
  // problem.
  std::vector<Status> load_search_path(const PluginSearchPath& path);
  // For unit tests: registers a descriptor of a statically linked plugin.
  Status add_static(PluginDescriptor descriptor);

  [[nodiscard]] const RegisteredPlugin* find(PluginKind kind, std::string_view name) const;
  [[nodiscard]] std::vector<const RegisteredPlugin*> find_by_name(std::string_view name) const;
  // Sorted by kind, then name.
  [[nodiscard]] std::vector<const RegisteredPlugin*> list() const;
  [[nodiscard]] std::vector<std::filesystem::path> loaded_libraries() const;

  // Creates an instance. Non-ok when the plugin is unknown or its factory throws or returns null.
  Status create(PluginKind kind, std::string_view name, PluginPtr<Plugin>& out) const;
  template <class T>
  Status create(std::string_view name, PluginPtr<T>& out) const {
    PluginPtr<Plugin> base;
    Status s = create(T::kKind, name, base);
    if (!s) return s;
    // The kind was checked against the descriptor and the object's own kind(): static_cast is safe.
    out = PluginPtr<T>(static_cast<T*>(base.release()), base.get_deleter());
    return s;
  }

  // Drops every registration and the registry's hold on the libraries.
  void clear();

 private:
  std::vector<RegisteredPlugin> plugins_;
  std::vector<std::filesystem::path> libraries_;  // canonical paths already loaded
  // While load_search_path runs: the entry being loaded, and the entry each library came from.
  int entry_ = -1;
  int next_entry_ = 0;
  std::vector<std::pair<std::filesystem::path, int>> library_entry_;
};

// "plugin kind 'layer' name 'static_map'" style identification for messages.
std::string describe_plugin(PluginKind kind, std::string_view name);

}  // namespace hanav::framework
