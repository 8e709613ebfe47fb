// The plugin pre-check (framework/plugin_host/elf_probe.hpp) on a real plugin and on the corrupt
// versions a hostile or broken file can be: every offset, count and index out of range is refused
// with a reason, never followed (issue #12: a zeroed or huge section-header offset crashed every
// command that scanned the folder).
#include "framework/plugin_host/elf_probe.hpp"

#include <elf.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

namespace hf = hanav::framework;
namespace fs = std::filesystem;

namespace {

const fs::path kGood = fs::path(HANAV_FIXTURE_PLUGIN_DIR) / "good" / "libfixture_good.so";

std::vector<unsigned char> read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Elf64_Ehdr& header_of(std::vector<unsigned char>& bytes) { return *reinterpret_cast<Elf64_Ehdr*>(bytes.data()); }

Elf64_Shdr& section_of(std::vector<unsigned char>& bytes, std::size_t i) {
  return *reinterpret_cast<Elf64_Shdr*>(bytes.data() + header_of(bytes).e_shoff + i * sizeof(Elf64_Shdr));
}

// A mutated copy of the good plugin and what probing it says.
template <class Mutate>
hf::ElfProbe probe_mutated(Mutate mutate) {
  std::vector<unsigned char> bytes = read_all(kGood);
  mutate(bytes);
  return hf::probe_elf(bytes, "hanav");
}

TEST(ElfProbe, ARealPluginHasItsSectionAndAForeignNameIsAbsent) {
  const hf::ElfProbe p = hf::probe_elf_file(kGood, "hanav");
  EXPECT_TRUE(p.valid) << p.problem;
  EXPECT_TRUE(p.has_section);
  const hf::ElfProbe q = hf::probe_elf_file(kGood, "no_such_section");
  EXPECT_TRUE(q.valid);
  EXPECT_FALSE(q.has_section);
  EXPECT_TRUE(hf::probe_elf_file(kGood, ".text").has_section);
}

TEST(ElfProbe, CorruptHeadersAndTablesAreRefusedWithAReason) {
  struct Case {
    const char* what;
    void (*mutate)(std::vector<unsigned char>&);
  };
  const Case cases[] = {
      {"section-header offset zeroed", [](auto& b) { header_of(b).e_shoff = 0; }},
      {"section-header offset past the end", [](auto& b) { header_of(b).e_shoff = b.size() - 8; }},
      {"section-header offset huge", [](auto& b) { header_of(b).e_shoff = std::numeric_limits<Elf64_Off>::max() - 16; }},
      {"section count huge", [](auto& b) { header_of(b).e_shnum = 65535; }},
      {"section count zero", [](auto& b) { header_of(b).e_shnum = 0; }},
      {"entry size wrong", [](auto& b) { header_of(b).e_shentsize = 12; }},
      {"name-table index out of range", [](auto& b) { header_of(b).e_shstrndx = header_of(b).e_shnum; }},
      {"name table past the end", [](auto& b) { section_of(b, header_of(b).e_shstrndx).sh_offset = b.size(); }},
      {"name table huge", [](auto& b) { section_of(b, header_of(b).e_shstrndx).sh_size = std::numeric_limits<Elf64_Xword>::max(); }},
      {"name table not a string table", [](auto& b) { section_of(b, header_of(b).e_shstrndx).sh_type = SHT_PROGBITS; }},
      {"not ELF", [](auto& b) { b[1] = 'X'; }},
      {"32-bit class", [](auto& b) { b[EI_CLASS] = ELFCLASS32; }},
      {"other byte order", [](auto& b) { b[EI_DATA] = ELFDATA2MSB; }},
      {"an executable", [](auto& b) { header_of(b).e_type = ET_EXEC; }},
      {"truncated to the header", [](auto& b) { b.resize(sizeof(Elf64_Ehdr)); }},
      {"truncated inside the header", [](auto& b) { b.resize(20); }},
      {"empty", [](auto& b) { b.clear(); }},
  };
  for (const Case& c : cases) {
    const hf::ElfProbe p = probe_mutated(c.mutate);
    EXPECT_FALSE(p.valid) << c.what;
    EXPECT_FALSE(p.has_section) << c.what;
    EXPECT_FALSE(p.problem.empty()) << c.what;
  }
}

TEST(ElfProbe, NamesOutsideTheNameTableNameNothing) {
  const hf::ElfProbe p = probe_mutated([](std::vector<unsigned char>& b) {
    for (std::size_t i = 0; i < header_of(b).e_shnum; ++i) section_of(b, i).sh_name = 0xffffffffu;
  });
  EXPECT_TRUE(p.valid) << p.problem;
  EXPECT_FALSE(p.has_section);
  // The name table without its final NUL: a name running to its end is cut there, not read past.
  const hf::ElfProbe q = probe_mutated([](std::vector<unsigned char>& b) {
    Elf64_Shdr& names = section_of(b, header_of(b).e_shstrndx);
    std::memset(b.data() + names.sh_offset, 'a', names.sh_size);
  });
  EXPECT_TRUE(q.valid) << q.problem;
  EXPECT_FALSE(q.has_section);
}

TEST(ElfProbe, DirectoriesAndMissingFilesAreNotValid) {
  EXPECT_FALSE(hf::probe_elf_file(kGood.parent_path(), "hanav").valid);
  EXPECT_FALSE(hf::probe_elf_file(kGood.parent_path() / "missing.so", "hanav").valid);
}

}  // namespace
