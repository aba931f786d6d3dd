#include "report/gallery_html.hpp"

#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "report/gallery_assets.hpp"
#include "report/gallery_svg.hpp"
#include "report/html_text.hpp"

namespace micro3d::report {
namespace {

using Members = std::map<std::string, const GalleryMember*>;

std::string three(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

std::string e(const std::string& text) {
  return html_escape(text);
}

std::string side_class(int side) {
  return side == 0 ? "side-0" : "side-1";
}

Rgb ink(const Rgb& c) {
  return {c.r * 0.55, c.g * 0.55, c.b * 0.55};
}

Members index_members(const GalleryPage& page) {
  Members by_key;
  for (const GalleryMember& m : page.members)
    if (!by_key.emplace(m.key, &m).second)
      throw std::invalid_argument("gallery: two members have the key '" + m.key + "'");
  return by_key;
}

std::vector<const GalleryMember*> figure_members(const GalleryFigure& f, const Members& by_key) {
  std::vector<const GalleryMember*> out;
  for (const std::string& key : f.members) {
    const auto it = by_key.find(key);
    if (it == by_key.end())
      throw std::invalid_argument("gallery: figure '" + f.id + "' names no member '" + key + "'");
    out.push_back(it->second);
  }
  return out;
}

std::string head(const GalleryPage& page) {
  std::string out = "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + e(page.title) +
         "</title>\n<style>\n:root { --player: " + css_colour(page.side_colours[0]) +
         "; --opponent: " + css_colour(page.side_colours[1]) +
         "; --player-ink: " + css_colour(ink(page.side_colours[0])) +
         "; --opponent-ink: " + css_colour(ink(page.side_colours[1])) + "; }";
  out += kGalleryCss;
  return out + "</style>\n</head>\n";
}

std::string legend(const Figure& f) {
  std::string out = "<div class=\"legend\" aria-hidden=\"true\">";
  for (int i = 0; i < static_cast<int>(f.series.size()); ++i) {
    const Series& s = f.series[i];
    if (s.label.empty()) continue;
    out += "<span>" + series_swatch_svg(s, i, s.colour.value_or(palette_colour(i))) + e(s.label) +
           "</span>";
  }
  return out + "</div>";
}

std::string member_list(const std::vector<const GalleryMember*>& members) {
  std::string out = "<ol class=\"member-list\">";
  for (std::size_t k = 0; k < members.size(); ++k) {
    const GalleryMember& m = *members[k];
    out += "<li><a href=\"#" + e(m.key) + "\" data-member=\"" + e(m.key) + "\"><span class=\"num " +
           side_class(m.side_index) + "\">" + std::to_string(k + 1) + "</span><span>" + e(m.title) +
           " <span class=\"objectives\">(" + three(m.damage_done) + ", " + three(m.survival) +
           ")</span></span></a></li>";
  }
  return out + "</ol>";
}

std::string figure_html(const GalleryFigure& f, const Members& by_key, const Rgb colours[2]) {
  const std::vector<const GalleryMember*> members = figure_members(f, by_key);
  std::string out = "<figure class=\"front card\" id=\"" + e(f.id) + "\">\n";
  out += "<figcaption id=\"" + e(f.id) + "-caption\">" + e(f.caption) + "</figcaption>\n";
  out += legend(f.figure) + "\n" + gallery_svg(f, members, colours) + "\n";
  out += member_list(members) + "\n</figure>\n";
  return out;
}

// Four columns, so that the panel's width holds them: where (with the
// replay), against whom (and the replay's role when the member has several),
// the objectives, and both sides' behaviour.
std::string skirmish_table(const GalleryMember& m) {
  std::string out =
      "<table class=\"skirmishes\"><caption>Its skirmishes: its side's objectives and "
      "behaviour, and the opponent's behaviour</caption><thead><tr><th>scenario</th>"
      "<th>against</th><th class=\"n\">damage done<br>survival</th><th>behaviour</th></tr>"
      "</thead><tbody>";
  const int other = m.side_index == 0 ? 1 : 0;
  for (const GallerySkirmish& s : m.skirmishes) {
    out += "<tr><td>" + e(s.scenario) + "<br><a class=\"small\" href=\"" + e(s.replay) +
           "\">replay</a></td><td>" + e(s.opponent) +
           (s.role.empty() ? "" : "<br><span class=\"small\">" + e(s.role) + "</span>") +
           "</td><td class=\"n\">" + three(s.damage_done) + "<br>" + three(s.survival) +
           "</td><td><span class=\"b-" + std::to_string(m.side_index) + "\">" + e(s.behaviour) +
           "</span><br><span class=\"small\">opponent: </span><span class=\"b-" +
           std::to_string(other) + "\">" + e(s.opponent_behaviour) + "</span></td></tr>";
  }
  return out + "</tbody></table>";
}

// Each own video's path figure, under the player: where every unit went in
// the skirmish the video shows, all at once.
std::string path_figures(const GalleryMember& m) {
  std::string out;
  for (const GalleryVideo& v : m.videos) {
    if (v.figure.empty()) continue;
    out += "<figure class=\"paths\"><a href=\"" + e(v.figure) + "\"><img src=\"" + e(v.figure) +
           "\" loading=\"lazy\" alt=\"Every unit's path, top and side views: " + e(v.caption) +
           "\"></a><figcaption>Every unit's path in the skirmish of its video: top and side "
           "views, pale to deep with time, a cross where a unit died</figcaption></figure>\n";
  }
  return out;
}

std::string member_details(const GalleryMember& m) {
  std::string out = "<section class=\"member-details\" id=\"" + e(m.key) + "\" data-member=\"" +
                    e(m.key) + "\" aria-labelledby=\"" + e(m.key) + "-title\">\n";
  out += "<h3 id=\"" + e(m.key) + "-title\"><span class=\"pill " + side_class(m.side_index) +
         "\">" + e(m.side) + "</span>" + e(m.title) + "</h3>\n";
  out +=
      "<dl class=\"facts\"><dt>damage done</dt><dd>" + three(m.damage_done) +
      "</dd><dt>survival</dt><dd>" + three(m.survival) +
      " <span class=\"objectives\">(over its run's training scenarios)</span></dd><dt>id</dt><dd>" +
      std::to_string(m.id) + "</dd><dt>from</dt><dd><code>" + e(m.run) + "</code></dd></dl>\n";
  out += path_figures(m);
  out += skirmish_table(m) + "\n";
  if (!m.chromosome.empty())
    out += "<details><summary>Chromosome (" + std::to_string(m.chromosome.size()) +
           " bits)</summary><code class=\"chromosome\">" + e(m.chromosome) + "</code></details>\n";
  if (!m.commands.empty()) {
    out += "<details class=\"commands\"><summary>Commands</summary>";
    for (const GalleryCommand& c : m.commands)
      out += "<p>" + e(c.what) + "</p><pre><code>" + e(c.line) + "</code></pre>";
    out += "</details>\n";
  }
  if (!m.videos.empty()) {
    out += "<p class=\"videos-list\">Videos: ";
    for (std::size_t k = 0; k < m.videos.size(); ++k) {
      out += k ? "; " : "";
      out += "<a href=\"" + e(m.videos[k].src) + "\">" + e(m.videos[k].caption) + "</a>";
    }
    out += "</p>\n";
  }
  return out + "</section>\n";
}

std::string panel(const GalleryPage& page) {
  std::string out = "<aside class=\"panel card\" aria-label=\"The chosen member\">\n";
  out +=
      "<video id=\"player\" controls muted autoplay loop playsinline preload=\"auto\"></video>\n"
      "<p id=\"player-caption\" class=\"caption\" aria-live=\"polite\"></p>\n"
      "<div id=\"video-choices\" class=\"choices\"></div>\n";
  if (page.members.empty()) out += "<p>No member was recorded.</p>\n";
  for (const GalleryMember& m : page.members) out += member_details(m);
  return out + "</aside>\n";
}

std::string overview(const GalleryPage& page) {
  if (page.overview.empty()) return "";
  std::string out = "<h2 id=\"videos\">Comparisons and reel</h2>\n<div class=\"overview\">\n";
  for (const GalleryVideo& v : page.overview)
    out +=
        "<figure class=\"card\"><video controls muted loop playsinline preload=\"metadata\" "
        "src=\"" +
        e(v.src) + "\"></video><figcaption>" + e(v.caption) + "</figcaption></figure>\n";
  return out + "</div>\n";
}

std::string table_html(const GalleryTable& t) {
  std::string out =
      "<div class=\"table-wrap card\"><table><caption>" + e(t.caption) + "</caption><thead><tr>";
  for (const std::string& h : t.header)
    out += "<th scope=\"col\">" + markdown_inline_html(h) + "</th>";
  out += "</tr></thead><tbody>";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + markdown_inline_html(cell) + "</td>";
    out += "</tr>";
  }
  return out + "</tbody></table></div>\n";
}

// What the script needs: each member's videos, and whom to show first.
std::string data_block(const GalleryPage& page) {
  nlohmann::json members = nlohmann::json::object();
  for (const GalleryMember& m : page.members) {
    nlohmann::json videos = nlohmann::json::array();
    for (const GalleryVideo& v : m.videos)
      videos.push_back({{"src", v.src}, {"caption", v.caption}});
    members[m.key] = {{"videos", videos}};
  }
  const nlohmann::json j = {{"members", members},
                            {"first", page.members.empty() ? "" : page.members.front().key}};
  return "<script type=\"application/json\" id=\"gallery-data\">" + json_for_script(j.dump()) +
         "</script>\n";
}

}  // namespace

std::string gallery_html(const GalleryPage& page) {
  const Members by_key = index_members(page);
  std::string out = head(page);
  out += "<body>\n<header class=\"top\">\n<h1>" + e(page.title) + "</h1>\n";
  if (!page.subtitle.empty()) out += "<p>" + e(page.subtitle) + "</p>\n";
  out +=
      "<div class=\"legend-sides\"><span class=\"side-0\">player side</span><span "
      "class=\"side-1\">opponent side</span><span>(the videos' colours)</span></div>\n";
  out += "</header>\n<main>\n";
  for (const std::string& note : page.notes) out += "<p class=\"notes\">" + e(note) + "</p>\n";
  out += "<h2 id=\"fronts\">Fronts and their recorded members</h2>\n";
  out +=
      "<p class=\"caption\">Each numbered point is a recorded front member: click it, or Tab to "
      "it and press Enter, to play its video and read its details.</p>\n";
  out += "<div class=\"explorer\">\n<div class=\"figures\">\n";
  for (const GalleryFigure& f : page.figures) out += figure_html(f, by_key, page.side_colours);
  out += "</div>\n" + panel(page) + "</div>\n";
  out += overview(page);
  if (!page.tables.empty()) {
    out += "<h2 id=\"report\">From the report</h2>\n";
    for (const GalleryTable& t : page.tables) out += table_html(t);
  }
  out +=
      "<footer>Written by <code>micro3d gallery</code>: one file that needs no server and no "
      "network; the videos are read from <code>../videos/</code> and the replays from "
      "<code>../replays/</code>.</footer>\n</main>\n";
  out += data_block(page);
  out += "<script>" + std::string(kGalleryScript) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace micro3d::report
