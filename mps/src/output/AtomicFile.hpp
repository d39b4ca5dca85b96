#pragma once
#include <filesystem>
#include <string>

namespace overmps {

/// Writes `text` to `path` through a temporary file in the same directory and a rename, so a
/// killed run never leaves a truncated file behind.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

/// The temporary name used for `path` before the rename.
std::filesystem::path temporaryPath(const std::filesystem::path& path);

}  // namespace overmps
