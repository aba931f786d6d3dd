#include "experiment/gallery_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "base/input_error.hpp"
#include "experiment/gallery_videos.hpp"
#include "experiment/paper_videos.hpp"
#include "experiment/video_mp4_size.hpp"
#include "experiment/video_renderer.hpp"
#include "replays/behaviour.hpp"
#include "replays/member_replay.hpp"
#include "replays/member_role.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"
#include "report/experiment_figures.hpp"
#include "report/front_files.hpp"
#include "report/html_text.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;
using report::GalleryMember;
using report::GalleryPage;

// One replay of an index, read whole.
struct Recorded {
  std::string group, file;  // file relative to DIR/replays
  int side = 0;             // the member's
  std::string scenario_label;
  replay::Metadata meta;
  replay::SideResult result;
  std::string behaviour, opponent_behaviour;
  int ticks = 0;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The replay groups: DIR/replays/GROUP/index.json, by folder name.
std::vector<std::string> group_names(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "replays", ec))
    if (e.is_directory() && fs::exists(e.path() / "index.json"))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<Recorded> read_group(const fs::path& dir, const std::string& group) {
  std::vector<Recorded> out;
  const fs::path folder = dir / "replays" / group;
  for (const replay::IndexedReplay& r :
       replay::read_replay_index((folder / "index.json").string()).replays) {
    const replay::Replay rp = replay::load_replay((folder / r.file).string());
    const replay::Behaviour b = replay::analyse_behaviour(rp);
    Recorded x;
    x.group = group;
    x.file = group + "/" + r.file;
    x.side = r.member_side;
    x.scenario_label = r.scenario_label;
    x.meta = rp.meta;
    x.result = replay::side_result(rp.summary, r.member_side);
    x.behaviour = replay::behaviour_text(b, rp.meta, r.member_side);
    x.opponent_behaviour = replay::behaviour_text(b, rp.meta, 1 - r.member_side);
    x.ticks = rp.summary.ticks;
    out.push_back(std::move(x));
  }
  return out;
}

// A member's run as its replays name it (a path as the experiment was
// given it), found under DIR: the longest tail of it that exists there, so
// a directory that was moved still finds its own files.
fs::path resolve_run(const fs::path& dir, const std::string& run, const std::string& replay) {
  const fs::path p(run);
  std::vector<fs::path> parts(p.begin(), p.end());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    fs::path tail;
    for (std::size_t j = k; j < parts.size(); ++j) tail /= parts[j];
    if (!tail.empty() && tail.is_relative() && fs::exists(dir / tail)) return tail;
  }
  throw InputError(replay + ": member run '" + run + "' is not found under " + dir.string());
}

// "generation 3 champion vs id 21" -> "generation 3 champion".
std::string role_head(const std::string& role) {
  const std::size_t vs = role.find(" vs ");
  return vs == std::string::npos ? role : role.substr(0, vs);
}

std::string chromosome_of(const replay::SideInfo& s) {
  if (s.controller != "chromosome") return "";
  try {
    return YAML::Load(s.controller_text)["chromosome"].as<std::string>();
  } catch (const YAML::Exception&) {
    return "";
  }
}

// A command line, each word quoted for a POSIX shell when it needs it.
std::string shell_line(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    const bool plain = !w.empty() && w.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_./=:+-,@%") == std::string::npos;
    if (plain) {
      out += w;
      continue;
    }
    out += '\'';
    for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

struct Context {
  const GalleryOptions& o;
  ExperimentKind kind;
  std::vector<std::string> arguments;  // of `micro3d experiment` (experiment_identity.hpp)
};

// report.md's first line, "# micro3d ... (quick scale, ...)": the page's title.
std::string report_title(const fs::path& dir) {
  const std::string md = slurp(dir / "report.md");
  std::string first = md.substr(0, md.find('\n'));
  if (first.rfind("# ", 0) == 0) first = first.substr(2);
  return first;
}

// experiment.json's experiment, scale and chain; a directory from before
// the file has no scale recorded, shown as a placeholder.
std::vector<std::string> identity_arguments(const fs::path& dir, ExperimentKind kind) {
  ExperimentIdentity id =
      read_experiment_identity(dir).value_or(ExperimentIdentity{kind, "", std::nullopt});
  if (id.scale.empty()) id.scale = "SCALE";
  return experiment_arguments(id);
}

std::string experiment_line(const Context& c) {
  std::vector<std::string> words{c.o.program, "experiment"};
  words.insert(words.end(), c.arguments.begin(), c.arguments.end());
  words.insert(words.end(), {"--out", c.o.dir.string()});
  return shell_line(words);
}

std::vector<report::GalleryCommand> commands_of(const Context& c, const std::vector<Recorded>& rs,
                                                const std::vector<const VideoSpec*>& own) {
  const fs::path& dir = c.o.dir;
  std::vector<report::GalleryCommand> out;
  const Recorded& first = rs.front();
  out.push_back(
      {"Check its replay: simulate the skirmish again from the inputs the replay "
       "carries and compare every tick",
       shell_line({c.o.program, "replay", "verify", (dir / "replays" / first.file).string()})});
  std::vector<std::string> rm{"rm", (dir / "replays" / first.group / "index.json").string()};
  for (const Recorded& r : rs)
    if (r.group == first.group) rm.push_back((dir / "replays" / r.file).string());
  out.push_back(
      {"Record its replays again: remove them and their group's index, and continue "
       "the experiment (it redoes the stages whose files are missing, and the videos "
       "of those replays)",
       shell_line(rm) + " && " + experiment_line(c)});
  for (const VideoSpec* v : own) {
    const replay::Metadata& meta = rs.front().meta;
    const std::optional<FrameSize> size = mp4_frame_size((dir / v->file).string());
    std::vector<std::string> inputs;
    for (const std::string& f : v->replays) inputs.push_back((dir / "replays" / f).string());
    const std::vector<std::string> words = render_command(
        c.o.renderer, {"video", inputs, (dir / v->file).string()},
        video_speed(meta.tick_limit * meta.dt),
        size ? std::to_string(size->width) + "x" + std::to_string(size->height) : "");
    out.push_back({"Render its video again", shell_line(words)});
  }
  return out;
}

std::string page_src(const std::string& relative_to_dir) {
  return "../" + relative_to_dir;
}

GalleryMember member_of(const Context& c, const std::string& key, const std::vector<Recorded>& rs,
                        const std::string& run, const std::vector<VideoSpec>& videos) {
  const Recorded& first = rs.front();
  const replay::MemberInfo& info = first.meta.member;
  GalleryMember m;
  m.key = key;
  std::vector<std::string> heads;
  std::vector<std::string> roles;
  for (const Recorded& r : rs) {
    if (std::find(heads.begin(), heads.end(), role_head(r.meta.member.role)) == heads.end())
      heads.push_back(role_head(r.meta.member.role));
    if (std::find(roles.begin(), roles.end(), r.meta.member.role) == roles.end())
      roles.push_back(r.meta.member.role);
  }
  // "member 69, most survival / knee": each role in words (a member chosen by its id has none).
  m.title = "member " + std::to_string(info.id);
  bool first_role = true;
  for (const std::string& head : heads) {
    const std::string words = replay::role_words(head);
    if (words.empty()) continue;
    m.title += first_role ? ", " : " / ";
    m.title += words;
    first_role = false;
  }
  m.side_index = first.side;
  m.side =
      replay::side_units(first.meta, first.side) + " (" + first.meta.sides[first.side].name + ")";
  m.id = info.id;
  m.run = run;
  m.damage_done = info.damage_done;
  m.survival = info.survival;
  m.chromosome = chromosome_of(first.meta.sides[first.side]);
  for (const Recorded& r : rs) {
    const int other = 1 - r.side;
    m.skirmishes.push_back(
        {r.scenario_label, roles.size() > 1 ? replay::role_words(r.meta.member.role) : "",
         replay::side_description(r.meta, other), r.behaviour, r.opponent_behaviour,
         r.result.damage_done, r.result.survival, r.ticks, page_src("replays/" + r.file)});
  }
  // Its own videos first, then the comparisons it is in; only those rendered.
  std::vector<const VideoSpec*> own;
  for (int pass = 0; pass < 2; ++pass)
    for (const VideoSpec& v : videos) {
      if ((pass == 0) != (v.kind == VideoSpec::kMember) || v.kind == VideoSpec::kReel) continue;
      const bool shows = std::any_of(rs.begin(), rs.end(), [&](const Recorded& r) {
        return std::find(v.replays.begin(), v.replays.end(), r.file) != v.replays.end();
      });
      if (!shows || !fs::exists(c.o.dir / v.file)) continue;
      const bool figure = !v.figure.empty() && fs::exists(c.o.dir / v.figure);
      m.videos.push_back({page_src(v.file), v.caption, figure ? page_src(v.figure) : ""});
      if (pass == 0) own.push_back(&v);
    }
  m.commands = commands_of(c, rs, own);
  return m;
}

// The figure a member's run is drawn in: the unions of the experiment's
// fronts for P_last, else the run's first front every few generations.
report::GalleryFigure figure_of(const fs::path& dir, const fs::path& run, int index) {
  report::GalleryFigure g;
  g.id = "fig-" + std::to_string(index);
  if (run == fs::path("fronts") / "Plast.csv") {
    g.figure = report::experiment_figure(report::ExperimentFigure::kUnions, dir.string());
    const std::string last = g.figure.series.size() > 1 ? g.figure.series[1].label : "U_last";
    g.caption = "The vulture runs' fronts: " + g.figure.series[0].label + " and " + last +
                " (the fronts of generation 0 and of the last, all runs), their non-dominated sets "
                "as lines; numbered: P_last's recorded members";
  } else if (run.extension() == ".csv") {
    g.figure.series.push_back({"front",
                               report::read_objectives((dir / run).string(), 0),
                               report::Series::kPoints,
                               {},
                               {}});
    g.caption = run.string() + ": its first front and recorded members";
  } else {
    const int last = report::last_generation((dir / run).string());
    const int every = std::max(1, static_cast<int>(std::ceil(last / 4.0)));
    g.figure = report::front_evolution_figure((dir / run).string(), every, "");
    g.caption = run.string() + ": " +
                (every == 1 ? std::string("the first front of every generation")
                            : "the first front every " + std::to_string(every) +
                                  " generations, and the last") +
                "; numbered: its recorded members";
  }
  g.figure.title.clear();  // the caption says it, in HTML
  return g;
}

void read_style(const std::string& style, GalleryPage& page) {
  std::error_code ec;
  if (style.empty() || !fs::exists(style, ec)) return;
  try {
    const YAML::Node colours = YAML::LoadFile(style)["colours"];
    const char* names[2] = {"player", "opponent"};
    for (int side = 0; side < 2; ++side) {
      const YAML::Node c = colours[names[side]];
      if (!c) continue;
      if (!c.IsSequence() || c.size() != 3)
        throw InputError(style + ": colours." + names[side] + ": expected [r, g, b]");
      page.side_colours[side] = {c[0].as<double>(), c[1].as<double>(), c[2].as<double>()};
    }
  } catch (const YAML::Exception& e) {
    throw InputError(style + ": colours: " + e.what());
  }
}

void add_tables(const Context& c, GalleryPage& page) {
  const std::string md = slurp(c.o.dir / "report.md");
  const bool paper = c.kind == ExperimentKind::kPaper;
  const report::MarkdownTable t =
      report::markdown_table(md, paper ? "" : "### Against the opponents");
  if (t.header.empty()) return;
  page.tables.push_back(
      {paper ? "report.md: this run's numbers beside the paper's, (damage done, survival)"
             : "report.md: robustness, score (damage done + survival) / 2 against the opponents "
               "a controller did not evolve against",
       t.header, t.rows});
}

}  // namespace

report::GalleryPage gallery_page(const GalleryOptions& o) {
  const fs::path& dir = o.dir;
  const ExperimentKind kind = experiment_kind(dir);
  const std::string title = report_title(dir);
  const Context c{o, kind, identity_arguments(dir, kind)};
  GalleryPage page;
  read_style(o.style, page);
  page.title = title.empty() ? "micro3d experiment" : title;

  std::vector<Recorded> all;
  std::map<std::string, std::vector<ReplayFacts>> facts;
  for (const std::string& g : group_names(dir))
    for (Recorded& r : read_group(dir, g)) {
      facts[g].push_back({r.file, r.meta.member.role, r.scenario_label, r.meta.member.id,
                          r.result.damage_done + (1 - r.result.survival)});
      all.push_back(std::move(r));
    }
  std::vector<std::string> reel;
  if (fs::exists(dir / "replays" / "reel.json"))
    for (const auto& r :
         replay::read_replay_index((dir / "replays" / "reel.json").string()).replays)
      reel.push_back(r.file);
  const std::vector<VideoSpec> videos = experiment_videos(c.kind, facts, reel);

  // Members: replays of the same run, id and objectives, in order of first appearance.
  std::vector<std::pair<std::string, std::vector<Recorded>>> members;  // (run, replays)
  for (Recorded& r : all) {
    if (!r.meta.member.present) continue;
    const std::string run =
        resolve_run(dir, r.meta.member.run, (dir / "replays" / r.file).string()).string();
    auto same = [&](const std::pair<std::string, std::vector<Recorded>>& m) {
      const replay::MemberInfo& a = m.second.front().meta.member;
      return m.first == run && a.id == r.meta.member.id &&
             a.damage_done == r.meta.member.damage_done && a.survival == r.meta.member.survival &&
             m.second.front().side == r.side;
    };
    const auto it = std::find_if(members.begin(), members.end(), same);
    if (it == members.end())
      members.push_back({run, {std::move(r)}});
    else
      it->second.push_back(std::move(r));
  }
  std::vector<std::string> runs;
  for (std::size_t k = 0; k < members.size(); ++k) {
    std::string key = "m";  // not "m" + to_string: GCC 12's -Wrestrict false positive
    key += std::to_string(k + 1);
    page.members.push_back(member_of(c, key, members[k].second, members[k].first, videos));
    auto at = std::find(runs.begin(), runs.end(), members[k].first);
    if (at == runs.end()) {
      runs.push_back(members[k].first);
      page.figures.push_back(figure_of(dir, members[k].first, static_cast<int>(runs.size())));
      at = runs.end() - 1;
    }
    page.figures[at - runs.begin()].members.push_back(key);
  }
  int shown = 0;
  for (const VideoSpec& v : videos) {
    if (!fs::exists(dir / v.file)) continue;
    ++shown;
    if (v.kind != VideoSpec::kMember) page.overview.push_back({page_src(v.file), v.caption});
  }
  if (shown == 0)
    page.notes.push_back("No videos in " + (dir / "videos").string() +
                         " yet: the experiment ran with --no-videos, or has not reached them.");
  add_tables(c, page);
  page.subtitle = dir.string() + " · " + std::to_string(page.members.size()) +
                  " recorded members, " + std::to_string(all.size()) + " replays, " +
                  std::to_string(shown) + " videos · micro3d " MICRO3D_VERSION;
  return page;
}

std::vector<fs::path> gallery_sources(const fs::path& dir) {
  std::vector<fs::path> out{dir / "report.md"};
  for (const std::string& g : group_names(dir)) {
    const fs::path index = dir / "replays" / g / "index.json";
    out.push_back(index);
    for (const auto& r : replay::read_replay_index(index.string()).replays)
      out.push_back(dir / "replays" / g / r.file);
  }
  std::error_code ec;
  for (const char* f : {"fronts/U0.csv", "fronts/Ulast.csv", "fronts/P0.csv", "fronts/Plast.csv"})
    if (fs::exists(dir / f, ec)) out.push_back(dir / f);
  for (const auto& e : fs::recursive_directory_iterator(dir / "videos", ec))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin() + 1, out.end());
  return out;
}

}  // namespace micro3d
