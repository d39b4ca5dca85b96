#include "probes_csv_reader.hpp"

#include "input_error.hpp"
#include "text_table.hpp"

namespace overmps::compare {

std::map<std::string, TimeSeries> readProbesCsv(const std::filesystem::path& file) {
  auto lines = readLines(file);
  std::size_t i = 0;
  while (i < lines.size() && trim(lines[i]).empty()) ++i;
  if (i == lines.size()) throw InputError(file, "empty file, expected a header `time,...`");
  auto header = split(trim(lines[i]), ',');
  if (header.empty() || header[0] != "time")
    throw InputError(file, "first header field must be `time`", static_cast<long>(i + 1));
  for (std::size_t c = 1; c < header.size(); ++c)
    if (header[c].empty()) throw InputError(file, "empty probe name in header", static_cast<long>(i + 1));
  std::vector<TimeSeries> cols(header.size() - 1);
  for (++i; i < lines.size(); ++i) {
    std::string l = trim(lines[i]);
    if (l.empty()) continue;
    long ln = static_cast<long>(i + 1);
    auto f = split(l, ',');
    if (f.size() != header.size())
      throw InputError(file, "expected " + std::to_string(header.size()) + " fields, found " + std::to_string(f.size()),
                       ln);
    double t = parseNumber(f[0], file, ln);
    for (std::size_t c = 1; c < f.size(); ++c) cols[c - 1].push(t, parseNumber(f[c], file, ln));
  }
  std::map<std::string, TimeSeries> out;
  for (std::size_t c = 1; c < header.size(); ++c) {
    normalise(cols[c - 1]);
    out[header[c]] = std::move(cols[c - 1]);
  }
  return out;
}

}  // namespace overmps::compare
