#pragma once
// Errors in the inputs of overmps-compare. The tool maps InputError to exit code 2.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace overmps::compare {

/// A bad or unreadable input file (or directory). what() reads "FILE:LINE: message" when the
/// line is known (line > 0), else "FILE: message".
class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& message, long line = 0)
      : std::runtime_error(format(file, message, line)), file_(file), line_(line) {}
  const std::filesystem::path& file() const { return file_; }
  long line() const { return line_; }

 private:
  static std::string format(const std::filesystem::path& file, const std::string& message, long line) {
    std::string s = file.string();
    if (line > 0) {
      s.append(":");
      s.append(std::to_string(line));
    }
    s.append(": ");
    s.append(message);
    return s;
  }
  std::filesystem::path file_;
  long line_;
};

}  // namespace overmps::compare
