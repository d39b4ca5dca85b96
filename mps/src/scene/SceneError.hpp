#pragma once
#include <stdexcept>
#include <string>

namespace overmps {

/// Bad input: names the file, the line (1-based; 0 when unknown) and the key path.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key, const std::string& message) {
    std::string s = file;
    // Appended piece by piece: g++ 12 warns (-Wrestrict, falsely) on ":" + std::to_string(line).
    if (line > 0) s.append(":").append(std::to_string(line));
    s += ": ";
    if (!key.empty()) s.append("key '").append(key).append("': ");
    return s.append(message);
  }
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace overmps
