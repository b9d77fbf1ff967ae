// What a plugin file needs before it is opened: the shared libraries its ELF dynamic
// section names (DT_NEEDED). dlopen cannot refuse some of them gracefully: a plugin built
// with -fsanitize=address needs libasan, whose runtime ends the whole process when it is
// loaded after the program started ("ASan runtime does not come first"), so the loader
// asks first.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::rig {

// The DT_NEEDED names of a 64-bit ELF file, in order; empty when the file is not one (or
// has no dynamic section): dlopen then says what is wrong with it.
std::vector<std::string> elf_needed_libraries(const std::filesystem::path& file);

// "" when the program may open a library that needs `needed`; else why not: a sanitizer
// runtime (libasan, libtsan, libhwasan) that is not loaded in this process already.
std::string unloadable_dependency(const std::vector<std::string>& needed);

}  // namespace eyehand::rig
