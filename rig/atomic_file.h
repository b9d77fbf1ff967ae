// Files that are either absent or complete: written under a temporary name in the
// same folder, flushed, then renamed (rename is atomic on POSIX file systems), so a
// killed process never leaves a half-written file under the final name.
#pragma once

#include <filesystem>
#include <string_view>

namespace eyehand::rig {

// Throws std::runtime_error naming the file and the OS error.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes);
void write_file_atomic(const std::filesystem::path& file, const void* data, std::size_t size);

}  // namespace eyehand::rig
