// The report page's Markdown -> HTML (tools/cli/markdown_html.hpp, cmark-gfm): the constructs
// the analysis programs write render as HTML, and no text of theirs becomes markup.
#include <gtest/gtest.h>

#include <string>

#include "markdown_html.hpp"

namespace {

using puma::cli::markdown_to_html;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(ReportMarkdown, PipeTableBecomesATableWithHeaderAndBodyCells) {
  const std::string html = markdown_to_html(
      "| step | result |\n|---|---:|\n| verify | **PASS** |\n| a \\| b | 2 |\n", 0, "");
  EXPECT_TRUE(contains(html, "<table>")) << html;
  EXPECT_TRUE(contains(html, "<th>step</th>")) << html;
  EXPECT_TRUE(contains(html, "<th align=\"right\">result</th>")) << html;
  EXPECT_TRUE(contains(html, "<td>verify</td>")) << html;
  EXPECT_TRUE(contains(html, "<td align=\"right\"><strong>PASS</strong></td>")) << html;
  EXPECT_TRUE(contains(html, "<td>a | b</td>")) << html;  // an escaped pipe stays in its cell
}

TEST(ReportMarkdown, AnEscapedPipeInCodeInATableCellStaysInTheCell) {
  // GFM splits the row at every unescaped pipe, code spans included: the programs escape it.
  const std::string html =
      markdown_to_html("| eq. | as printed |\n|---|---|\n| (1.80) | `e^{-\\|q\\|}` |\n", 0, "");
  EXPECT_TRUE(contains(html, "<td><code>e^{-|q|}</code></td>")) << html;
}

TEST(ReportMarkdown, FencedAndInlineCodeAreLiteral) {
  const std::string html = markdown_to_html(
      "Run `puma fk --json <q>` first.\n\n```\nq = [0, *1*, <b>2</b>]\n```\n", 0, "");
  EXPECT_TRUE(contains(html, "<code>puma fk --json &lt;q&gt;</code>")) << html;
  EXPECT_TRUE(contains(html, "<pre><code>q = [0, *1*, &lt;b&gt;2&lt;/b&gt;]\n</code></pre>"))
      << html;
}

TEST(ReportMarkdown, RawHtmlIsShownAsTextNeverAsMarkup) {
  const std::string html = markdown_to_html(
      "A <script>alert(1)</script> inline, a path thesis_claims/<run>/figures.\n\n"
      "<script>\nalert(2)\n</script>\n",
      0, "");
  EXPECT_FALSE(contains(html, "<script")) << html;
  EXPECT_TRUE(contains(html, "&lt;script&gt;alert(1)&lt;/script&gt;")) << html;
  EXPECT_TRUE(contains(html, "thesis_claims/&lt;run&gt;/figures")) << html;  // not dropped
  EXPECT_TRUE(contains(html, "alert(2)")) << html;
  EXPECT_FALSE(contains(html, "raw HTML omitted")) << html;
}

TEST(ReportMarkdown, LinksKeepSafeTargetsAndLoseScriptOnes) {
  const std::string html = markdown_to_html(
      "See [the errata](errata.md#chapter-3) and [the thesis](https://example.org/t.pdf), "
      "not [this](javascript:alert(1)).\n",
      0, "");
  EXPECT_TRUE(contains(html, "<a href=\"errata.md#chapter-3\">the errata</a>")) << html;
  EXPECT_TRUE(contains(html, "<a href=\"https://example.org/t.pdf\">the thesis</a>")) << html;
  EXPECT_FALSE(contains(html, "javascript:")) << html;
  EXPECT_TRUE(contains(html, ">this</a>")) << html;  // the text stays
}

TEST(ReportMarkdown, SpecialCharactersOfTextAreEscaped) {
  const std::string html = markdown_to_html("x < y & \"z\" > 0\n", 0, "");
  EXPECT_TRUE(contains(html, "<p>x &lt; y &amp; &quot;z&quot; &gt; 0</p>")) << html;
}

TEST(ReportMarkdown, HeadingsAreShiftedCappedAtSixAndNamed) {
  const std::string html =
      markdown_to_html("# Claims of Ch. 3\n\n#### Deep `x_c`\n\ntext\n", 2, "thesis_claims-");
  EXPECT_TRUE(contains(html, "<h3 id=\"thesis_claims-claims-of-ch-3\">")) << html;
  EXPECT_TRUE(contains(html, "Claims of Ch. 3")) << html;
  EXPECT_TRUE(contains(html, "</h3>")) << html;
  EXPECT_TRUE(contains(html, "<h6 id=\"thesis_claims-deep-x-c\">")) << html;
  EXPECT_TRUE(contains(html, "<code>x_c</code>")) << html;
  EXPECT_FALSE(contains(html, "<h1")) << html;
}

TEST(ReportMarkdown, ListsEmphasisAndParagraphs) {
  const std::string html =
      markdown_to_html("- one *a*\n- two **b**\n\n1. first\n2. second\n\nplain\n", 0, "");
  EXPECT_TRUE(
      contains(html, "<ul>\n<li>one <em>a</em></li>\n<li>two <strong>b</strong></li>\n</ul>"))
      << html;
  EXPECT_TRUE(contains(html, "<ol>\n<li>first</li>\n<li>second</li>\n</ol>")) << html;
  EXPECT_TRUE(contains(html, "<p>plain</p>")) << html;
}

}  // namespace
