#include "app/gallery_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "experiment/gallery_stage.hpp"

namespace micro3d {

void register_gallery_command(CLI::App& parent) {
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* cmd = parent.add_subcommand(
      "gallery",
      "Write DIR/gallery/index.html: an experiment's fronts with every recorded member a point "
      "that plays its videos, the comparisons, the reel and the report's table; one page that "
      "works from file:// with no server (the experiments write it as their last stage)");
  cmd->add_option("--experiment", *dir,
                  "Experiment directory (written by micro3d experiment paper or experiment "
                  "coevolution)")
      ->required();
  cmd->add_flag("--quiet", *quiet, "Print nothing on success");
  cmd->callback([dir, quiet] {
    const auto page = write_gallery(*dir);
    if (!*quiet) std::fprintf(stderr, "micro3d: gallery %s\n", page.string().c_str());
  });
}

}  // namespace micro3d
