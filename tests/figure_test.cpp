// The report library (figures, run files) and `micro3d plot`, in-process.
#include <cairo.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/plot_command.hpp"
#include "base/input_error.hpp"
#include "report/experiment_figures.hpp"
#include "report/figure.hpp"
#include "report/front_files.hpp"
#include "report/objective_stats.hpp"
#include "tests/test_files.hpp"

namespace micro3d::report {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("figure_test-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_text(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Enough of XML for cairo's output: every start tag closed by its own end tag
// (or self-closed), one root element, nothing after it.
bool balanced_xml(const std::string& xml, std::string& why) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      const std::size_t end = xml.find("-->", i);
      if (end == std::string::npos) return why = "unterminated comment", false;
      i = end + 3;
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return why = "unterminated tag at " + std::to_string(i), false;
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return why = "empty tag", false;
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name)
        return why = "</" + name + "> closes " + (open.empty() ? "nothing" : open.back()), false;
      open.pop_back();
      continue;
    }
    if (open.empty() && ++roots > 1) return why = "more than one root element", false;
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find_first_of(" \t\r\n")));
  }
  if (!open.empty()) return why = "<" + open.back() + "> never closed", false;
  if (roots != 1) return why = "no root element", false;
  return true;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

struct Pixel {
  int r, g, b;
};

// A PNG read back with cairo, as the test sees it: opaque RGB by pixel.
class Png {
 public:
  explicit Png(const std::string& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(surface_); }
  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }
  Pixel at(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    std::uint32_t p;
    std::memcpy(&p, data + y * stride + 4 * x, 4);
    return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255),
            static_cast<int>(p & 255)};
  }

 private:
  cairo_surface_t* surface_;
};

bool reddish(const Pixel& p) {
  return p.r - p.g > 40 && p.r - p.b > 40;
}
bool white(const Pixel& p) {
  return p.r == 255 && p.g == 255 && p.b == 255;
}

Series red_points(std::vector<std::pair<double, double>> points,
                  Series::Style style = Series::kPoints) {
  Series s;
  s.label = "red";
  s.points = std::move(points);
  s.style = style;
  s.colour = {1, 0, 0};
  return s;
}

// --- figures -------------------------------------------------------------

// write_figure in the format the path's extension names.
void write_to(const Figure& f, const std::string& path, int width = 800, int height = 600) {
  write_figure(f, path, figure_format_of(path).value(), width, height);
}

TEST(FigureTest, SvgIsWellFormedWithSizeAndTitle) {
  TempDir dir;
  Figure f;
  f.title = "Fvultures evolving";
  Series s = red_points({{0.1, 0.9}, {0.5, 0.5}, {0.9, 0.1}}, Series::kPointsAndLine);
  s.label = "gen 0";
  f.series = {s};
  write_to(f, dir / "f.svg", 640, 480);
  const std::string svg = test::slurp(dir / "f.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  const std::size_t root = svg.find("<svg");
  ASSERT_NE(root, std::string::npos);
  const std::string root_tag = svg.substr(root, svg.find('>', root) - root);
  EXPECT_NE(root_tag.find("width=\"640px\""), std::string::npos) << root_tag;
  EXPECT_NE(root_tag.find("height=\"480px\""), std::string::npos) << root_tag;
  std::string why;
  EXPECT_TRUE(balanced_xml(svg, why)) << why;
  EXPECT_NE(svg.find("<title>Fvultures evolving</title>"), std::string::npos);
  // Text is drawn as glyphs: at least one use per visible character of the
  // title (and more for labels, ticks, legend).
  EXPECT_GT(count_of(svg, "xlink:href=\"#glyph"), std::string("Fvulturesevolving").size());
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"f.svg"});
}

TEST(FigureTest, SvgTitleIsEscaped) {
  TempDir dir;
  Figure f;
  f.title = "a < b & \"c\"";
  write_to(f, dir / "f.svg");
  const std::string svg = test::slurp(dir / "f.svg");
  std::string why;
  EXPECT_TRUE(balanced_xml(svg, why)) << why;
  EXPECT_NE(svg.find("<title>a &lt; b &amp; &quot;c&quot;</title>"), std::string::npos);
}

TEST(FigureTest, PngHasTheRequestedSize) {
  TempDir dir;
  Figure f;
  f.title = "size";
  write_to(f, dir / "f.png", 640, 480);
  const Png png(dir / "f.png");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 480);
  write_to(f, dir / "default.PNG");
  const Png big(dir / "default.PNG");
  ASSERT_TRUE(big.ok());
  EXPECT_EQ(big.width(), 800);
  EXPECT_EQ(big.height(), 600);
}

TEST(FigureTest, MarkerIsDrawnWhereTheDataMaps) {
  TempDir dir;
  Figure empty;
  write_to(empty, dir / "empty.png");
  Figure f;
  f.series = {red_points({{0.5, 0.5}})};
  write_to(f, dir / "f.png");
  const PlotArea a = plot_area(800, 600);
  const int x = static_cast<int>(a.x_px(f, 0.5)), y = static_cast<int>(a.y_px(f, 0.5));
  EXPECT_TRUE(white(Png(dir / "empty.png").at(x, y)));
  const Pixel p = Png(dir / "f.png").at(x, y);
  EXPECT_EQ(p.r, 255);
  EXPECT_LT(p.g, 10);
  EXPECT_LT(p.b, 10);
}

TEST(FigureTest, UnsetColourComesFromThePalette) {
  TempDir dir;
  Figure f;
  Series s;
  s.label = "first";
  s.points = {{0.3, 0.7}};
  f.series = {s};
  write_to(f, dir / "f.png", 1000, 700);
  const PlotArea a = plot_area(1000, 700);
  const Pixel p =
      Png(dir / "f.png").at(static_cast<int>(a.x_px(f, 0.3)), static_cast<int>(a.y_px(f, 0.7)));
  const Rgb want = palette_colour(0);
  EXPECT_NEAR(p.r, want.r * 255, 2);
  EXPECT_NEAR(p.g, want.g * 255, 2);
  EXPECT_NEAR(p.b, want.b * 255, 2);
}

TEST(FigureTest, NothingIsDrawnOutsideThePlotArea) {
  TempDir dir;
  Figure f;
  // Just beyond each edge, where a marker would land in the margins; far
  // beyond; and a line running out of the frame.
  f.series = {red_points({{1.04, 0.5},
                          {-0.04, 0.5},
                          {0.5, 1.06},
                          {0.5, -0.05},
                          {1.5, 1.5},
                          {-1, -1},
                          {0.02, 0.02}}),
              red_points({{0.2, 0.2}, {1.3, 0.6}, {0.3, -0.4}}, Series::kLine)};
  write_to(f, dir / "f.png");
  const Png png(dir / "f.png");
  const PlotArea a = plot_area(800, 600);
  int inside = 0;
  for (int y = 0; y < png.height(); ++y)
    for (int x = 0; x < png.width(); ++x) {
      const bool in_frame = x >= a.left && x < a.right && y >= a.top && y < a.bottom;
      if (!reddish(png.at(x, y))) continue;
      if (in_frame)
        ++inside;
      else
        ADD_FAILURE() << "red at (" << x << ", " << y << ") outside the frame";
    }
  EXPECT_GT(inside, 0);  // the in-range point, the line and the legend
  // The out-of-range markers are not drawn inside the frame's inset either.
  EXPECT_FALSE(
      reddish(png.at(static_cast<int>(a.x_px(f, 1.04)) - 1, static_cast<int>(a.y_px(f, 0.5)))));
}

TEST(FigureTest, FormatComesFromTheExtensionInAnyCase) {
  EXPECT_EQ(figure_format_of("a/f.svg"), FigureFormat::kSvg);
  EXPECT_EQ(figure_format_of("a/f.SVG"), FigureFormat::kSvg);
  EXPECT_EQ(figure_format_of("f.Png"), FigureFormat::kPng);
  EXPECT_EQ(figure_format_of("f.pdf"), std::nullopt);
  EXPECT_EQ(figure_format_of("f"), std::nullopt);
  EXPECT_EQ(figure_format_of("f.svg.txt"), std::nullopt);
}

TEST(FigureTest, BadFiguresThrow) {
  TempDir dir;
  Figure f;
  EXPECT_THROW(write_to(f, dir / "f.png", 10, 600), std::invalid_argument);
  f.x_max = f.x_min;
  EXPECT_THROW(write_to(f, dir / "f.png"), std::invalid_argument);
  Figure g;
  Series s = red_points({{0.5, 0.5}}, Series::kErrorBars);
  g.series = {s};
  EXPECT_THROW(write_to(g, dir / "g.png"), std::invalid_argument);
  g.series[0].errors = {{0.1, 0.05}};
  EXPECT_NO_THROW(write_to(g, dir / "g.png"));
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(FigureTest, FailedWriteLeavesNoTemporary) {
  TempDir dir;
  const Figure f;
  // No such directory: nothing can be created at all.
  const std::string missing = dir / "missing/f.svg";
  EXPECT_THROW(write_to(f, missing), std::runtime_error);
  EXPECT_NE(what_of([&] { write_to(f, missing); }).find(missing), std::string::npos);
  // The temporary is written and the rename fails: a directory is in the way.
  fs::create_directories(dir / "busy.png/inside");
  const std::string busy = dir / "busy.png";
  EXPECT_NE(what_of([&] { write_to(f, busy); }).find(busy), std::string::npos);
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"busy.png"});
  // An unwritable directory (root writes anywhere, so only as another user).
  if (::geteuid() != 0) {
    fs::create_directories(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(write_to(f, dir / "ro/f.png"), std::runtime_error);
    fs::permissions(dir / "ro", fs::perms::owner_all);
    EXPECT_TRUE(names_in(dir.path() / "ro").empty());
  }
}

TEST(FigureTest, WriteReplacesAnExistingFile) {
  TempDir dir;
  write_text(dir / "f.svg", "old");
  Figure f;
  f.title = "new";
  write_to(f, dir / "f.svg");
  EXPECT_NE(test::slurp(dir / "f.svg").find("<title>new</title>"), std::string::npos);
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"f.svg"});
}

TEST(FigureTest, PlotAreaScalesWithTheImage) {
  const PlotArea a = plot_area(800, 600), b = plot_area(1600, 1200);
  EXPECT_LT(a.left, a.right);
  EXPECT_LT(a.top, a.bottom);
  EXPECT_NEAR(b.left, 2 * a.left, 1);
  EXPECT_NEAR(b.bottom, 2 * a.bottom, 1);
  Figure f;
  EXPECT_DOUBLE_EQ(a.x_px(f, 0), a.left + a.inset);
  EXPECT_DOUBLE_EQ(a.x_px(f, 1), a.right - a.inset);
  EXPECT_DOUBLE_EQ(a.y_px(f, 0), a.bottom - a.inset);
  EXPECT_DOUBLE_EQ(a.y_px(f, 1), a.top + a.inset);
}

// --- run files -----------------------------------------------------------

using Points = std::vector<Point>;

TEST(FrontFilesTest, NondominatedRemovesDominatedPoints) {
  EXPECT_EQ(nondominated({{0.1, 0.9}, {0.5, 0.5}, {0.4, 0.4}, {0.9, 0.1}, {0.3, 0.3}}),
            (Points{{0.1, 0.9}, {0.5, 0.5}, {0.9, 0.1}}));
  EXPECT_EQ(nondominated({}), Points{});
  EXPECT_EQ(nondominated({{0.2, 0.2}}), (Points{{0.2, 0.2}}));
}

TEST(FrontFilesTest, NondominatedKeepsDuplicatesOnce) {
  EXPECT_EQ(nondominated({{0.5, 0.5}, {0.2, 0.2}, {0.5, 0.5}, {0.5, 0.5}}), (Points{{0.5, 0.5}}));
  EXPECT_EQ(nondominated({{0.1, 0.9}, {0.9, 0.1}, {0.1, 0.9}}), (Points{{0.1, 0.9}, {0.9, 0.1}}));
}

TEST(FrontFilesTest, NondominatedTies) {
  // Equal in one objective and worse in the other is dominated.
  EXPECT_EQ(nondominated({{0.5, 0.3}, {0.5, 0.5}}), (Points{{0.5, 0.5}}));
  EXPECT_EQ(nondominated({{0.2, 0.8}, {0.6, 0.8}}), (Points{{0.6, 0.8}}));
  EXPECT_EQ(nondominated({{0, 1}, {1, 0}, {0, 0}, {1, 0}}), (Points{{0, 1}, {1, 0}}));
  EXPECT_EQ(nondominated({{NAN, 1}, {0.5, 0.5}}), (Points{{0.5, 0.5}}));
}

constexpr const char* kHeader = "id,rank,crowding,damage_done,survival,chromosome\n";

// A run directory as micro3d evolve writes it: generation g's front holds
// (0.1 + g/100, 0.9 - g/100) and (0.5, 0.5 + g/100), the other ranks noise.
void write_run(const std::string& dir, int last) {
  for (int g = 0; g <= last; ++g) {
    std::ostringstream csv;
    csv.precision(17);
    csv << kHeader;
    csv << "1,1,inf,0.3,0.3,0101\n";
    csv << "2,0,inf," << 0.5 << "," << 0.5 + g / 100.0 << ",1100\n";
    csv << "3,2,0.25,0.05,0.05,0011\n";
    csv << "4,0,inf," << 0.1 + g / 100.0 << "," << 0.9 - g / 100.0 << ",1111\n";
    char name[32];
    std::snprintf(name, sizeof name, "population/gen-%03d.csv", g);
    write_text(dir + "/" + name, csv.str());
  }
}

TEST(FrontFilesTest, FrontOfGenerationIsRankZeroSortedByDamage) {
  TempDir dir;
  const std::string run = dir / "run";
  write_text(run + "/population/gen-000.csv",
             std::string(kHeader) +
                 "5,0,inf,0.7,0.2,01\n"
                 "6,1,0.5,0.6,0.1,10\n"
                 "7,0,1.5,0.1,0.8,11\r\n"  // written on Windows, say
                 "8,0,0,0.4,0.6,00\n"
                 "9,0,0,0.4,0.6,00\n"
                 "10,3,inf,0.9,0.9,00\n"
                 "\n");
  EXPECT_EQ(front_of_generation(run, 0), (Points{{0.1, 0.8}, {0.4, 0.6}, {0.4, 0.6}, {0.7, 0.2}}));
}

TEST(FrontFilesTest, LastGenerationIsTheHighestFilePresent) {
  TempDir dir;
  const std::string run = dir / "run";
  write_run(run, 2);
  write_text(run + "/population/gen-1000.csv", kHeader);
  write_text(run + "/population/notes.txt", "not a generation");
  write_text(run + "/population/gen-abc.csv", "nor this");
  write_text(run + "/population/gen-007.csv.tmp.1", "nor a temporary");
  EXPECT_EQ(last_generation(run), 1000);
  EXPECT_EQ(generations(run), (std::vector<int>{0, 1, 2, 1000}));
  EXPECT_TRUE(front_of_generation(run, 1000).empty());
  EXPECT_EQ(front_of_generation(run, 2).size(), 2u);
}

TEST(FrontFilesTest, MissingRunsAndGenerationsNameThePath) {
  TempDir dir;
  const std::string run = dir / "run";
  EXPECT_THROW(last_generation(run), InputError);
  EXPECT_NE(what_of([&] { last_generation(run); }).find(run), std::string::npos);
  fs::create_directories(run);
  EXPECT_NE(what_of([&] { last_generation(run); }).find(run + "/population"), std::string::npos);
  fs::create_directories(run + "/population");
  EXPECT_NE(what_of([&] { last_generation(run); }).find("no gen-NNN.csv"), std::string::npos);
  write_run(run, 3);
  EXPECT_NE(what_of([&] { front_of_generation(run, 5); }).find(run + "/population/gen-005.csv"),
            std::string::npos);
}

TEST(FrontFilesTest, MalformedCsvNamesFileAndLine) {
  TempDir dir;
  const std::string run = dir / "run";
  const std::string file = run + "/population/gen-000.csv";
  auto error_for = [&](const std::string& text) {
    write_text(file, text);
    try {
      front_of_generation(run, 0);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_for(std::string(kHeader) + "1,0,inf,0.1,0.2,01\n2,0,inf,0.3,zero,10\n")
                .rfind(file + ":3: survival 'zero'", 0),
            0u);
  EXPECT_EQ(error_for(std::string(kHeader) + "1,0,inf,0.1\n").rfind(file + ":2: 4 fields", 0), 0u);
  EXPECT_EQ(error_for(std::string(kHeader) + "1,x,inf,0.1,0.2,01\n").rfind(file + ":2: rank", 0),
            0u);
  EXPECT_EQ(
      error_for(std::string(kHeader) + "1,0,inf,nan,0.2,01\n").rfind(file + ":2: damage_done", 0),
      0u);
  EXPECT_EQ(error_for("id,crowding,damage_done,survival\n").rfind(file + ":1: no column 'rank'", 0),
            0u);
  EXPECT_EQ(error_for("").rfind(file + ":1: empty file", 0), 0u);
}

// --- micro3d plot ----------------------------------------------------------

// run_plot's InputError message, or "no InputError".
std::string plot_error(const PlotOptions& o) {
  try {
    run_plot(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

void run_cli(const std::string& args) {
  CLI::App app;
  register_plot_command(app);
  app.parse("plot " + args);
}

TEST(PlotCommandTest, FrontEvolutionHasOneSeriesPerChosenGeneration) {
  TempDir dir;
  const std::string run = dir / "run";
  write_run(run, 12);
  PlotOptions o;
  o.runs = {run};
  o.kind = PlotKind::kFrontEvolution;
  const Figure f = build_plot_figure(o);
  std::vector<std::string> labels;
  for (const auto& s : f.series) labels.push_back(s.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"gen 0", "gen 5", "gen 10", "gen 12"}));
  EXPECT_EQ(f.series[1].points,
            (Points{{0.1 + 5 / 100.0, 0.9 - 5 / 100.0}, {0.5, 0.5 + 5 / 100.0}}));
  EXPECT_EQ(f.series[0].style, Series::kPointsAndLine);
  EXPECT_EQ(f.title, "run: first front every 5 generations");
  o.every = 20;
  o.title = "";
  const Figure g = build_plot_figure(o);
  ASSERT_EQ(g.series.size(), 2u);
  EXPECT_EQ(g.series[1].label, "gen 12");
  EXPECT_EQ(g.title, "");
}

TEST(PlotCommandTest, FrontsHasEachRunAndTheirNondominatedUnion) {
  TempDir dir;
  write_run(dir / "alpha", 3);  // last front (0.13, 0.87), (0.5, 0.53)
  write_run(dir / "beta", 1);   // last front (0.11, 0.89), (0.5, 0.51)
  PlotOptions o;
  o.runs = {dir / "alpha", dir / "beta/"};
  o.kind = PlotKind::kFronts;
  const Figure f = build_plot_figure(o);
  ASSERT_EQ(f.series.size(), 3u);
  EXPECT_EQ(f.series[0].label, "alpha");
  EXPECT_EQ(f.series[1].label, "beta");
  EXPECT_EQ(f.series[2].label, "non-dominated");
  EXPECT_EQ(f.series[2].style, Series::kLine);
  EXPECT_EQ(f.series[2].points, (Points{{0.1 + 1 / 100.0, 0.9 - 1 / 100.0},
                                        {0.1 + 3 / 100.0, 0.9 - 3 / 100.0},
                                        {0.5, 0.5 + 3 / 100.0}}));
}

TEST(PlotCommandTest, CommandLineWritesTheFigure) {
  TempDir dir;
  write_run(dir / "a", 6);
  write_run(dir / "b", 2);
  run_cli("--run " + (dir / "a") + " --run " + (dir / "b") +
          " --kind fronts --size 400x300 --title \"Two runs\" --out " + (dir / "f.png"));
  const Png png(dir / "f.png");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 400);
  EXPECT_EQ(png.height(), 300);
  run_cli("--run " + (dir / "a") + " --kind front-evolution --every 2 --out " + (dir / "f.svg"));
  EXPECT_NE(test::slurp(dir / "f.svg").find("<title>a: first front every 2 generations</title>"),
            std::string::npos);
}

TEST(PlotCommandTest, OptionsAreValidated) {
  TempDir dir;
  write_run(dir / "a", 1);
  const std::string run = " --run " + (dir / "a");
  const std::string out = " --out " + (dir / "f.png");
  EXPECT_THROW(run_cli(run + " --kind scatter" + out), CLI::ValidationError);
  EXPECT_THROW(run_cli(run + " --kind fronts --every 0" + out), CLI::ValidationError);
  EXPECT_THROW(run_cli(run + " --kind fronts --size 800" + out), CLI::ValidationError);
  EXPECT_THROW(run_cli(run + " --kind fronts --size 10x10" + out), CLI::ValidationError);
  EXPECT_THROW(run_cli(run + " --kind fronts"), CLI::RequiredError);
  EXPECT_TRUE(names_in(dir.path()) == std::vector<std::string>{"a"});
}

TEST(PlotCommandTest, ErrorsAreInputErrorsNamingTheFile) {
  TempDir dir;
  write_run(dir / "good", 1);
  write_text(dir / "bad/population/gen-000.csv", std::string(kHeader) + "1,0,inf,0.1,oops,01\n");
  PlotOptions o;
  o.kind = PlotKind::kFronts;
  o.out = dir / "f.png";
  o.runs = {dir / "missing"};
  EXPECT_NE(plot_error(o).find(dir / "missing"), std::string::npos);
  o.runs = {dir / "good", dir / "bad"};
  EXPECT_NE(plot_error(o).find(dir / "bad/population/gen-000.csv:2:"), std::string::npos);
  fs::create_directories(dir / "empty/population");
  o.runs = {dir / "empty"};
  EXPECT_NE(plot_error(o).find(dir / "empty/population"), std::string::npos);
  o.kind = PlotKind::kFrontEvolution;
  o.runs = {dir / "good", dir / "good"};
  EXPECT_NE(plot_error(o).find("one run"), std::string::npos);
  o.runs = {dir / "good"};
  o.out = dir / "no/such/dir/f.png";
  EXPECT_NE(plot_error(o).find(o.out), std::string::npos);
  o.out = dir / "f.pdf";
  EXPECT_NE(plot_error(o).find(o.out), std::string::npos);
  fs::create_directories(dir / "taken.png/inside");
  o.out = dir / "taken.png";
  EXPECT_NE(plot_error(o).find(o.out), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "f.png"));
}

// --- experiment directories -------------------------------------------------

TEST(ObjectiveStatsTest, MeanAndSampleStandardDeviation) {
  // Damage done 0.2, 0.4, 0.9; survival 1, 1, 0.4.
  const ObjectiveStats s = summarise_objectives({0.2, 1, 0.4, 1, 0.9, 0.4});
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean[0], 0.5);
  EXPECT_DOUBLE_EQ(s.mean[1], 0.8);
  EXPECT_DOUBLE_EQ(s.std[0], std::sqrt((0.09 + 0.01 + 0.16) / 2));
  EXPECT_DOUBLE_EQ(s.std[1], std::sqrt((0.04 + 0.04 + 0.16) / 2));
  const ObjectiveStats one = summarise_objectives({0.3, 0.7});
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.std[0], 0);
  EXPECT_EQ(summarise_objectives({}).count, 0);
}

TEST(ObjectiveStatsTest, JsonRoundTripAndErrorsNameFileAndKey) {
  TempDir dir;
  const ObjectiveStats s = summarise_objectives({0.25, 0.5, 0.75, 1});
  write_text(dir / "stats.json", nlohmann::json{{"R0", objective_stats_json(s)}}.dump());
  const ObjectiveStats back = read_objective_stats(dir / "stats.json", "R0");
  EXPECT_EQ(back.count, 2);
  EXPECT_EQ(back.mean[0], s.mean[0]);
  EXPECT_EQ(back.std[1], s.std[1]);
  const std::string missing = what_of([&] { read_objective_stats(dir / "stats.json", "Rlast"); });
  EXPECT_NE(missing.find(dir / "stats.json"), std::string::npos);
  EXPECT_NE(missing.find("'Rlast'"), std::string::npos);
  write_text(dir / "bad.json", "{\"R0\": {\"count\": 2}}");
  EXPECT_NE(what_of([&] { read_objective_stats(dir / "bad.json", "R0"); }).find("'R0'"),
            std::string::npos);
  EXPECT_NE(what_of([&] { read_objective_stats(dir / "none.json", "R0"); }).find("none.json"),
            std::string::npos);
}

// An experiment directory as `micro3d experiment paper` leaves it, with
// fronts and statistics chosen by the test.
void write_experiment(const std::string& dir) {
  write_run(dir + "/runs/vultures-seed-01", 9);
  write_text(
      dir + "/fronts/U0.csv",
      std::string(kHeader) + "1,0,inf,0.1,0.5,01\n2,0,inf,0.2,0.3,01\n3,0,inf,0.15,0.2,01\n");
  write_text(dir + "/fronts/P0.csv",
             std::string(kHeader) + "1,0,inf,0.1,0.5,01\n2,0,inf,0.2,0.3,01\n");
  write_text(dir + "/fronts/Ulast.csv",
             std::string(kHeader) + "1,0,inf,0.8,1,01\n2,0,inf,0.7,0.9,01\n");
  write_text(dir + "/fronts/Plast.csv", std::string(kHeader) + "1,0,inf,0.8,1,01\n");
  nlohmann::json stats;
  stats["random_training"] = objective_stats_json(summarise_objectives({0.1, 0.9, 0.3, 0.7}));
  stats["random_random"] = objective_stats_json(summarise_objectives({0.4, 0.4}));
  stats["R0"] = objective_stats_json(summarise_objectives({0.2, 0.2, 0.4, 0.4}));
  stats["Rlast"] = objective_stats_json(summarise_objectives({0.6, 0.8}));
  write_text(dir + "/stats/evaluations.json", stats.dump());
}

TEST(ExperimentFiguresTest, UnionsShowBothUnionsAsPointsAndTheirNondominatedSetsAsLines) {
  TempDir dir;
  write_experiment(dir / "exp");
  const Figure f = experiment_figure(ExperimentFigure::kUnions, dir / "exp");
  ASSERT_EQ(f.series.size(), 4u);
  EXPECT_EQ(f.series[0].label, "U0");
  EXPECT_EQ(f.series[1].label, "U9");  // the runs' last generation
  EXPECT_EQ(f.series[2].label, "P0");
  EXPECT_EQ(f.series[3].label, "P9");
  EXPECT_EQ(f.series[0].style, Series::kPoints);
  EXPECT_EQ(f.series[3].style, Series::kLine);
  EXPECT_EQ(f.series[0].points, (Points{{0.1, 0.5}, {0.2, 0.3}, {0.15, 0.2}}));
  EXPECT_EQ(f.series[3].points, (Points{{0.8, 1}}));
}

TEST(ExperimentFiguresTest, MeansCarryHalfStandardDeviationBars) {
  TempDir dir;
  write_experiment(dir / "exp");
  const Figure r = experiment_figure(ExperimentFigure::kRandomChromosomes, dir / "exp");
  ASSERT_EQ(r.series.size(), 2u);
  EXPECT_EQ(r.series[0].label, "training scenarios");
  EXPECT_EQ(r.series[0].style, Series::kErrorBars);
  ASSERT_EQ(r.series[0].points.size(), 1u);
  EXPECT_DOUBLE_EQ(r.series[0].points[0].first, 0.2);
  EXPECT_DOUBLE_EQ(r.series[0].points[0].second, 0.8);
  EXPECT_DOUBLE_EQ(r.series[0].errors[0].first, std::sqrt(0.02) / 2);
  EXPECT_EQ(r.series[1].errors[0].first, 0);  // one chromosome: no spread
  const Figure s = experiment_figure(ExperimentFigure::kRandomScenarios, dir / "exp");
  ASSERT_EQ(s.series.size(), 2u);
  EXPECT_EQ(s.series[0].label, "R0");
  EXPECT_EQ(s.series[1].label, "R9");
  EXPECT_DOUBLE_EQ(s.series[0].points[0].first, 0.3);
  EXPECT_EQ(s.series[1].points[0], (Point{0.6, 0.8}));
}

TEST(PlotCommandTest, ExperimentKindsWriteFiguresOfTheRequestedSize) {
  TempDir dir;
  write_experiment(dir / "exp");
  for (const std::string kind : {"unions", "random-chromosomes", "random-scenarios"}) {
    run_cli("--experiment " + (dir / "exp") + " --kind " + kind + " --size 640x480 --out " +
            (dir / (kind + ".png")));
    const Png png(dir / (kind + ".png"));
    ASSERT_TRUE(png.ok()) << kind;
    EXPECT_EQ(png.width(), 640);
    EXPECT_EQ(png.height(), 480);
    run_cli("--experiment " + (dir / "exp") + " --kind " + kind + " --out " +
            (dir / (kind + ".svg")));
    const std::string svg = test::slurp(dir / (kind + ".svg"));
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << kind;
    EXPECT_NE(svg.find("width=\"800px\""), std::string::npos) << kind;
    std::string why;
    EXPECT_TRUE(balanced_xml(svg, why)) << kind << ": " << why;
  }
}

TEST(PlotCommandTest, ExperimentKindsNeedAnExperimentAndRunKindsRuns) {
  TempDir dir;
  write_experiment(dir / "exp");
  PlotOptions o;
  o.out = dir / "f.png";
  o.kind = PlotKind::kUnions;
  EXPECT_NE(plot_error(o).find("--experiment"), std::string::npos);
  o.runs = {dir / "exp/runs/vultures-seed-01"};
  o.experiment = dir / "exp";
  EXPECT_NE(plot_error(o).find("not --run"), std::string::npos);
  o.kind = PlotKind::kFronts;
  EXPECT_NE(plot_error(o).find("--run"), std::string::npos);
  o.runs.clear();
  o.kind = PlotKind::kRandomScenarios;
  o.experiment = dir / "nowhere";
  EXPECT_NE(plot_error(o).find(dir / "nowhere"), std::string::npos);
  fs::remove(dir / "exp/stats/evaluations.json");
  o.experiment = dir / "exp";
  EXPECT_NE(plot_error(o).find("evaluations.json"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "f.png"));
}

}  // namespace
}  // namespace micro3d::report
