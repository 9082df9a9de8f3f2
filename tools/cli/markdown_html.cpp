#include "markdown_html.hpp"

#include <sstream>
#include <vector>

namespace puma::cli {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

// Inline spans: `code` first (its content is literal), then links, **bold**, *italic*.
std::string inline_html(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  auto find_close = [&](const std::string& marker, std::size_t from) {
    return text.find(marker, from);
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '`') {
      const std::size_t e = find_close("`", i + 1);
      if (e != std::string::npos) {
        out += "<code>" + html_escape(text.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (c == '[') {
      const std::size_t close = find_close("](", i + 1);
      const std::size_t end = close == std::string::npos ? close : find_close(")", close + 2);
      if (close != std::string::npos && end != std::string::npos && text.find('\n', i) > end) {
        out += "<a href=\"" + html_escape(text.substr(close + 2, end - close - 2)) + "\">" +
               inline_html(text.substr(i + 1, close - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    if (c == '*' && i + 1 < text.size() && text[i + 1] == '*') {
      const std::size_t e = find_close("**", i + 2);
      if (e != std::string::npos && e > i + 2) {
        out += "<strong>" + inline_html(text.substr(i + 2, e - i - 2)) + "</strong>";
        i = e + 2;
        continue;
      }
    }
    if (c == '*' && i + 1 < text.size() && text[i + 1] != ' ') {
      const std::size_t e = find_close("*", i + 1);
      if (e != std::string::npos && e > i + 1 && text[e - 1] != ' ') {
        out += "<em>" + inline_html(text.substr(i + 1, e - i - 1)) + "</em>";
        i = e + 1;
        continue;
      }
    }
    out += html_escape(std::string(1, c));
    ++i;
  }
  return out;
}

std::vector<std::string> table_cells(const std::string& line) {
  std::string s = trim(line);
  if (starts_with(s, "|")) s = s.substr(1);
  if (!s.empty() && s.back() == '|') s.pop_back();
  std::vector<std::string> cells;
  std::string cell;
  bool in_code = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '`') in_code = !in_code;
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|') {
      cell += '|';
      ++i;
      continue;
    }
    if (s[i] == '|' && !in_code) {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += s[i];
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

bool is_separator_row(const std::string& line) {
  const std::string s = trim(line);
  if (!starts_with(s, "|") && s.find('|') == std::string::npos) return false;
  for (char c : s)
    if (c != '|' && c != '-' && c != ':' && c != ' ') return false;
  return s.find('-') != std::string::npos;
}

std::string slug(const std::string& text) {
  std::string s;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!s.empty() && s.back() != '-')
      s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s;
}

}  // namespace

std::string markdown_to_html(const std::string& markdown, int heading_shift,
                             const std::string& id_prefix) {
  std::vector<std::string> lines;
  {
    std::istringstream in(markdown);
    std::string l;
    while (std::getline(in, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines.push_back(l);
    }
  }
  std::string out, paragraph;
  auto flush_paragraph = [&] {
    if (!trim(paragraph).empty()) out += "<p>" + inline_html(trim(paragraph)) + "</p>\n";
    paragraph.clear();
  };
  std::size_t i = 0;
  while (i < lines.size()) {
    const std::string& line = lines[i];
    const std::string t = trim(line);
    if (t.empty()) {
      flush_paragraph();
      ++i;
      continue;
    }
    if (starts_with(t, "```")) {
      flush_paragraph();
      out += "<pre><code>";
      for (++i; i < lines.size() && !starts_with(trim(lines[i]), "```"); ++i)
        out += html_escape(lines[i]) + "\n";
      out += "</code></pre>\n";
      ++i;
      continue;
    }
    if (starts_with(t, "#")) {
      std::size_t level = t.find_first_not_of('#');
      // level <= 6 < npos: t[level] is a character of t.
      if (level <= 6 && t[level] == ' ') {
        flush_paragraph();
        const std::string text = trim(t.substr(level));
        const int h = std::min(6, static_cast<int>(level) + heading_shift);
        out += "<h" + std::to_string(h) + " id=\"" + html_escape(id_prefix + slug(text)) + "\">" +
               inline_html(text) + "</h" + std::to_string(h) + ">\n";
        ++i;
        continue;
      }
    }
    if (t.find('|') != std::string::npos && i + 1 < lines.size() &&
        is_separator_row(lines[i + 1])) {
      flush_paragraph();
      out += "<table>\n<thead><tr>";
      for (const std::string& c : table_cells(line)) out += "<th>" + inline_html(c) + "</th>";
      out += "</tr></thead>\n<tbody>\n";
      for (i += 2; i < lines.size() && trim(lines[i]).find('|') != std::string::npos; ++i) {
        out += "<tr>";
        for (const std::string& c : table_cells(lines[i])) out += "<td>" + inline_html(c) + "</td>";
        out += "</tr>\n";
      }
      out += "</tbody>\n</table>\n";
      continue;
    }
    const bool bullet = starts_with(t, "- ") || starts_with(t, "* ");
    const bool numbered = !bullet && !t.empty() && std::isdigit(static_cast<unsigned char>(t[0])) &&
                          t.find(". ") != std::string::npos &&
                          t.find_first_not_of("0123456789") == t.find(". ");
    if (bullet || numbered) {
      flush_paragraph();
      const char* tag = bullet ? "ul" : "ol";
      out += std::string("<") + tag + ">\n";
      while (i < lines.size()) {
        const std::string u = trim(lines[i]);
        const bool b = starts_with(u, "- ") || starts_with(u, "* ");
        const bool n = !b && !u.empty() && std::isdigit(static_cast<unsigned char>(u[0])) &&
                       u.find(". ") != std::string::npos &&
                       u.find_first_not_of("0123456789") == u.find(". ");
        if (!(bullet ? b : n)) break;
        std::string item = trim(u.substr(bullet ? 2 : u.find(". ") + 2));
        // Continuation lines (indented, not a new item) belong to the item.
        for (++i; i < lines.size() && !trim(lines[i]).empty() && starts_with(lines[i], "  ") &&
                  !starts_with(trim(lines[i]), "- ");
             ++i)
          item += " " + trim(lines[i]);
        out += "<li>" + inline_html(item) + "</li>\n";
      }
      out += std::string("</") + tag + ">\n";
      continue;
    }
    paragraph += line + "\n";
    ++i;
  }
  flush_paragraph();
  return out;
}

}  // namespace puma::cli
