#include "report_page_parts.hpp"

#include <sstream>

#include "markdown_html.hpp"

namespace puma::cli::page {

namespace fs = std::filesystem;

namespace {

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// The numeric value of the attribute `name` of an <svg ...> tag (quoted either way), or "".
std::string numeric_attribute(const std::string& tag, const std::string& name) {
  const std::size_t a = tag.find(" " + name + "=");
  const std::size_t q = a == std::string::npos ? a : a + name.size() + 2;
  if (q >= tag.size() || (tag[q] != '"' && tag[q] != '\'')) return "";
  const std::size_t end = tag.find(tag[q], q + 1);
  if (end == std::string::npos) return "";
  const std::string value = tag.substr(q + 1, end - q - 1);
  return !value.empty() && value.find_first_not_of("0123456789.") == std::string::npos ? value : "";
}

// An SVG file as inline markup: its XML declaration and DOCTYPE dropped, and a viewBox from
// its width and height when it has none (without one, CSS that narrows the figure clips it:
// the aspect map lost its legend so).
std::string inline_svg(const std::string& svg) {
  const std::size_t start = svg.find("<svg");
  if (start == std::string::npos) return "";
  const std::string s = svg.substr(start);
  const std::string tag = s.substr(0, s.find('>'));
  if (tag.find("viewBox") != std::string::npos) return s;
  const std::string w = numeric_attribute(tag, "width"), h = numeric_attribute(tag, "height");
  if (w.empty() || h.empty()) return s;
  return "<svg viewBox=\"0 0 " + w + " " + h + "\"" + s.substr(4);
}

}  // namespace

std::string fill(const std::string& name, const Slots& slots) {
  return page_template().fill(name, slots);
}

std::string figure_html(const fs::path& file, const std::string& caption, bool wide) {
  const std::string bytes = read_file(file);
  const std::string cls = wide ? "wide" : "";
  if (file.extension() == ".svg")
    return fill("figure_svg", {{"class", cls}, {"svg", inline_svg(bytes)}, {"caption", caption}});
  return fill("figure_png", {{"class", cls}, {"base64", base64(bytes)}, {"caption", caption}});
}

std::string table_html(const std::vector<std::string>& head,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string h, r;
  for (const std::string& c : head) h += "<th>" + html_escape(c) + "</th>";
  for (const auto& row : rows) {
    r += "<tr>";
    for (const std::string& c : row) r += "<td>" + c + "</td>";
    r += "</tr>\n";
  }
  if (!r.empty()) r.pop_back();
  return fill("table", {{"head", h}, {"rows", r}});
}

std::string badge(const std::string& css_class, const std::string& text) {
  return fill("badge", {{"class", css_class}, {"text", text}});
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string text(const std::string& s) { return html_escape(s); }

}  // namespace puma::cli::page
