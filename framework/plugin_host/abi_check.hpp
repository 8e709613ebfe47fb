// Compares a plugin library's ABI descriptor with the host's (ecosystem.md §2.4).
#pragma once

#include "hanav/abi.hpp"
#include "hanav/status.hpp"

namespace hanav::framework {

// Ok when `plugin` may be used by a host built with `host`: same magic, same ABI major, plugin minor
// not newer than the host's, same compiler family and major, same libstdc++ release, same C++
// standard. Otherwise a message naming both versions.
Status check_abi(const AbiDescriptor* plugin, const AbiDescriptor& host);

}  // namespace hanav::framework
