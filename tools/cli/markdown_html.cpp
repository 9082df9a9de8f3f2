#include "markdown_html.hpp"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <memory>
#include <stdexcept>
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

struct ParserFree {
  void operator()(cmark_parser* p) const { cmark_parser_free(p); }
};
struct NodeFree {
  void operator()(cmark_node* n) const { cmark_node_free(n); }
};
using NodePtr = std::unique_ptr<cmark_node, NodeFree>;

// The text of a node and its descendants (a heading's words, for its id).
std::string plain_text(cmark_node* node) {
  std::string s;
  cmark_iter* it = cmark_iter_new(node);
  for (cmark_event_type ev; (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE;) {
    cmark_node* n = cmark_iter_get_node(it);
    const cmark_node_type t = cmark_node_get_type(n);
    if (ev == CMARK_EVENT_ENTER && (t == CMARK_NODE_TEXT || t == CMARK_NODE_CODE))
      s += cmark_node_get_literal(n);
  }
  cmark_iter_free(it);
  return s;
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

std::vector<cmark_node*> nodes_of_types(cmark_node* root,
                                        std::initializer_list<cmark_node_type> ts) {
  std::vector<cmark_node*> found;
  cmark_iter* it = cmark_iter_new(root);
  for (cmark_event_type ev; (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE;) {
    cmark_node* n = cmark_iter_get_node(it);
    if (ev == CMARK_EVENT_ENTER &&
        std::find(ts.begin(), ts.end(), cmark_node_get_type(n)) != ts.end())
      found.push_back(n);
  }
  cmark_iter_free(it);
  return found;
}

// Puts `replacement` where `old` is; `old` is kept alive in `removed` until the document is
// rendered (the inline literals of the tree may point into its memory).
void replace_node(cmark_node* old, cmark_node* replacement, std::vector<NodePtr>& removed) {
  cmark_node_insert_before(old, replacement);
  cmark_node_unlink(old);
  removed.emplace_back(old);
}

// Raw HTML becomes text: an inline tag a text span, an HTML block a paragraph of its text.
void raw_html_as_text(cmark_node* doc, std::vector<NodePtr>& removed) {
  for (cmark_node* n : nodes_of_types(doc, {CMARK_NODE_HTML_INLINE, CMARK_NODE_HTML_BLOCK})) {
    cmark_node* text = cmark_node_new(CMARK_NODE_TEXT);
    cmark_node_set_literal(text, cmark_node_get_literal(n));
    if (cmark_node_get_type(n) == CMARK_NODE_HTML_INLINE) {
      replace_node(n, text, removed);
    } else {
      cmark_node* paragraph = cmark_node_new(CMARK_NODE_PARAGRAPH);
      cmark_node_append_child(paragraph, text);
      replace_node(n, paragraph, removed);
    }
  }
}

// Each heading shifted by `shift` levels (at most 6) and given an id: a custom block that
// opens <hN id="..."> and holds the heading's inline content.
void shift_and_name_headings(cmark_node* doc, int shift, const std::string& id_prefix,
                             std::vector<NodePtr>& removed) {
  for (cmark_node* h : nodes_of_types(doc, {CMARK_NODE_HEADING})) {
    const int level = std::clamp(cmark_node_get_heading_level(h) + shift, 1, 6);
    const std::string tag = "h" + std::to_string(level);
    const std::string open =
        "<" + tag + " id=\"" + html_escape(id_prefix + slug(plain_text(h))) + "\">";
    cmark_node* block = cmark_node_new(CMARK_NODE_CUSTOM_BLOCK);
    cmark_node_set_on_enter(block, open.c_str());
    cmark_node_set_on_exit(block, ("</" + tag + ">").c_str());
    while (cmark_node* child = cmark_node_first_child(h)) {
      cmark_node_unlink(child);
      cmark_node_append_child(block, child);
    }
    replace_node(h, block, removed);
  }
}

}  // namespace

std::string markdown_to_html(const std::string& markdown, int heading_shift,
                             const std::string& id_prefix) {
  cmark_gfm_core_extensions_ensure_registered();
  cmark_syntax_extension* table = cmark_find_syntax_extension("table");
  if (table == nullptr) throw std::logic_error("cmark-gfm has no table extension");
  const std::unique_ptr<cmark_parser, ParserFree> parser(cmark_parser_new(CMARK_OPT_DEFAULT));
  cmark_parser_attach_syntax_extension(parser.get(), table);
  cmark_parser_feed(parser.get(), markdown.data(), markdown.size());
  const NodePtr doc(cmark_parser_finish(parser.get()));
  std::vector<NodePtr> removed;
  raw_html_as_text(doc.get(), removed);
  shift_and_name_headings(doc.get(), heading_shift, id_prefix, removed);
  // CMARK_OPT_DEFAULT is the safe mode: no raw HTML, no javascript:/vbscript:/data: links.
  char* html = cmark_render_html(doc.get(), CMARK_OPT_DEFAULT,
                                 cmark_parser_get_syntax_extensions(parser.get()));
  std::string out(html);
  std::free(html);
  return out;
}

}  // namespace puma::cli
