// Writing output files so that a reader never sees a half-written file and an existing file is
// only replaced by a complete new one: write to a temporary file in the same directory, flush it
// to disk, then rename it over the target (rename is atomic within one file system on POSIX).
#pragma once

#include <filesystem>
#include <string_view>

#include "auvplan/expected.hpp"

namespace auvplan {

// Writes `content` to `path` atomically. On failure the target is untouched (an earlier file of
// that name survives) and the temporary file is removed. Errors: io_write_failed naming the path.
Expected<void> write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Creates `directory` (and parents) if needed; io_write_failed naming it if that is impossible or
// if it exists and is not a directory.
Expected<void> ensure_directory(const std::filesystem::path& directory);

}  // namespace auvplan
