#pragma once
// Text made safe for HTML, and the little markdown the reports' tables use
// (`code`, **strong**), so that the gallery embeds report.md's tables
// without a markdown library. Everything that reaches the page passes
// through one of these.
#include <string>
#include <string_view>
#include <vector>

namespace micro3d::report {

// & < > " ' escaped: safe in element content and in quoted attributes, in
// HTML and in XML (the figures' SVG titles).
std::string html_escape(std::string_view text);

// A table cell's markdown: `code` and **strong** spans become <code> and
// <strong>, everything else is escaped. An unclosed marker stays as text.
std::string markdown_inline_html(std::string_view text);

// JSON text made safe inside <script type="application/json">: every '<'
// becomes \u003c (still the same JSON), so no "</script>" can end the block.
std::string json_for_script(std::string_view json);

// The first markdown table after a line that starts with `heading` (the
// whole "## ..." line's start; "" for the first table of the text): its
// header cells and rows. Empty when there is none.
struct MarkdownTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
MarkdownTable markdown_table(std::string_view markdown, std::string_view heading);

}  // namespace micro3d::report
