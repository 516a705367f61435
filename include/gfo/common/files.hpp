// Whole files as text. Errors are std::runtime_error naming the file and the system's reason:
// "out/x/results.json: cannot be written: No such file or directory".
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace gfo {

// Writes `contents` to a temporary file beside `file` and renames it over `file`, so that a
// reader (or a crash) sees the old file or the new one, never half of one. SIGINT, SIGTERM and
// SIGHUP are blocked in the calling thread meanwhile, so a signal that ends the program takes
// effect after the write. The folder must exist.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

// The most read_file reads: 4 GiB (the largest result sets are some hundreds of MB).
inline constexpr std::size_t kMaxReadBytes = std::size_t{4} << 30;

// The whole content of `file`, byte for byte. Throws std::runtime_error naming the file when it
// cannot be read, is not a regular file (a FIFO, which would block, a device such as /dev/zero,
// which never ends, a folder) or is larger than kMaxReadBytes.
std::string read_file(const std::filesystem::path& file);

}  // namespace gfo
