#pragma once
// Small helpers to split text lines into numbers, reporting the file and line of bad input.
#include <filesystem>
#include <string>
#include <vector>

namespace overmps::compare {

/// Trims spaces, tabs and CR at both ends.
std::string trim(const std::string& s);

/// Splits on `sep` (e.g. ','), trimming each field.
std::vector<std::string> split(const std::string& s, char sep);

/// Splits on runs of whitespace.
std::vector<std::string> splitWs(const std::string& s);

/// Parses a whole field as a double (accepts nan/inf); throws InputError(file, line) if not.
double parseNumber(const std::string& field, const std::filesystem::path& file, long line);

/// Reads a whole file into lines (throws InputError if it cannot be opened).
std::vector<std::string> readLines(const std::filesystem::path& file);

}  // namespace overmps::compare
