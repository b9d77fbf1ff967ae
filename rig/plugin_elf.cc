#include "rig/plugin_elf.h"

#include <elf.h>
#include <link.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace eyehand::rig {

namespace {

template <typename T>
bool read_at(const std::string& bytes, std::uint64_t offset, T& out) {
  if (offset > bytes.size() || bytes.size() - offset < sizeof(T)) return false;
  std::memcpy(&out, bytes.data() + offset, sizeof(T));
  return true;
}

// Whether a library whose soname starts with `prefix` is loaded in this process.
bool loaded(const std::string& prefix) {
  struct Search {
    const std::string* prefix;
    bool found = false;
  } search{&prefix};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        const std::string base = name.substr(name.rfind('/') == std::string::npos ? 0 : name.rfind('/') + 1);
        if (base.rfind(*s->prefix, 0) == 0) s->found = true;
        return s->found ? 1 : 0;
      },
      &search);
  return search.found;
}

}  // namespace

std::vector<std::string> elf_needed_libraries(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Elf64_Ehdr header;
  if (!read_at(bytes, 0, header) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 || header.e_ident[EI_CLASS] != ELFCLASS64)
    return {};
  std::vector<std::string> out;
  for (std::uint16_t i = 0; i < header.e_shnum; ++i) {
    Elf64_Shdr dynamic;
    if (!read_at(bytes, header.e_shoff + std::uint64_t{i} * header.e_shentsize, dynamic) || dynamic.sh_type != SHT_DYNAMIC) continue;
    Elf64_Shdr strings;
    if (!read_at(bytes, header.e_shoff + std::uint64_t{dynamic.sh_link} * header.e_shentsize, strings)) return {};
    for (std::uint64_t at = dynamic.sh_offset; at + sizeof(Elf64_Dyn) <= dynamic.sh_offset + dynamic.sh_size; at += sizeof(Elf64_Dyn)) {
      Elf64_Dyn entry;
      if (!read_at(bytes, at, entry) || entry.d_tag == DT_NULL) break;
      if (entry.d_tag != DT_NEEDED) continue;
      const std::uint64_t name = strings.sh_offset + entry.d_un.d_val;
      if (name >= bytes.size()) return {};
      out.emplace_back(bytes.c_str() + name);  // NUL-terminated within the string table
    }
    break;
  }
  return out;
}

std::string unloadable_dependency(const std::vector<std::string>& needed) {
  for (const char* runtime : {"libasan.so", "libtsan.so", "libhwasan.so"}) {
    for (const std::string& lib : needed) {
      if (lib.rfind(runtime, 0) != 0 || loaded(runtime)) continue;
      return "it needs the sanitizer runtime " + lib +
             ", which this program was not built with and which cannot be loaded into a running program (it would end "
             "it): rebuild the plugin without -fsanitize, or use it with an eyehand built with the same sanitizer";
    }
  }
  return "";
}

}  // namespace eyehand::rig
