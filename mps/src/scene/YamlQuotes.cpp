#include "scene/YamlQuotes.hpp"

#include <set>
#include <utility>
#include <vector>

namespace overmps {
namespace {

/// True when the quoted scalar opening at text[at] has its closing quote. In double quotes a
/// backslash escapes the next character; in single quotes '' stands for one quote.
bool closed(const std::string& text, std::size_t at) {
  const char q = text[at];
  for (std::size_t i = at + 1; i < text.size(); ++i) {
    if (q == '"' && text[i] == '\\')
      ++i;
    else if (text[i] == q) {
      if (q == '\'' && i + 1 < text.size() && text[i + 1] == '\'')
        ++i;
      else
        return true;
    }
  }
  return false;
}

}  // namespace

int unclosedQuoteLine(const std::string& text, const YAML::Node& root) {
  // Iterative walk (a deep tree must not exhaust the stack); a node reached again through an
  // alias is visited once.
  std::vector<YAML::Node> todo{root};
  std::set<std::pair<int, int>> seen;  // (position, type)
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (!n.IsDefined()) continue;
    const auto mark = n.Mark();
    if (!seen.emplace(mark.pos, int(n.Type())).second) continue;
    if (n.IsScalar()) {
      const auto at = std::size_t(mark.pos);
      if (mark.pos >= 0 && at < text.size() && (text[at] == '"' || text[at] == '\'') && !closed(text, at))
        return mark.line + 1;
    } else if (n.IsSequence()) {
      for (const auto& c : n) todo.push_back(c);
    } else if (n.IsMap()) {
      for (const auto& kv : n) {
        todo.push_back(kv.first);
        todo.push_back(kv.second);
      }
    }
  }
  return 0;
}

}  // namespace overmps
