#pragma once
// Whole-file reads, and writes that either fully happen or leave the destination untouched.

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace autocolor::io {

// Throws InputError when the file cannot be read.
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path);

// Writes a temporary file beside `path` and renames it over `path`, so readers never see a partial file and a
// failed write leaves nothing behind. Throws InputError naming `path` on failure.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

}  // namespace autocolor::io
