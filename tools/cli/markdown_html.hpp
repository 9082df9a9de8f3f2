// The Markdown the analysis programs write, rendered as HTML for the self-contained report
// page by cmark-gfm (CommonMark with the GFM table extension). Raw HTML in the Markdown is
// shown as text, never passed through or dropped, and links with a dangerous scheme
// (javascript:, ...) lose their target: the programs' text cannot inject markup into the page.
#pragma once

#include <string>

namespace puma::cli {

// Escapes & < > " for HTML text and attribute values.
std::string html_escape(const std::string& text);

// Renders `markdown`; headings are shifted down by `heading_shift` levels (a program's
// "# Title" becomes <h3> inside a report section with heading_shift 2), at most <h6>, and
// get the id `id_prefix` + a slug of their text, unique in the page when the prefix is.
std::string markdown_to_html(const std::string& markdown, int heading_shift,
                             const std::string& id_prefix);

}  // namespace puma::cli
