#include "html_report.hpp"

#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace overmps::compare {
namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string readFile(const std::filesystem::path& f, bool* ok) {
  std::ifstream in(f, std::ios::binary);
  *ok = bool(in);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Inline markup of one line: `code`, **bold**, ![alt](img), [text](link); the rest escaped.
std::string inlineHtml(const std::string& s, const std::filesystem::path& base) {
  std::string o;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') {
      o += '|';
      i += 2;
    } else if (s[i] == '`') {
      const auto e = s.find('`', i + 1);
      if (e == std::string::npos) {
        o += escape(s.substr(i));
        break;
      }
      o += "<code>" + escape(s.substr(i + 1, e - i - 1)) + "</code>";
      i = e + 1;
    } else if (s.compare(i, 2, "**") == 0) {
      const auto e = s.find("**", i + 2);
      if (e == std::string::npos) {
        o += escape(s.substr(i));
        break;
      }
      o += "<strong>" + inlineHtml(s.substr(i + 2, e - i - 2), base) + "</strong>";
      i = e + 2;
    } else if ((s[i] == '!' && i + 1 < s.size() && s[i + 1] == '[') || s[i] == '[') {
      const bool img = s[i] == '!';
      const auto close = s.find("](", i);
      const auto end = close == std::string::npos ? close : s.find(')', close);
      if (end == std::string::npos) {
        o += escape(s.substr(i, 1));
        ++i;
        continue;
      }
      const std::string text = s.substr(i + (img ? 2 : 1), close - i - (img ? 2 : 1));
      const std::string target = s.substr(close + 2, end - close - 2);
      if (img) {
        bool ok = false;
        const std::string bytes = readFile(base / target, &ok);
        if (ok && !bytes.empty())
          o += "<img alt=\"" + escape(text) + "\" src=\"data:image/png;base64," + base64(bytes) + "\">";
        else
          o += "<span class=\"missing\">[" + escape(text) + ": " + escape(target) + " was not drawn]</span>";
      } else {
        o += "<a href=\"" + escape(target) + "\">" + inlineHtml(text, base) + "</a>";
      }
      i = end + 1;
    } else {
      o += escape(std::string(1, s[i]));
      ++i;
    }
  }
  return o;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> c;
  std::string cur;
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cur += "\\|";
      ++i;
    } else if (row[i] == '|') {
      c.push_back(cur);
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  c.push_back(cur);
  // "| a | b |" splits into "", " a ", " b ", "": drop the outer empties, trim.
  if (!c.empty() && c.front().find_first_not_of(' ') == std::string::npos) c.erase(c.begin());
  if (!c.empty() && c.back().find_first_not_of(' ') == std::string::npos) c.pop_back();
  for (auto& x : c) {
    const auto a = x.find_first_not_of(' '), b = x.find_last_not_of(' ');
    x = a == std::string::npos ? "" : x.substr(a, b - a + 1);
  }
  return c;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    o += k[(v >> 18) & 63];
    o += k[(v >> 12) & 63];
    o += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    o += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return o;
}

std::string markdownToHtml(const std::string& md, const std::filesystem::path& base, const std::string& title) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
    << "</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:1400px;margin:1em auto;padding:0 1em;color:#222}\n"
       "table{border-collapse:collapse;margin:0.5em 0 1em}td,th{border:1px solid #bbb;padding:2px 6px;"
       "text-align:right}th{background:#eee}td:first-child,th:first-child{text-align:left}\n"
       "img{max-width:100%;display:block;margin:0.5em 0}code{background:#f4f4f4}.missing{color:#a00}\n"
       "</style>\n</head>\n<body>\n";
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string para;
  auto flush = [&] {
    if (!para.empty()) o << "<p>" << inlineHtml(para, base) << "</p>\n";
    para.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) {
      flush();
    } else if (l[0] == '#') {
      flush();
      const auto level = l.find_first_not_of('#');
      o << "<h" << level << ">" << inlineHtml(l.substr(l.find_first_not_of(' ', level)), base) << "</h" << level
        << ">\n";
    } else if (l.rfind("- ", 0) == 0) {
      flush();
      o << "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i)
        o << "<li>" << inlineHtml(lines[i].substr(2), base) << "</li>\n";
      --i;
      o << "</ul>\n";
    } else if (l[0] == '|') {
      flush();
      o << "<table>\n";
      bool head = i + 1 < lines.size() && lines[i + 1].rfind("|---", 0) == 0;
      for (; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) {
        if (lines[i].rfind("|---", 0) == 0) continue;
        const char* tag = head ? "th" : "td";
        o << "<tr>";
        for (const auto& c : cells(lines[i])) o << "<" << tag << ">" << inlineHtml(c, base) << "</" << tag << ">";
        o << "</tr>\n";
        head = false;
      }
      --i;
      o << "</table>\n";
    } else if (l.rfind("![", 0) == 0) {
      flush();
      o << inlineHtml(l, base) << "\n";
    } else {
      para += (para.empty() ? "" : " ") + l;
    }
  }
  flush();
  o << "</body>\n</html>\n";
  return o.str();
}

void writeHtmlReport(const std::filesystem::path& md_file, const std::filesystem::path& html_file) {
  bool ok = false;
  const std::string md = readFile(md_file, &ok);
  std::ofstream(html_file) << markdownToHtml(md, md_file.parent_path(), "overmps-compare report");
}

}  // namespace overmps::compare
