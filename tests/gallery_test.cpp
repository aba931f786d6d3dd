// The gallery (DIR/gallery/index.html): the page writer in-process (every
// string escaped, the SVG's points where the figure's axes put them, the
// same page giving the same bytes), then both experiments on a copy of
// configs/ shrunk to seconds, with small videos: each writes its gallery as
// its last stage, `micro3d gallery` writes the same bytes again, and bad
// input is one line and exit 2. The experiments stay in
// MICRO3D_GALLERY_TEST_DIR, where the ctest tests gallery_browser_* then
// check each page in headless Chromium (tests/browser/gallery_check.py).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "report/figure.hpp"
#include "report/gallery_html.hpp"
#include "report/gallery_svg.hpp"
#include "report/html_text.hpp"
#include "tests/cli_runner.hpp"
#include "tests/experiment_checks.hpp"
#include "tests/tiny_configs.hpp"

namespace micro3d::test {
namespace {

namespace fs = std::filesystem;
using namespace micro3d::report;

const std::string kHostile = "<script>alert(\"x\")</script> & 'q'";

GalleryPage hostile_page() {
  GalleryPage page;
  page.title = "title " + kHostile;
  page.subtitle = kHostile;
  GalleryMember m;
  m.key = "m1";
  m.title = "member " + kHostile;
  m.side = kHostile;
  m.run = kHostile;
  m.damage_done = 0.5;
  m.survival = 0.25;
  m.chromosome = "0101";
  m.skirmishes.push_back(
      {kHostile, kHostile, kHostile, kHostile, kHostile, 0.1, 0.9, 10, kHostile});
  m.videos.push_back({"../videos/a.mp4", "caption " + kHostile, "../videos/" + kHostile + ".svg"});
  m.commands.push_back({kHostile, "rm " + kHostile});
  page.members.push_back(m);
  GalleryFigure f;
  f.id = "fig-1";
  f.caption = kHostile;
  f.figure.series.push_back({kHostile, {{0.2, 0.3}}, Series::kPoints, {}, {}});
  f.members = {"m1"};
  page.figures.push_back(f);
  page.overview.push_back({"../videos/" + kHostile + ".mp4", kHostile});
  page.tables.push_back({kHostile, {"a `b`", "**c**"}, {{kHostile, "`<x>`"}}});
  page.notes.push_back(kHostile);
  return page;
}

TEST(GalleryText, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(html_escape("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(markdown_inline_html("a `<b>` **c & d** `open"),
            "a <code>&lt;b&gt;</code> <strong>c &amp; d</strong> `open");
  EXPECT_EQ(json_for_script("{\"a\":\"</script>\"}"), "{\"a\":\"\\u003c/script>\"}");
}

TEST(GalleryText, ReadsTheTableAfterAHeading) {
  const std::string md =
      "# t\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n## Later\n\ntext\n\n| x | y \\| z |\n"
      "|:--|--:|\n| `3` | 4 |\n| 5 | 6 |\nafter\n";
  const MarkdownTable first = markdown_table(md, "");
  EXPECT_EQ(first.header, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(first.rows.size(), 1u);
  const MarkdownTable later = markdown_table(md, "## Later");
  EXPECT_EQ(later.header, (std::vector<std::string>{"x", "y | z"}));
  ASSERT_EQ(later.rows.size(), 2u);
  EXPECT_EQ(later.rows[0], (std::vector<std::string>{"`3`", "4"}));
  EXPECT_TRUE(markdown_table(md, "## Missing").header.empty());
}

TEST(GalleryPageWriter, EmbedsNoStringUnescaped) {
  std::string html = gallery_html(hostile_page());
  // The script's data: JSON with no '<' (so no "</script>"), reading back
  // the strings as they were.
  const std::string open = "<script type=\"application/json\" id=\"gallery-data\">";
  const std::size_t from = html.find(open) + open.size(), to = html.find("</script>", from);
  ASSERT_NE(to, std::string::npos);
  const std::string data = html.substr(from, to - from);
  EXPECT_EQ(data.find('<'), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(data);
  EXPECT_EQ(j["members"]["m1"]["videos"][0]["caption"], "caption " + kHostile);
  EXPECT_EQ(j["first"], "m1");
  html.erase(from, to - from);
  // The only <script> elements are the page's own two.
  std::size_t scripts = 0;
  for (std::size_t at = html.find("<script"); at != std::string::npos;
       at = html.find("<script", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 2u);
  EXPECT_EQ(html.find("alert(\"x\")"), std::string::npos);
  EXPECT_EQ(html.find("'q'"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;q&#39;"),
            std::string::npos);
  EXPECT_NE(html.find("<td><code>&lt;x&gt;</code></td>"), std::string::npos);
  // Self-contained: nothing fetched but the videos and replays, by relative path.
  for (const char* remote : {"http:", "https:", "//cdn", "@import", "fetch("})
    EXPECT_EQ(html.find(remote), std::string::npos) << remote;
  EXPECT_EQ(gallery_html(hostile_page()), gallery_html(hostile_page()));
}

TEST(GalleryPageWriter, RefusesAFigureOfAnUnknownMember) {
  GalleryPage page = hostile_page();
  page.figures[0].members.push_back("m9");
  EXPECT_THROW(gallery_html(page), std::invalid_argument);
  page = hostile_page();
  page.members.push_back(page.members.front());
  EXPECT_THROW(gallery_html(page), std::invalid_argument);
}

TEST(GallerySvg, PutsEachMemberWhereTheAxesDo) {
  const GalleryPage page = hostile_page();
  const std::string svg = gallery_svg(page.figures[0], {&page.members[0]}, page.side_colours);
  const PlotArea a = plot_area(kGallerySvgWidth, kGallerySvgHeight);
  const std::regex dot(R"re(<a class="member" href="#m1"[^>]*><title>[^<]+</title>.*?)re"
                       R"re(<circle class="dot" cx="([0-9.]+)" cy="([0-9.]+)")re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, dot)) << svg;
  EXPECT_NEAR(std::stod(m[1]), a.x_px(page.figures[0].figure, 0.5), 0.05);
  EXPECT_NEAR(std::stod(m[2]), a.y_px(page.figures[0].figure, 0.25), 0.05);
  // 0.5 is the frame's middle; 0.25 survival a quarter of the way up.
  EXPECT_NEAR(std::stod(m[1]), (a.left + a.right) / 2, 0.05);
  EXPECT_GT(std::stod(m[2]), (a.top + a.bottom) / 2);
}

// --- The experiments -----------------------------------------------------

// A copy of configs/ whose quick scales, of both experiments, run in seconds.
fs::path tiny_configs() {
  const fs::path configs = copy_configs("gallery-configs");
  const fs::path e = configs / "experiments";
  const std::string vz = "clump-vs-clump, vulture-cloud";
  write_file(e / "tiny-vultures.yaml", tiny_experiment_yaml("tiny-vultures", vz, 150));
  write_file(e / "tiny-mixed.yaml",
             tiny_experiment_yaml("tiny-mixed-reference", "mixed-clumps", 150));
  write_file(e / "tiny-coevolution.yaml", tiny_coevolution_yaml("tiny-coevolution", vz));
  write_file(e / "tiny-coevolution-mixed.yaml",
             tiny_coevolution_yaml("tiny-mixed", "mixed-clumps"));
  write_file(
      e / "paper.yaml",
      replace_scale(slurp(e / "paper.yaml"), "    quick:",
                    "    quick:\n      experiment: tiny-vultures.yaml\n      chain: baseline\n"
                    "      seeds: 2\n      random_chromosomes: 4\n      random_scenarios: 2\n"
                    "      plot_every: 1\n"));
  write_file(
      e / "coevolution-experiment.yaml",
      replace_scale(slurp(e / "coevolution-experiment.yaml"), "    quick:",
                    "    quick:\n      coevolution: tiny-coevolution.yaml\n      seeds: 1\n"
                    "      mixed: tiny-coevolution-mixed.yaml\n      vultures: tiny-vultures.yaml\n"
                    "      mixed_reference: tiny-mixed.yaml\n      random_scenarios: 2\n"
                    "      measures_every: 1\n      reel_every: 1\n"
                    "      reel_scenario: vulture-cloud\n"));
  return configs;
}

class Galleries : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    configs_ = tiny_configs();
    for (const char* kind : {"paper", "coevolution"}) {
      const fs::path dir = fs::path(MICRO3D_GALLERY_TEST_DIR) / kind;
      fs::remove_all(dir);
      dirs_.push_back(dir);
      results_.push_back(run(command(kind, dir)));
    }
  }
  // The directories stay: the browser tests (ctest gallery_browser_*) read them.
  static void TearDownTestSuite() { fs::remove_all(configs_); }
  static std::string command(const std::string& kind, const fs::path& dir) {
    return "experiment " + kind + " --scale quick --quiet --video-size 128x72 --config-dir " +
           configs_.string() + " --out " + dir.string();
  }
  void SetUp() override {
    for (const auto& r : results_) ASSERT_EQ(r.code, 0) << r.err;
  }
  static fs::path page(int k) { return dirs_[k] / "gallery" / "index.html"; }

  static fs::path configs_;
  static std::vector<fs::path> dirs_;
  static std::vector<CommandResult> results_;
};
fs::path Galleries::configs_;
std::vector<fs::path> Galleries::dirs_;
std::vector<CommandResult> Galleries::results_;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The relative video and replay paths the page names.
std::vector<std::string> referenced(const std::string& html) {
  std::vector<std::string> out;
  const std::regex attr(R"re((?:src|href)="(\.\./(?:videos|replays)/[^"]+)")re");
  const std::regex json(R"re("src":"(\.\./videos/[^"]+)")re");
  for (const std::regex* r : {&attr, &json})
    for (std::sregex_iterator it(html.begin(), html.end(), *r), end; it != end; ++it)
      out.push_back((*it)[1]);
  return out;
}

TEST_F(Galleries, EachExperimentWritesItsGalleryLast) {
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(fs::exists(page(k))) << page(k);
    const std::string html = slurp(page(k));
    // Every member a point of a figure, and every file it names present.
    const std::size_t points = count(html, "<a class=\"member\"");
    const std::size_t members = count(html, "<section class=\"member-details\"");
    EXPECT_GE(members, 2u) << page(k);
    EXPECT_EQ(points, members);
    const std::vector<std::string> files = referenced(html);
    EXPECT_GE(files.size(), members);
    for (const std::string& f : files) EXPECT_TRUE(fs::exists(page(k).parent_path() / f)) << f;
    EXPECT_NE(html.find("<table"), std::string::npos);
  }
  // Each skirmish names its opponent as the videos do: units, then who
  // played them (the baseline, or the other side's champion by generation).
  EXPECT_NE(slurp(page(0)).find("30 FZealots: baseline AI"), std::string::npos);
  // A member's side, as the videos name it: its units in the plural.
  EXPECT_NE(slurp(page(0)).find("3 FVultures (player)"), std::string::npos);
  EXPECT_NE(slurp(page(1)).find("30 FZealots: co-evolved, generation 0 (id "), std::string::npos);
  // The commands that re-run an experiment name its scale and chain, from
  // experiment.json.
  EXPECT_NE(slurp(page(0)).find("experiment paper --scale quick --chain baseline --out "),
            std::string::npos);
  EXPECT_NE(slurp(page(1)).find("experiment coevolution --scale quick --out "), std::string::npos);
  // The co-evolution's arms-race champions each have a clip of their own.
  EXPECT_FALSE(fs::is_empty(dirs_[1] / "videos" / "arms-race"));
}

// Each member's own video has its path figure beside it (micro3d-render
// paths, drawn by the experiment's video stage or, for the arms race, the
// gallery's): an SVG the page shows, present where the page says.
TEST_F(Galleries, EachMemberVideoHasItsPathFigureBesideIt) {
  for (int k = 0; k < 2; ++k) {
    const std::string html = slurp(page(k));
    const std::regex figure(R"re(<figure class="paths"><a href="([^"]+)"><img src="([^"]+)")re");
    std::size_t figures = 0;
    for (std::sregex_iterator it(html.begin(), html.end(), figure), end; it != end; ++it) {
      ++figures;
      const std::string src = (*it)[2];
      EXPECT_EQ((*it)[1], src);
      EXPECT_TRUE(src.starts_with("../videos/") && src.ends_with("-paths.svg")) << src;
      const fs::path file = page(k).parent_path() / src;
      ASSERT_TRUE(fs::is_regular_file(file)) << file;
      EXPECT_NE(slurp(file).find("<svg"), std::string::npos) << file;
    }
    // One per member video: "its video: ..." (paper) or "its arms-race
    // skirmish: ..." (co-evolution) in the members' video lists.
    const std::size_t own =
        count(html, "\">its video: ") + count(html, "\">its arms-race skirmish: ");
    EXPECT_GE(own, 2u) << page(k);
    EXPECT_EQ(figures, own) << page(k);
  }
}

TEST_F(Galleries, TheCommandWritesTheSameBytesAndTheStageIsThenDone) {
  for (int k = 0; k < 2; ++k) {
    const std::string before = slurp(page(k));
    const auto written = fs::last_write_time(page(k));
    // Running the experiment again does nothing: the gallery stage is done.
    const CommandResult again = run(command(k == 0 ? "paper" : "coevolution", dirs_[k]));
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(fs::last_write_time(page(k)), written);
    const CommandResult g = run("gallery --quiet --experiment " + dirs_[k].string());
    ASSERT_EQ(g.code, 0) << g.err;
    EXPECT_EQ(slurp(page(k)), before);
  }
}

TEST_F(Galleries, BadInputIsOneLine) {
  expect_bad_input("gallery --experiment " + temp_path("no-such-experiment"),
                   "no such experiment directory");
  expect_bad_input("gallery --experiment " + configs_.string(), "not an experiment directory");
  // A damaged index names its file.
  const fs::path copy = temp_path("gallery-damaged");
  fs::copy(dirs_[0], copy, fs::copy_options::recursive);
  write_file(copy / "replays" / "zealots" / "index.json", "{\"format\": 1");
  expect_bad_input("gallery --experiment " + copy.string(), "zealots/index.json");
  fs::remove_all(copy);
}

}  // namespace
}  // namespace micro3d::test
