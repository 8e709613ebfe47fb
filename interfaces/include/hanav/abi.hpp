// The plugin ABI descriptor.
//
// What it is for: every plugin library exports a descriptor of the ABI it was built against. The
// host reads it *before* calling anything else in the library and refuses a library whose ABI
// major differs, whose minor is newer than the host's, or whose compiler family / C++ standard
// library differ, naming both versions (ecosystem.md §2.4).
//
// The version rule (CHANGELOG.md records every change under it):
//   A minor version (kAbiMinor + 1) may only add:
//     - fields appended at the end of structs the host allocates and hands to plugins by pointer or
//       reference (WorldSnapshot, TermCycle, TermInput, PredictionRequest, ModeInput, CycleOutput, ...);
//       an older plugin reads the prefix it knows, and a new field's default keeps the old meaning;
//     - enumerators appended at the end of an enum (plugins must treat unknown values as "other");
//     - new types, new headers, new inline helpers, new overloads (never a changed signature).
//   Anything else needs a new major: a virtual function added, removed or reordered in a plugin
//   interface; a size or layout change of a type a plugin allocates, returns by value or resizes
//   (TermSignature, SolverCapabilities, SolveResult, HumanPrediction, Knot, ...); a changed meaning.
//   The host loads plugins of its own major and of any minor up to its own. tests/fixtures/abi_1_1
//   holds a frozen copy of the 1.1 headers and a term plugin built against it that the tests load
//   and run, so every later minor proves it still runs 1.1 plugins.
// Before 1.1 nothing was released: 1.0 grew in place (Term::evaluate_constraints among others) and
// no 1.0 plugin is supported; 1.1 is the first frozen contract.
#pragma once

#include <cstdint>

namespace hanav {

inline constexpr std::uint32_t kAbiMagic = 0x56414e48;  // "HNAV"
inline constexpr std::uint32_t kAbiMajor = 1;
inline constexpr std::uint32_t kAbiMinor = 3;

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
