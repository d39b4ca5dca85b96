#pragma once
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace overmps {

/// probes.csv: header `time,<names>`, then one row per step. Rows are buffered and appended
/// whole (each flush ends on a complete row), so a killed run leaves only complete rows.
class ProbeCsv {
 public:
  ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& names, bool append);
  ~ProbeCsv();
  ProbeCsv(const ProbeCsv&) = delete;
  ProbeCsv& operator=(const ProbeCsv&) = delete;
  void row(double time, const std::vector<double>& values);
  void flush();

 private:
  std::FILE* f_ = nullptr;
  std::string buffer_;
};

}  // namespace overmps
