#pragma once
// Composes output frames: one or more replays' scenes in tiles (GL, then the
// 2D overlay and HUD with cairo on the same pixels), or a full-frame card.
#include <cairo.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera_path.hpp"
#include "render/ghost_overlay.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/playback.hpp"
#include "render/scene_renderer.hpp"
#include "render/style.hpp"
#include "replays/replay.hpp"

namespace micro3d::render {

// One replay ready to play: its frames at the video's rate and its camera.
struct Clip {
  std::string path;
  replay::Replay replay;
  std::unique_ptr<replay::Replay> host;  // a ghost comparison's first replay as read
  std::unique_ptr<Playback> playback;
  std::unique_ptr<CameraPath> camera;
  std::optional<Camera> inset;  // the overview's fixed camera; none: no inset
  std::vector<double> times;    // the game time each video frame shows (frame_times)
  int frames = 0;               // video frames from game time 0 to the end
  int hold = 0;                 // frames the end is held after that (style.hold_seconds)
  int total() const { return frames + hold; }
};

// Reads and checks a replay (BadInput naming the file and byte offset), for
// tiles of width/height `aspect` (the director frames to it, clear of the
// HUD and the inset): the whole frame of the style's height, or with
// `tile_height` a comparison's tile that tall, with its compact label.
std::unique_ptr<Clip> load_clip(const std::string& path, const RenderStyle& style,
                                double aspect = 16.0 / 9.0, int tile_height = 0);
// The same for a replay in memory (the tests').
std::unique_ptr<Clip> make_clip(replay::Replay replay, const RenderStyle& style,
                                double aspect = 16.0 / 9.0, int tile_height = 0);

// A ghost comparison's one clip (render/ghost_overlay.hpp): the merged
// replay, its second replay's units translucent.
std::unique_ptr<Clip> make_ghost_clip(GhostOverlay overlay, const RenderStyle& style,
                                      double aspect = 16.0 / 9.0);

// Whether a style shows the overview inset: with the director unless
// scene.inset is none, with another camera only when --inset asked.
bool shows_inset(const RenderStyle& style);

// The part of a tile one view of a framing fills.
Viewport view_viewport(const Viewport& tile, const View& view);
// The overview inset's place in a tile: its top-right corner.
Viewport inset_viewport(const Viewport& tile, const RenderStyle& style);

enum class Label { kHud, kTile, kNone };

struct Tile {
  const Clip* clip = nullptr;
  int frame = 0;  // the clip's own frame (held at its last when it ended)
  Viewport viewport;
  Label label = Label::kHud;
};

// The tiles of a grid of `count` (2 to 9) in width x height: 2 side by side,
// 3-4 as 2x2, 5-6 as 3x2, 7-9 as 3x3, row by row.
std::vector<Viewport> grid_viewports(int count, int width, int height);
// The cells of that grid that no tile fills (3 in 2x2 leaves one): a
// comparison puts its legend there rather than leave them black.
std::vector<Viewport> spare_viewports(int count, int width, int height);

class Compositor {
 public:
  Compositor(const GlContext& gl, const RenderStyle& style, const Clip& first);
  void render(const std::vector<Tile>& tiles, Image& out);
  void card(const std::string& title, const std::vector<std::string>& lines, Image& out);
  // A card drawn into `cells` after the tiles of every render(): a grid's
  // spare cells carry the comparison's title and legend.
  void set_spare_card(std::vector<Viewport> cells, std::string title,
                      std::vector<std::string> lines);

 private:
  double game_time(const Clip& clip, int frame) const;

  RenderStyle style_;
  SceneRenderer scene_;
  std::vector<SceneFrame> frames_;                        // one per tile, reused
  std::vector<std::array<SceneFrame, kMaxViews>> split_;  // per tile, each view's units when split
  // Each clip's inset ground (render/overview.hpp), made at its first frame.
  struct InsetGround {
    const Clip* clip = nullptr;
    int width = 0, height = 0;
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface{nullptr,
                                                                         cairo_surface_destroy};
  };
  std::vector<InsetGround> inset_grounds_;
  cairo_surface_t* inset_ground(const Clip& clip, const Viewport& inset);
  std::vector<Viewport> spare_cells_;
  std::string spare_title_;
  std::vector<std::string> spare_lines_;
};

}  // namespace micro3d::render
