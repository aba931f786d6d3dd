#pragma once
// The gallery page of an experiment directory (report/gallery_page.hpp),
// read from the files the experiment's stages left: every replays/GROUP/
// index.json and its replays (the members, their skirmishes, behaviour and
// chromosome), the fronts the members came from (the figures, through
// report/'s readers: the unions of fronts/ for P_last, a run's fronts for a
// run's members), the videos that exist (experiment/gallery_videos.hpp),
// report.md's table and the renderer's side colours.
//
// A member is one front member, however many replays show it: replays
// naming the same run, id and objectives are one point with several
// skirmishes. Everything is in the files' own order (indexes, then
// sorted folder names), so the same directory gives the same page.
//
// Errors (no such directory, not an experiment, a damaged index or replay)
// throw InputError or ReplayError naming the file.
#include <filesystem>
#include <string>
#include <vector>

#include "report/gallery_page.hpp"

namespace micro3d {

struct GalleryOptions {
  std::filesystem::path dir;  // the experiment directory, as the commands on the page spell it
  std::string program = "micro3d";          // as the page's commands call it
  std::string renderer = "micro3d-render";  // likewise
  // The style whose side colours the page uses: the renderer's default,
  // which the experiment's videos are drawn with. Missing: the defaults.
  std::string style;
};

report::GalleryPage gallery_page(const GalleryOptions& options);

// The files the page is made from, for a stage's inputs: report.md, the
// indexes and their replays, fronts/*.csv and every file of videos/. A
// run's generation files, which the run figures read, are not listed: the
// replays of its members are recorded after them, so always newer.
std::vector<std::filesystem::path> gallery_sources(const std::filesystem::path& dir);

}  // namespace micro3d
