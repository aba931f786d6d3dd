#pragma once
// The gallery of an experiment (DIR/gallery/index.html, `micro3d gallery`):
// what the page shows, as plain data, apart from how it is written
// (report/gallery_html.hpp) and from where it is read
// (experiment/gallery_reader.hpp). Every string here is text, never markup:
// the writer escapes all of them. Every path is relative to the page's
// folder, so the page works from file:// wherever DIR is moved.
#include <cstdint>
#include <string>
#include <vector>

#include "base/colour.hpp"
#include "report/figure.hpp"

namespace micro3d::report {

struct GalleryVideo {
  std::string src;      // "../videos/vultures-knee-vulture-cloud.mp4"
  std::string caption;  // "member 69 (knee) on vulture-cloud"
  // A member video's path figure (micro3d-render paths), shown beside it:
  // "../videos/vultures-knee-vulture-cloud-paths.svg"; empty: none drawn.
  std::string figure = "";
};

// One skirmish of a member: one replay.
struct GallerySkirmish {
  std::string scenario;   // the index's scenario label, "vulture-cloud", "random-03"
  std::string role;       // the replay's member role ("knee", "final champion vs ...")
  std::string opponent;   // the other side: "30 FZealots, baseline"
  std::string behaviour;  // the member's side ("kiting"; per type for a mixed side)
  std::string opponent_behaviour;
  double damage_done = 0, survival = 0;  // this skirmish, for the member's side
  int ticks = 0;
  std::string replay;  // "../replays/vultures/knee_id69_....m3r"
};

struct GalleryCommand {
  std::string what;  // "Check the replay (re-simulates every tick)"
  std::string line;  // the shell command
};

// A front member with replays: a point of a figure.
struct GalleryMember {
  std::string key;     // unique on the page, safe in an HTML id: "m1", "m2", ...
  std::string title;   // "member 69, knee"
  std::string side;    // "3 FVultures (player)"
  int side_index = 0;  // 0: player, 1: opponent (its colour)
  std::uint64_t id = 0;
  std::string run;                       // where the member came from, as its replays name it
  double damage_done = 0, survival = 0;  // over its run's training scenarios
  std::string chromosome;                // 0/1 text; empty when not a chromosome
  std::vector<GallerySkirmish> skirmishes;
  std::vector<GalleryVideo> videos;  // its own first, then comparisons it is in
  std::vector<GalleryCommand> commands;
};

struct GalleryFigure {
  std::string id;                    // unique on the page, safe in an HTML id: "fig-unions"
  std::string caption;               // what the figure shows
  Figure figure;                     // the series (the same model as the cairo figures)
  std::vector<std::string> members;  // keys of the members drawn on it, numbered 1.. in order
};

struct GalleryTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // cells may hold `code` and **strong** spans
};

struct GalleryPage {
  std::string title;     // "micro3d paper experiment (quick scale)"
  std::string subtitle;  // the directory and program
  Rgb side_colours[2] = {{0.25, 0.65, 1.0}, {1.0, 0.45, 0.25}};  // the videos' (render.yaml)
  std::vector<GalleryFigure> figures;
  std::vector<GalleryMember> members;
  std::vector<GalleryVideo> overview;  // the comparisons and the reel
  std::vector<GalleryTable> tables;    // the report's
  std::vector<std::string> notes;      // shown under the header ("no videos: --no-videos")
};

}  // namespace micro3d::report
