#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace overmps {

/// probes.csv: header `time,<names>`, then one row per step. Each row goes to the file in one
/// write() as soon as it is known, so a killed run leaves only complete rows (a row never
/// spans two writes) and loses none it had computed.
class ProbeCsv {
 public:
  /// A new file with its header, or (append) the rows of an existing one continued.
  ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& names, bool append);
  ~ProbeCsv();
  ProbeCsv(const ProbeCsv&) = delete;
  ProbeCsv& operator=(const ProbeCsv&) = delete;
  void row(double time, const std::vector<double>& values);
  /// The file's length in bytes: where a restart cuts it.
  std::uint64_t bytes() const { return bytes_; }

 private:
  void write(const std::string& text);
  std::filesystem::path file_;
  int fd_ = -1;
  std::uint64_t bytes_ = 0;
};

}  // namespace overmps
