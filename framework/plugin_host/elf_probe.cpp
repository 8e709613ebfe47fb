#include "framework/plugin_host/elf_probe.hpp"

#include <elf.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <vector>

namespace hanav::framework {

namespace {

// Bounds on what a plugin's section table may make us read (a real one: tens of sections, a
// string table of a few hundred bytes).
constexpr std::uint64_t kMaxSections = 4096;
constexpr std::uint64_t kMaxNameTable = 1 << 20;

// [offset, offset + size) lies inside a file of `file_size` bytes (no overflow).
bool inside(std::uint64_t offset, std::uint64_t size, std::uint64_t file_size) {
  return offset <= file_size && size <= file_size - offset;
}

ElfProbe refused(std::string why) {
  ElfProbe p;
  p.problem = std::move(why);
  return p;
}

}  // namespace

// The ELF layout: the System V gABI, "ELF header" and "Sections" (e_shoff, e_shentsize, e_shnum,
// e_shstrndx; sh_name indexes the section-name string table), as declared in glibc's <elf.h>.
ElfProbe probe_elf(std::uint64_t file_size, const ElfReader& read, std::string_view section) {
  Elf64_Ehdr header;
  if (file_size < sizeof header) return refused("too short for an ELF header");
  if (!read(0, sizeof header, reinterpret_cast<unsigned char*>(&header))) return refused("cannot be read");
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) return refused("not an ELF file");
  if (header.e_ident[EI_CLASS] != ELFCLASS64) return refused("not a 64-bit ELF file");
  const unsigned char native = std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;
  if (header.e_ident[EI_DATA] != native) return refused("an ELF file of the other byte order");
  if (header.e_type != ET_DYN) return refused("not an ELF shared object");
#if defined(__x86_64__)
  if (header.e_machine != EM_X86_64) return refused("an ELF file for another machine (not x86-64)");
#elif defined(__aarch64__)
  if (header.e_machine != EM_AARCH64) return refused("an ELF file for another machine (not AArch64)");
#endif
  if (header.e_shoff == 0 || header.e_shnum == 0) return refused("an ELF file without a section table");
  if (header.e_shentsize != sizeof(Elf64_Shdr)) return refused("an ELF file with a malformed section table entry size");
  if (header.e_shnum > kMaxSections) return refused("an ELF file with more sections than a plugin has");
  if (header.e_shstrndx == SHN_UNDEF || header.e_shstrndx >= header.e_shnum) {
    return refused("an ELF file whose section-name table index is out of range");
  }
  const std::uint64_t table_size = std::uint64_t{header.e_shnum} * sizeof(Elf64_Shdr);
  if (!inside(header.e_shoff, table_size, file_size)) return refused("an ELF file whose section table lies outside the file");
  std::vector<Elf64_Shdr> sections(header.e_shnum);
  if (!read(header.e_shoff, table_size, reinterpret_cast<unsigned char*>(sections.data()))) {
    return refused("cannot be read (section table)");
  }
  const Elf64_Shdr& names = sections[header.e_shstrndx];
  if (names.sh_type != SHT_STRTAB) return refused("an ELF file whose section-name table is not a string table");
  if (names.sh_size == 0 || names.sh_size > kMaxNameTable) return refused("an ELF file with a malformed section-name table size");
  if (!inside(names.sh_offset, names.sh_size, file_size)) return refused("an ELF file whose section-name table lies outside the file");
  std::vector<unsigned char> table(names.sh_size);
  if (!read(names.sh_offset, table.size(), table.data())) return refused("cannot be read (section names)");
  ElfProbe probe;
  probe.valid = true;
  for (const Elf64_Shdr& s : sections) {
    if (s.sh_name >= table.size()) continue;  // a name outside the table names nothing
    const auto* begin = reinterpret_cast<const char*>(table.data()) + s.sh_name;
    const std::size_t length = strnlen(begin, table.size() - s.sh_name);
    if (std::string_view(begin, length) == section) probe.has_section = true;
  }
  return probe;
}

ElfProbe probe_elf(std::span<const unsigned char> bytes, std::string_view section) {
  return probe_elf(
      bytes.size(),
      [&](std::uint64_t offset, std::size_t size, unsigned char* out) {
        if (!inside(offset, size, bytes.size())) return false;
        std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(offset), size, out);
        return true;
      },
      section);
}

ElfProbe probe_elf_file(const std::filesystem::path& path, std::string_view section) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return refused("not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return refused("cannot be read (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) return refused("cannot be opened");
  return probe_elf(
      size,
      [&](std::uint64_t offset, std::size_t n, unsigned char* out) {
        in.clear();
        in.seekg(static_cast<std::streamoff>(offset));
        in.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n));
        return static_cast<std::size_t>(in.gcount()) == n;
      },
      section);
}

}  // namespace hanav::framework
