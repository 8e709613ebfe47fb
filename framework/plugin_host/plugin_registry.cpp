#include "framework/plugin_host/plugin_registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <system_error>

#include "framework/core/log.hpp"
#include "framework/plugin_host/abi_check.hpp"
#include "framework/plugin_host/elf_probe.hpp"
#include "framework/plugin_host/guard.hpp"

#ifndef HANAV_BUILD_PLUGIN_DIR
#define HANAV_BUILD_PLUGIN_DIR ""
#endif
#ifndef HANAV_BUILD_DIR
#define HANAV_BUILD_DIR ""
#endif
#ifndef HANAV_PLUGIN_INSTALL_RELATIVE
#define HANAV_PLUGIN_INSTALL_RELATIVE "lib/hanav/plugins"
#endif

namespace hanav::framework {
namespace fs = std::filesystem;

std::string describe_plugin(PluginKind kind, std::string_view name) {
  return fmt::format("{} '{}'", to_string(kind), name);
}

namespace {

bool is_library_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 3 && (name.ends_with(".so") || name.find(".so.") != std::string::npos);
}

// The library's own check (elf_probe.hpp) before Boost.DLL or dlopen reads anything of it.
bool has_hanav_section(const fs::path& path, std::string& why_not) {
  const ElfProbe probe = probe_elf_file(path, "hanav");
  if (!probe.valid) {
    why_not = fmt::format("is not a loadable plugin library ({})", probe.problem);
    return false;
  }
  if (!probe.has_section) {
    why_not = "is not a hanav plugin library (it has no 'hanav' section; plugins end with HANAV_PLUGIN_LIBRARY)";
    return false;
  }
  return true;
}

class CollectingRegistrar final : public Registrar {
 public:
  void add(PluginDescriptor descriptor) override { collected.push_back(std::move(descriptor)); }
  std::vector<PluginDescriptor> collected;
};

}  // namespace

PluginSearchPath PluginSearchPath::standard(const std::vector<std::string>& command_line_entries) {
  PluginSearchPath path;
  for (const auto& e : command_line_entries) path.entries.emplace_back(e);
  if (const char* env = std::getenv("HANAV_PLUGIN_PATH"); env != nullptr) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      const std::string_view item = rest.substr(0, colon);
      if (!item.empty()) path.entries.emplace_back(std::string(item));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  // The build tree's plugins when this executable lives in the build tree, else the install prefix's.
  std::error_code ec;
  const fs::path exe = boost::dll::program_location(ec);
  const fs::path build_dir(HANAV_BUILD_DIR);
  bool from_build_tree = false;
  if (!ec && !build_dir.empty()) {
    const fs::path exe_dir = fs::weakly_canonical(exe.parent_path(), ec);
    const fs::path canonical_build = fs::weakly_canonical(build_dir, ec);
    const auto mismatch = std::mismatch(canonical_build.begin(), canonical_build.end(), exe_dir.begin(), exe_dir.end());
    from_build_tree = mismatch.first == canonical_build.end();
  }
  if (from_build_tree) {
    path.entries.emplace_back(HANAV_BUILD_PLUGIN_DIR);
  } else if (!ec) {
    path.entries.push_back(exe.parent_path().parent_path() / HANAV_PLUGIN_INSTALL_RELATIVE);
  }
  return path;
}

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() { clear(); }

Status PluginRegistry::load_library(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Status::not_found(fmt::format("{}: plugin library not found", path.string()));
  const fs::path canonical = fs::canonical(path, ec);
  if (std::find(libraries_.begin(), libraries_.end(), canonical) != libraries_.end()) return Status::ok();

  std::string why_not;
  if (!has_hanav_section(canonical, why_not)) return Status::invalid(fmt::format("{}: {}", path.string(), why_not));

  std::shared_ptr<boost::dll::shared_library> library;
  try {
    library = std::make_shared<boost::dll::shared_library>(
        canonical, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    return Status::invalid(fmt::format("{}: cannot load plugin library: {}", path.string(), e.what()));
  }
  if (!library->has("hanav_abi") || !library->has("hanav_register")) {
    return Status::invalid(fmt::format("{}: is not a hanav plugin library (missing the hanav_abi/hanav_register "
                                       "aliases)", path.string()));
  }
  const AbiDescriptor* abi = nullptr;
  {
    Status s = guarded(path.filename().string(), [&] {
      abi = library->get_alias<AbiEntry>("hanav_abi")();
      return Status::ok();
    });
    if (!s) return s;
  }
  if (Status s = check_abi(abi, current_abi()); !s) return Status::invalid(fmt::format("{}: {}", path.string(), s.message()));

  CollectingRegistrar registrar;
  if (Status s = guarded(path.filename().string(), [&] {
        library->get_alias<RegisterEntry>("hanav_register")(registrar);
        return Status::ok();
      });
      !s) {
    return Status::invalid(fmt::format("{}: registration failed: {}", path.string(), s.message()));
  }
  // Check the whole library before registering any of it, so a refused library leaves no trace.
  std::vector<bool> shadowed(registrar.collected.size(), false);
  for (std::size_t i = 0; i < registrar.collected.size(); ++i) {
    const PluginDescriptor& d = registrar.collected[i];
    if (d.create == nullptr || d.name.empty()) {
      return Status::invalid(fmt::format("{}: registers a plugin without a name or factory", path.string()));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (registrar.collected[j].kind == d.kind && registrar.collected[j].name == d.name) {
        return Status::invalid(fmt::format("{}: registers plugin {} twice", path.string(), describe_plugin(d.kind, d.name)));
      }
    }
    if (const RegisteredPlugin* existing = find(d.kind, d.name); existing != nullptr) {
      const auto from = std::find_if(library_entry_.begin(), library_entry_.end(),
                                     [&](const auto& e) { return e.first == existing->library_path; });
      if (entry_ >= 0 && from != library_entry_.end() && from->second < entry_) {
        shadowed[i] = true;  // an earlier search-path entry has it: that one is used
        continue;
      }
      return Status::invalid(fmt::format("{}: duplicate plugin {}: already registered by {}", path.string(),
                                         describe_plugin(d.kind, d.name),
                                         existing->library_path.empty() ? std::string("the host")
                                                                        : existing->library_path.string()));
    }
  }
  bool any = false;
  for (std::size_t i = 0; i < registrar.collected.size(); ++i) {
    PluginDescriptor& d = registrar.collected[i];
    if (shadowed[i]) {
      log::warn("{}: {} is shadowed by {} (earlier on the plugin search path)", path.string(),
                describe_plugin(d.kind, d.name), find(d.kind, d.name)->library_path.string());
      continue;
    }
    log::debug("registered {} from {}", describe_plugin(d.kind, d.name), canonical.string());
    plugins_.push_back({std::move(d), canonical, library});
    any = true;
  }
  libraries_.push_back(canonical);  // also when every plugin was shadowed: not loaded again
  if (any && entry_ >= 0) library_entry_.emplace_back(canonical, entry_);  // a library named directly shadows nothing
  return Status::ok();
}

std::vector<Status> PluginRegistry::load_search_path(const PluginSearchPath& path) {
  std::vector<Status> problems;
  for (const fs::path& entry : path.entries) {
    entry_ = next_entry_++;  // never reused: entries of earlier calls stay earlier
    std::error_code ec;
    if (fs::is_directory(entry, ec)) {
      std::vector<fs::path> files;
      for (const auto& item : fs::directory_iterator(entry, ec)) {
        if (item.is_regular_file(ec) && is_library_file(item.path())) files.push_back(item.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& file : files) {
        // A foreign library is skipped quietly; a file that is not even a well-formed shared
        // object (corrupt, truncated, a script named .so) is skipped with a warning. Neither stops
        // the scan.
        const ElfProbe probe = probe_elf_file(file, "hanav");
        if (!probe.valid) {
          log::warn("skipping {}: not a loadable plugin library ({})", file.string(), probe.problem);
          continue;
        }
        if (!probe.has_section) {
          log::debug("skipping {}: no 'hanav' section (not a hanav plugin)", file.string());
          continue;
        }
        if (Status s = load_library(file); !s) problems.push_back(std::move(s));
      }
    } else if (fs::exists(entry, ec)) {
      if (Status s = load_library(entry); !s) problems.push_back(std::move(s));
    } else {
      log::debug("plugin path entry {} does not exist", entry.string());
    }
  }
  entry_ = -1;
  return problems;
}

Status PluginRegistry::add_static(PluginDescriptor descriptor) {
  if (const RegisteredPlugin* existing = find(descriptor.kind, descriptor.name); existing != nullptr) {
    return Status::invalid(fmt::format("duplicate plugin {}", describe_plugin(descriptor.kind, descriptor.name)));
  }
  plugins_.push_back({std::move(descriptor), {}, nullptr});
  return Status::ok();
}

const RegisteredPlugin* PluginRegistry::find(PluginKind kind, std::string_view name) const {
  for (const auto& p : plugins_)
    if (p.descriptor.kind == kind && p.descriptor.name == name) return &p;
  return nullptr;
}

std::vector<const RegisteredPlugin*> PluginRegistry::find_by_name(std::string_view name) const {
  std::vector<const RegisteredPlugin*> out;
  for (const auto& p : plugins_)
    if (p.descriptor.name == name) out.push_back(&p);
  return out;
}

std::vector<const RegisteredPlugin*> PluginRegistry::list() const {
  std::vector<const RegisteredPlugin*> out;
  for (const auto& p : plugins_) out.push_back(&p);
  std::sort(out.begin(), out.end(), [](const RegisteredPlugin* a, const RegisteredPlugin* b) {
    if (a->descriptor.kind != b->descriptor.kind) return a->descriptor.kind < b->descriptor.kind;
    return a->descriptor.name < b->descriptor.name;
  });
  return out;
}

std::vector<fs::path> PluginRegistry::loaded_libraries() const { return libraries_; }

Status PluginRegistry::create(PluginKind kind, std::string_view name, PluginPtr<Plugin>& out) const {
  const RegisteredPlugin* entry = find(kind, name);
  if (entry == nullptr) {
    return Status::not_found(fmt::format("no plugin {} is registered (see `hanav plugins`)", describe_plugin(kind, name)));
  }
  Plugin* raw = nullptr;
  Status s = guarded(entry->descriptor.name, [&] {
    raw = entry->descriptor.create();
    return Status::ok();
  });
  if (!s) return s;
  if (raw == nullptr) return Status::internal(fmt::format("plugin {}: factory returned null", describe_plugin(kind, name)));
  out = PluginPtr<Plugin>(raw, LibraryHoldingDeleter(entry->library));
  if (out->kind() != kind) {
    return Status::internal(fmt::format("plugin {} created an object of kind {}", describe_plugin(kind, name),
                                        to_string(out->kind())));
  }
  return Status::ok();
}

void PluginRegistry::clear() {
  plugins_.clear();
  libraries_.clear();
  library_entry_.clear();
}

}  // namespace hanav::framework
