// Writing a file so that it is either the complete new content or absent /
// the old one: the bytes go to a temporary file in the same folder, every
// write is checked, the file is flushed to disk (fsync) and renamed over the
// target. A failure (disk full, file size limit, no such folder) removes the
// temporary file and throws std::runtime_error naming the file and the cause.
#pragma once

#include <filesystem>
#include <string_view>

namespace navion {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace navion
