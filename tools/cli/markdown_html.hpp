// The Markdown the analysis programs write (headings, paragraphs, pipe tables, bullet and
// numbered lists, fenced code, `code`, **bold**, *italic*, [links](url)) rendered as HTML
// for the self-contained report page. Not a general Markdown implementation: what it does
// not recognise is escaped and shown as text, never dropped.
#pragma once

#include <string>

namespace puma::cli {

// Escapes & < > " for HTML text and attribute values.
std::string html_escape(const std::string& text);

// Renders `markdown`; headings are shifted down by `heading_shift` levels (a program's
// "# Title" becomes <h3> inside a report section with heading_shift 2), at most <h6>.
// `id_prefix` makes the heading ids unique in the page.
std::string markdown_to_html(const std::string& markdown, int heading_shift,
                             const std::string& id_prefix);

}  // namespace puma::cli
