// The report page's Markdown -> HTML (tools/cli/markdown_html.hpp, cmark-gfm): the constructs
// the analysis programs write render as HTML, and no text of theirs becomes markup.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "markdown_html.hpp"

namespace {

using puma::cli::markdown_to_html;

// One claim about the conversion: the HTML of `markdown` (headings shifted by
// `heading_shift`, ids prefixed by `id_prefix`) holds every piece of `present` and none of
// `absent`.
struct HtmlCase {
  std::string claim;
  std::string markdown;
  int heading_shift = 0;
  std::string id_prefix{};
  std::vector<std::string> present{};
  std::vector<std::string> absent{};
};

const std::vector<HtmlCase> kCases = {
    {.claim = "PipeTableBecomesATableWithHeaderAndBodyCells",
     .markdown = "| step | result |\n|---|---:|\n| verify | **PASS** |\n| a \\| b | 2 |\n",
     .present = {"<table>", "<th>step</th>", "<th align=\"right\">result</th>", "<td>verify</td>",
                 "<td align=\"right\"><strong>PASS</strong></td>",
                 "<td>a | b</td>"}},  // an escaped pipe stays in its cell
    // GFM splits the row at every unescaped pipe, code spans included: the programs escape it.
    {.claim = "AnEscapedPipeInCodeInATableCellStaysInTheCell",
     .markdown = "| eq. | as printed |\n|---|---|\n| (1.80) | `e^{-\\|q\\|}` |\n",
     .present = {"<td><code>e^{-|q|}</code></td>"}},
    {.claim = "FencedAndInlineCodeAreLiteral",
     .markdown = "Run `puma fk --json <q>` first.\n\n```\nq = [0, *1*, <b>2</b>]\n```\n",
     .present = {"<code>puma fk --json &lt;q&gt;</code>",
                 "<pre><code>q = [0, *1*, &lt;b&gt;2&lt;/b&gt;]\n</code></pre>"}},
    {.claim = "RawHtmlIsShownAsTextNeverAsMarkup",
     .markdown = "A <script>alert(1)</script> inline, a path thesis_claims/<run>/figures.\n\n"
                 "<script>\nalert(2)\n</script>\n",
     .present = {"&lt;script&gt;alert(1)&lt;/script&gt;",
                 "thesis_claims/&lt;run&gt;/figures",  // not dropped
                 "alert(2)"},
     .absent = {"<script", "raw HTML omitted"}},
    {.claim = "LinksKeepSafeTargetsAndLoseScriptOnes",
     .markdown =
         "See [the errata](errata.md#chapter-3) and [the thesis](https://example.org/t.pdf), "
         "not [this](javascript:alert(1)).\n",
     .present = {"<a href=\"errata.md#chapter-3\">the errata</a>",
                 "<a href=\"https://example.org/t.pdf\">the thesis</a>",
                 ">this</a>"},  // the text stays
     .absent = {"javascript:"}},
    {.claim = "SpecialCharactersOfTextAreEscaped",
     .markdown = "x < y & \"z\" > 0\n",
     .present = {"<p>x &lt; y &amp; &quot;z&quot; &gt; 0</p>"}},
    {.claim = "HeadingsAreShiftedCappedAtSixAndNamed",
     .markdown = "# Claims of Ch. 3\n\n#### Deep `x_c`\n\ntext\n",
     .heading_shift = 2,
     .id_prefix = "thesis_claims-",
     .present = {"<h3 id=\"thesis_claims-claims-of-ch-3\">", "Claims of Ch. 3", "</h3>",
                 "<h6 id=\"thesis_claims-deep-x-c\">", "<code>x_c</code>"},
     .absent = {"<h1"}},
    {.claim = "ListsEmphasisAndParagraphs",
     .markdown = "- one *a*\n- two **b**\n\n1. first\n2. second\n\nplain\n",
     .present = {"<ul>\n<li>one <em>a</em></li>\n<li>two <strong>b</strong></li>\n</ul>",
                 "<ol>\n<li>first</li>\n<li>second</li>\n</ol>", "<p>plain</p>"}},
};

class ReportMarkdown : public ::testing::TestWithParam<HtmlCase> {};

TEST_P(ReportMarkdown, RendersAsClaimed) {
  const HtmlCase& c = GetParam();
  const std::string html = markdown_to_html(c.markdown, c.heading_shift, c.id_prefix);
  for (const std::string& piece : c.present)
    EXPECT_NE(html.find(piece), std::string::npos) << "missing '" << piece << "' in\n" << html;
  for (const std::string& piece : c.absent)
    EXPECT_EQ(html.find(piece), std::string::npos) << "unwanted '" << piece << "' in\n" << html;
}

INSTANTIATE_TEST_SUITE_P(Cases, ReportMarkdown, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<HtmlCase>& info) {
                           return info.param.claim;
                         });

}  // namespace
