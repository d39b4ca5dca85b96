#pragma once
// SHA-256 (FIPS 180-4) of a file, to recognise the measurement file the tool was validated with.
#include <filesystem>
#include <string>

namespace overmps::compare {

/// Lower-case hex digest of `data`.
std::string sha256Hex(const std::string& data);
/// Lower-case hex digest of the file's bytes; throws InputError when it cannot be read.
std::string sha256File(const std::filesystem::path& file);

}  // namespace overmps::compare
