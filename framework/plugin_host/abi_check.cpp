#include "framework/plugin_host/abi_check.hpp"

#include <fmt/format.h>

namespace hanav::framework {

namespace {
const char* compiler_name(std::uint32_t id) { return id == 1 ? "gcc" : id == 2 ? "clang" : "unknown compiler"; }
}  // namespace

Status check_abi(const AbiDescriptor* plugin, const AbiDescriptor& host) {
  if (plugin == nullptr || plugin->magic != kAbiMagic) {
    return Status::invalid("its hanav_abi descriptor is missing or corrupt (wrong magic)");
  }
  if (plugin->abi_major != host.abi_major || plugin->abi_minor > host.abi_minor) {
    return Status::invalid(fmt::format("plugin ABI version {}.{} is incompatible with host ABI version {}.{} (rebuild "
                                       "the plugin against this hanav SDK)",
                                       plugin->abi_major, plugin->abi_minor, host.abi_major, host.abi_minor));
  }
  if (plugin->compiler_id != host.compiler_id || plugin->compiler_major != host.compiler_major) {
    return Status::invalid(fmt::format("plugin was built with {} {}, the host with {} {}",
                                       compiler_name(plugin->compiler_id), plugin->compiler_major,
                                       compiler_name(host.compiler_id), host.compiler_major));
  }
  if (plugin->stdlib_release != host.stdlib_release || plugin->cxx_standard != host.cxx_standard) {
    return Status::invalid(fmt::format("plugin was built with libstdc++ {} / C++ {}, the host with libstdc++ {} / C++ {}",
                                       plugin->stdlib_release, plugin->cxx_standard, host.stdlib_release,
                                       host.cxx_standard));
  }
  return Status::ok();
}

}  // namespace hanav::framework
