#include "foam_table_reader.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <regex>

#include "input_error.hpp"
#include "text_table.hpp"

namespace overmps::compare {

FoamTable readFoamTable(const std::filesystem::path& file) {
  auto lines = readLines(file);
  FoamTable t;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string l = trim(lines[i]);
    if (l.empty()) continue;
    if (l[0] == '#') {
      t.comments.push_back(l);
      continue;
    }
    for (char& c : l)
      if (c == '(' || c == ')') c = ' ';
    long ln = static_cast<long>(i + 1);
    std::vector<double> row;
    for (const auto& f : splitWs(l)) row.push_back(parseNumber(f, file, ln));
    if (!t.rows.empty() && row.size() != t.rows.front().size())
      throw InputError(
          file, "expected " + std::to_string(t.rows.front().size()) + " columns, found " + std::to_string(row.size()),
          ln);
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<std::pair<double, std::filesystem::path>> timeDirectories(const std::filesystem::path& dir) {
  std::vector<std::pair<double, std::filesystem::path>> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (!e.is_directory()) continue;
    std::string name = e.path().filename().string();
    char* end = nullptr;
    double v = std::strtod(name.c_str(), &end);
    if (name.empty() || end != name.c_str() + name.size()) continue;
    out.emplace_back(v, e.path());
  }
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.first < b.first; });
  return out;
}

FoamTable readMergedFoamTable(const std::filesystem::path& dir, const std::string& file_name,
                              std::vector<std::filesystem::path>* used) {
  std::vector<FoamTable> parts;
  for (const auto& [t0, d] : timeDirectories(dir)) {
    auto f = d / file_name;
    if (!std::filesystem::is_regular_file(f)) continue;
    parts.push_back(readFoamTable(f));
    if (used) used->push_back(f);
  }
  FoamTable out;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (out.comments.empty()) out.comments = parts[k].comments;
    // first time of the next non-empty directory: the limit of this one
    double limit = 1e300;
    for (std::size_t m = k + 1; m < parts.size(); ++m)
      if (!parts[m].rows.empty()) {
        limit = parts[m].rows.front().front();
        break;
      }
    for (auto& r : parts[k].rows) {
      if (r.front() >= limit) break;
      if (!out.rows.empty() && r.size() != out.rows.front().size()) continue;
      out.rows.push_back(std::move(r));
    }
  }
  return out;
}

std::vector<Vec3> probeLocations(const FoamTable& t) {
  std::regex re(R"(^#\s*Probe\s+(\d+)\s*\(\s*(\S+)\s+(\S+)\s+(\S+)\s*\))");
  std::map<int, Vec3> m;
  for (const auto& c : t.comments) {
    std::smatch s;
    if (std::regex_search(c, s, re))
      m[std::stoi(s[1])] = {std::atof(s[2].str().c_str()), std::atof(s[3].str().c_str()),
                            std::atof(s[4].str().c_str())};
  }
  std::vector<Vec3> out;
  for (auto& [k, v] : m) out.push_back(v);
  return out;
}

}  // namespace overmps::compare
