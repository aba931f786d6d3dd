#pragma once
// `micro3d gallery --experiment DIR`: DIR/gallery/index.html, the page of an
// experiment's fronts, members and videos (experiment/gallery_stage.hpp),
// from the files an `experiment paper` or `experiment coevolution` left.

namespace CLI {
class App;
}

namespace micro3d {

void register_gallery_command(CLI::App& parent);

}  // namespace micro3d
