#include "report/sweep_page.hpp"

#include "report/html_text.hpp"

namespace micro3d::report {

std::string sweep_html(const SweepPage& page) {
  auto e = [](const std::string& text) { return html_escape(text); };
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      e(page.title) +
      "</title>\n<style>\n"
      "body { font-family: system-ui, \"DejaVu Sans\", sans-serif; margin: 2em; color: #1b1f24; }\n"
      "table { border-collapse: collapse; font-size: 0.9em; }\n"
      "th, td { border-bottom: 1px solid #d8dde3; padding: 0.35em 0.6em; text-align: left;\n"
      "  vertical-align: top; }\n"
      "th { background: #eef1f4; position: sticky; top: 0; }\n"
      "td.met { background: #dff3e4; font-weight: 600; }\n"
      "td.count { text-align: right; font-weight: 600; }\n"
      "td.levels { max-width: 28em; }\n"
      "img.effects { max-width: 100%; border: 1px solid #d8dde3; margin-top: 1em; }\n"
      "pre { white-space: pre-wrap; overflow-wrap: anywhere; background: #eef1f4;\n"
      "  padding: 0.6em 0.8em; max-width: 60em; }\n"
      "</style>\n</head>\n<body>\n<h1>" +
      e(page.title) + "</h1>\n<p>" + e(page.summary) + "</p>\n";
  h += "<table>\n<thead><tr><th>cell</th><th>levels other than the first</th><th>met</th>";
  for (const std::string& c : page.claims) h += "<th>" + e(c) + "</th>";
  h += "<th>cell's pages</th></tr></thead>\n<tbody>\n";
  for (const SweepPageRow& r : page.rows) {
    h += "<tr><td>" + std::to_string(r.cell) + "</td><td class=\"levels\">" + e(r.levels) +
         "</td><td class=\"count\">" + std::to_string(r.met) + "</td>";
    for (std::size_t k = 0; k < r.figures.size(); ++k) {
      const bool met = k < r.claim_met.size() && r.claim_met[k];
      h += std::string(met ? "<td class=\"met\" title=\"met\">" : "<td>") + e(r.figures[k]) +
           "</td>";
    }
    h += "<td>";
    if (!r.gallery.empty()) h += "<a href=\"" + e(r.gallery) + "\">gallery</a>";
    if (!r.gallery.empty() && !r.report.empty()) h += " · ";
    if (!r.report.empty()) h += "<a href=\"" + e(r.report) + "\">report</a>";
    h += "</td></tr>\n";
  }
  h += "</tbody>\n</table>\n";
  if (!page.effects_figure.empty())
    h += "<h2>Effects</h2>\n<img class=\"effects\" src=\"" + e(page.effects_figure) + "\" alt=\"" +
         e(page.effects_title) + "\">\n";
  if (!page.prediction.empty())
    h += "<h2>Predicted best</h2>\n<p>" + e(page.prediction) + "</p>\n<pre>" +
         e(page.prediction_command) + "</pre>\n";
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace micro3d::report
