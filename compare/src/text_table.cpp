#include "text_table.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "input_error.hpp"

namespace overmps::compare {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, sep)) out.push_back(trim(cur));
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> splitWs(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

double parseNumber(const std::string& field, const std::filesystem::path& file, long line) {
  std::string f = trim(field);
  if (f.empty()) throw InputError(file, "empty field where a number was expected", line);
  char* end = nullptr;
  double d = std::strtod(f.c_str(), &end);
  if (end != f.c_str() + f.size()) throw InputError(file, "'" + f + "' is not a number", line);
  return d;
}

std::vector<std::string> readLines(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot open file");
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

}  // namespace overmps::compare
