#include "report_page_template.hpp"

#include <set>
#include <stdexcept>

#include "markdown_html.hpp"

namespace puma::cli {

namespace {

constexpr std::string_view kOpen = "<!-- fragment ";
constexpr std::string_view kEnd = "<!-- end ";
constexpr std::string_view kClose = " -->";

}  // namespace

PageTemplate::PageTemplate(std::string_view text) {
  std::string page;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t open = text.find(kOpen, pos);
    if (open == std::string_view::npos) break;
    const std::size_t name_end = text.find(kClose, open);
    if (name_end == std::string_view::npos)
      throw std::logic_error("page template: unterminated fragment marker");
    const std::string name(text.substr(open + kOpen.size(), name_end - open - kOpen.size()));
    const std::string end_marker = std::string(kEnd) + name + std::string(kClose);
    std::size_t body = name_end + kClose.size();
    if (body < text.size() && text[body] == '\n') ++body;
    const std::size_t end = text.find(end_marker, body);
    if (end == std::string_view::npos)
      throw std::logic_error("page template: fragment '" + name + "' has no end marker");
    if (!parts_.emplace(name, std::string(text.substr(body, end - body))).second)
      throw std::logic_error("page template: fragment '" + name + "' defined twice");
    page += text.substr(pos, open - pos);
    pos = end + end_marker.size();
    if (pos < text.size() && text[pos] == '\n') ++pos;
  }
  page += text.substr(pos);
  parts_.emplace("", page);
}

std::string PageTemplate::fill(const std::string& name, const Slots& slots) const {
  const auto part = parts_.find(name);
  if (part == parts_.end()) throw std::logic_error("page template: no fragment '" + name + "'");
  const std::string& t = part->second;
  std::string out;
  std::set<std::string> used;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t open = t.find("{{", pos);
    if (open == std::string::npos) break;
    const bool raw = t.compare(open, 3, "{{{") == 0;
    const std::size_t start = open + (raw ? 3 : 2);
    const std::size_t close = t.find(raw ? "}}}" : "}}", start);
    if (close == std::string::npos)
      throw std::logic_error("page template: unclosed slot in '" + name + "'");
    const std::string slot = t.substr(start, close - start);
    const auto value = slots.find(slot);
    if (value == slots.end())
      throw std::logic_error("page template: slot '" + slot + "' of '" + name + "' not filled");
    used.insert(slot);
    out += t.substr(pos, open - pos);
    out += raw ? value->second : html_escape(value->second);
    pos = close + (raw ? 3 : 2);
  }
  out += t.substr(pos);
  for (const auto& [slot, value] : slots)
    if (!used.count(slot))
      throw std::logic_error("page template: '" + name + "' has no slot '" + slot + "'");
  return out;
}

const PageTemplate& page_template() {
  static const PageTemplate t(embedded_page_template());
  return t;
}

}  // namespace puma::cli
