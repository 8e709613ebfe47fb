// The plugin ABI descriptor.
//
// What it is for: every plugin library exports a descriptor of the ABI it was built against. The
// host reads it *before* calling anything else in the library and refuses a library whose ABI
// major differs, whose minor is newer than the host's, or whose compiler family / C++ standard
// library differ, naming both versions (ecosystem.md §2.4). Raise kAbiMajor on any incompatible
// change of an interface header and record it in CHANGELOG.md; raise kAbiMinor when adding.
#pragma once

#include <cstdint>

namespace hanav {

inline constexpr std::uint32_t kAbiMagic = 0x56414e48;  // "HNAV"
inline constexpr std::uint32_t kAbiMajor = 1;
inline constexpr std::uint32_t kAbiMinor = 0;

struct AbiDescriptor {
  std::uint32_t magic = 0;
  std::uint32_t abi_major = 0;
  std::uint32_t abi_minor = 0;
  std::uint32_t compiler_id = 0;     // 1 gcc, 2 clang
  std::uint32_t compiler_major = 0;  // __GNUC__ / __clang_major__
  std::uint32_t stdlib_release = 0;  // _GLIBCXX_RELEASE (libstdc++ only)
  std::uint32_t cxx_standard = 0;    // __cplusplus / 100 (e.g. 2020)
};

constexpr AbiDescriptor current_abi() {
  AbiDescriptor d;
  d.magic = kAbiMagic;
  d.abi_major = kAbiMajor;
  d.abi_minor = kAbiMinor;
#if defined(__clang__)
  d.compiler_id = 2;
  d.compiler_major = __clang_major__;
#elif defined(__GNUC__)
  d.compiler_id = 1;
  d.compiler_major = __GNUC__;
#endif
#if defined(_GLIBCXX_RELEASE)
  d.stdlib_release = _GLIBCXX_RELEASE;
#endif
  d.cxx_standard = static_cast<std::uint32_t>(__cplusplus / 100);
  return d;
}

}  // namespace hanav
