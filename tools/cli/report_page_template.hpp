// The report page's template (reports/page_template.html, embedded at build time) and the
// slot filling it needs. The template holds the page and named fragments, the repeated
// pieces (a table row, a step section, a figure):
//   <!-- fragment NAME --> ... <!-- end NAME -->
// A slot is {{name}} (text, HTML-escaped when filled) or {{{name}}} (HTML, inserted as it
// is: markup the caller built from other fragments or from cmark-gfm).
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace puma::cli {

using Slots = std::map<std::string, std::string>;

// reports/page_template.html as embedded (generated report_page_template_text.cpp).
std::string_view embedded_page_template();

class PageTemplate {
 public:
  // Splits `text` into the page and its fragments; throws std::logic_error on an unclosed
  // or duplicated fragment.
  explicit PageTemplate(std::string_view text);

  // The page (fragment name "") or the fragment `name` with every slot filled from `slots`.
  // Throws std::logic_error when the template has a slot `slots` does not give or `slots`
  // gives one the template does not have (a typo on either side fails the first test run).
  std::string fill(const std::string& name, const Slots& slots) const;

 private:
  std::map<std::string, std::string> parts_;  // "" is the page
};

// The embedded template, parsed once.
const PageTemplate& page_template();

}  // namespace puma::cli
