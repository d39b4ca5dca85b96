#include "experiment_reader.hpp"

#include "input_error.hpp"
#include "text_table.hpp"

namespace overmps::compare {

std::map<std::string, TimeSeries> readExperiment(const std::filesystem::path& file) {
  // File column k (1..12) -> true probe name. File label H1 (col 9) is H3, label H3 (col 11) H1.
  static const char* names[12] = {"P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "H3", "H2", "H1", "H4"};
  auto lines = readLines(file);
  if (lines.empty()) throw InputError(file, "empty file");
  std::map<std::string, TimeSeries> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {  // line 1 is the header
    auto f = splitWs(lines[i]);
    if (f.empty()) continue;
    long ln = static_cast<long>(i + 1);
    if (f.size() != 13) throw InputError(file, "expected 13 numbers, found " + std::to_string(f.size()), ln);
    double t = parseNumber(f[0], file, ln);
    for (int k = 0; k < 12; ++k) out[names[k]].push(t, parseNumber(f[k + 1], file, ln));
  }
  if (out.empty()) throw InputError(file, "no data rows");
  for (auto& [n, s] : out) normalise(s);
  return out;
}

}  // namespace overmps::compare
