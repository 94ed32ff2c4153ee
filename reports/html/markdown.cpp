#include "reports/html/markdown.hpp"

#include <sstream>
#include <vector>

namespace bathbench::report {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Inline: `code` and **bold**, the rest escaped.
std::string inline_html(const std::string& text) {
  std::string out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && text.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else {
      out += escape_html(std::string(1, text[i]));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}

std::vector<std::string> cells(const std::string& row) {
  std::string r = trim(row);
  if (!r.empty() && r.front() == '|') r.erase(0, 1);
  if (!r.empty() && r.back() == '|') r.pop_back();
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] == '\\' && i + 1 < r.size() && r[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (r[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += r[i];
    }
  }
  out.push_back(trim(cell));
  return out;
}

bool is_separator(const std::string& row) {
  for (const auto& c : cells(row)) {
    if (c.empty()) return false;
    for (char ch : c) {
      if (ch != '-' && ch != ':' && ch != ' ') return false;
    }
  }
  return true;
}

// A cell that reads as a number is right-aligned, as tables of numbers should be.
// A cell that starts with a number standing alone ("3.04 [2.9–3.2]", "6 / 6", "12 %"), not a
// name that starts with a digit ("3Dcs-ICP").
bool numeric(const std::string& c) {
  if (c.empty()) return false;
  const char f = c.front();
  if (!((f >= '0' && f <= '9') ||
        ((f == '-' || f == '+') && c.size() > 1 && c[1] >= '0' && c[1] <= '9'))) {
    return false;
  }
  std::size_t k = (f == '-' || f == '+') ? 1 : 0;
  while (k < c.size() && ((c[k] >= '0' && c[k] <= '9') || c[k] == '.')) ++k;
  return k == c.size() || c[k] == ' ' || c[k] == '%';
}

}  // namespace

std::string escape_html(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string markdown_to_html(const std::string& markdown) {
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);

  std::ostringstream out;
  std::string paragraph;
  const auto flush = [&] {
    if (!paragraph.empty()) out << "<p>" << inline_html(paragraph) << "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string t = trim(lines[i]);
    if (t.empty()) {
      flush();
    } else if (t.front() == '#') {
      flush();
      std::size_t level = t.find_first_not_of('#');
      const std::string text = trim(t.substr(level == std::string::npos ? t.size() : level));
      level = std::min<std::size_t>(level == std::string::npos ? 1 : level, 4) + 2;  // h3..h6
      out << "<h" << level << ">" << inline_html(text) << "</h" << level << ">\n";
    } else if (t.front() == '|') {
      flush();
      out << "<table>\n";
      bool header = true;
      for (; i < lines.size() && !trim(lines[i]).empty() && trim(lines[i]).front() == '|'; ++i) {
        if (is_separator(lines[i])) continue;
        out << "<tr>";
        for (const auto& c : cells(lines[i])) {
          const char* tag = header ? "th" : "td";
          out << '<' << tag << (!header && numeric(c) ? " class=\"num\"" : "") << '>'
              << inline_html(c) << "</" << tag << '>';
        }
        out << "</tr>\n";
        header = false;
      }
      --i;
      out << "</table>\n";
    } else if (t.rfind("- ", 0) == 0 || t.rfind("* ", 0) == 0) {
      flush();
      out << "<ul>\n";
      for (; i < lines.size(); ++i) {
        const std::string li = trim(lines[i]);
        if (li.rfind("- ", 0) != 0 && li.rfind("* ", 0) != 0) break;
        out << "<li>" << inline_html(li.substr(2)) << "</li>\n";
      }
      --i;
      out << "</ul>\n";
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + t;
    }
  }
  flush();
  return out.str();
}

}  // namespace bathbench::report
