// The plugin pre-check (elf_probe.hpp) on arbitrary bytes: what scanning a plugin folder reads of
// every *.so before anything else touches it.
#include "framework/plugin_host/elf_probe.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)hanav::framework::probe_elf(std::span<const unsigned char>(data, size), "hanav");
  return 0;
}
