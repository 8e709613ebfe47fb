// Does a file look like a hanav plugin library? A check of the ELF header and the section table
// that trusts nothing read from the file: every offset and count is checked against the file's
// size before anything is read there, and reads are bounded (issue #12: Boost.DLL's section
// reader followed offsets from the file and crashed, or grew without bound, on a corrupt one).
// Only 64-bit ELF shared objects of this machine's byte order pass; the section names come from
// the section-name string table (e_shstrndx), each bounded by that table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace hanav::framework {

struct ElfProbe {
  bool valid = false;        // a well-formed 64-bit ELF shared object of this machine
  bool has_section = false;  // ... with the section asked for
  std::string problem;       // why not valid (empty when valid)
};

// Reads `size` bytes at `offset` into `out`; false when it cannot.
using ElfReader = std::function<bool(std::uint64_t offset, std::size_t size, unsigned char* out)>;

// The probe of a file of `file_size` bytes read through `read`, for a section called `section`.
ElfProbe probe_elf(std::uint64_t file_size, const ElfReader& read, std::string_view section);
// The same over bytes in memory (tests and the fuzz target).
ElfProbe probe_elf(std::span<const unsigned char> bytes, std::string_view section);
// The same over a file (a directory, an unreadable or a special file is not valid).
ElfProbe probe_elf_file(const std::filesystem::path& path, std::string_view section);

}  // namespace hanav::framework
