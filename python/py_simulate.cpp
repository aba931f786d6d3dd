// micro3d.simulate and micro3d.render: `micro3d simulate`
// (app/simulate_command.cpp) from Python, through the same steps
// (load_sim_config, find_scenario, skirmish_controllers, setup_from_config,
// prepare, the ReplayRecorder), so the outcome and a replay's bytes are the
// command's; and micro3d-render run as the experiment runs it, a program of
// its own.
#include <pybind11/stl.h>

#include <memory>

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "experiment/video_renderer.hpp"
#include "python/py_common.hpp"
#include "python/py_outcome.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"

namespace micro3d::python {
namespace {

py::object simulate(const std::string& scenario_name, std::uint64_t seed,
                    const py::handle& chromosome, const py::handle& params,
                    const py::handle& opponent, const py::handle& ticks, const py::handle& record,
                    const py::handle& config) {
  const std::shared_ptr<const SimConfig> sim = config_of(config);
  const std::string chromosome_bits =
      chromosome.is_none() ? std::string() : chromosome_text(chromosome, "chromosome");
  const std::string params_path = optional_path(params, "params");
  if (!chromosome_bits.empty() && !params_path.empty())
    throw InputError("--params excludes --chromosome");
  int tick_limit = 0;
  if (!ticks.is_none()) {
    tick_limit = ticks.cast<int>();
    if (tick_limit < 1 || tick_limit > 100000000)
      throw InputError("ticks: " + std::to_string(tick_limit) +
                       " is not a tick limit from 1 to 100000000");
  }
  // record: False, True (arrays), or a path (arrays and the replay file).
  const bool keep = py::isinstance<py::bool_>(record) ? record.cast<bool>() : !record.is_none();
  const std::string replay_path =
      keep && !py::isinstance<py::bool_>(record) ? path_of(record, "record") : std::string();

  const ScenarioSpec& scenario = find_scenario(*sim, scenario_name);
  const std::array<ControllerSource, kSideCount> controllers = skirmish_controllers(
      *sim, scenario, chromosome_bits, params_path, optional_path(opponent, "opponent"));
  if (!replay_path.empty()) require_writable_location(replay_path);
  const SkirmishSetup setup = setup_from_config(*sim, scenario_name, seed, tick_limit, controllers);
  const PreparedSkirmish p = prepare(setup, sim->dir);

  std::unique_ptr<ReplayRecorder> recorder;
  if (!replay_path.empty())
    recorder = std::make_unique<ReplayRecorder>(replay_path, metadata_of(setup));
  std::unique_ptr<TrajectoryObserver> trajectory;
  if (keep) trajectory = std::make_unique<TrajectoryObserver>(metadata_of(setup), recorder.get());
  Outcome o;
  {
    py::gil_scoped_release free_python;
    o = run_skirmish(p.model, p.scenario, p.seed,
                     trajectory ? static_cast<SkirmishObserver*>(trajectory.get()) : nullptr);
  }
  if (!trajectory) return make_outcome(o, p.model.world.dt, nullptr, nullptr);
  return make_outcome(o, p.model.world.dt, &trajectory->trajectory, &trajectory->meta);
}

// The last line the program wrote, without its name: the one-line message
// of micro3d-render's error policy.
std::string last_line(const std::string& text) {
  std::string line;
  std::size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const std::size_t start = text.rfind('\n', end);
  line = text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
  const std::string prefix = "micro3d-render: ";
  if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
  return line;
}

std::string render(const py::handle& replay, const py::handle& out, const py::handle& frame,
                   const py::handle& size, const py::handle& fps, const py::handle& speed,
                   const py::handle& camera, const py::handle& follow, bool im_targets, bool no_hud,
                   const py::handle& renderer) {
  const py::object here = py::module_::import("micro3d").attr("__file__");
  const std::string module_dir =
      py::module_::import("os.path").attr("dirname")(here).cast<std::string>();
  const std::string program = find_renderer(optional_path(renderer, "renderer"), module_dir);
  const std::string output = path_of(out, "out");
  std::vector<std::string> args{program, "video", path_of(replay, "replay"),
                                "-o",    output,  "--quiet"};
  auto option = [&](const char* name, const py::handle& value) {
    if (value.is_none()) return;
    args.push_back(name);
    args.push_back(py::str(value).cast<std::string>());
  };
  option("--frame", frame);
  option("--size", size);
  option("--fps", fps);
  option("--speed", speed);
  option("--camera", camera);
  option("--follow", follow);
  if (im_targets) args.push_back("--im-targets");
  if (no_hud) args.push_back("--no-hud");
  // Python's subprocess, so the program's one-line message can be raised.
  const py::object done =
      py::module_::import("subprocess")
          .attr("run")(args, py::arg("capture_output") = true, py::arg("text") = true);
  const int status = done.attr("returncode").cast<int>();
  if (status == 0) return output;
  const std::string message = last_line(done.attr("stderr").cast<std::string>());
  if (status == 2) throw InputError(message);
  throw std::runtime_error(
      message.empty() ? program + " failed (exit status " + std::to_string(status) + ")" : message);
}

}  // namespace

void add_simulate(py::module_& m) {
  m.def("simulate", &simulate, py::arg("scenario"), py::kw_only(), py::arg("seed") = 1,
        py::arg("chromosome") = py::none(), py::arg("params") = py::none(),
        py::arg("opponent") = py::none(), py::arg("ticks") = py::none(), py::arg("record") = false,
        py::arg("config") = py::none(),
        R"(Run one skirmish as `micro3d simulate` does.

scenario: a name from scenarios.yaml; seed: the placement's.
chromosome: the player's controller as 0/1 (a string or a NumPy array;
  226 bits, or a block per type of a mixed side), or params: a parameter
  file (YAML); default the baseline AI.
opponent: the opponent's parameter file (default baseline.yaml).
ticks: the tick limit (default world.yaml's).
record: False; True keeps every tick's state and the events as arrays on
  the outcome; a path also writes the replay there, byte for byte the file
  `micro3d simulate --record PATH` writes.
config: a Config or a configs/ directory.

Returns a micro3d.Outcome. The GIL is released while the skirmish runs.)");

  m.def("render", &render, py::arg("replay"), py::arg("out"), py::kw_only(),
        py::arg("frame") = py::none(), py::arg("size") = py::none(), py::arg("fps") = py::none(),
        py::arg("speed") = py::none(), py::arg("camera") = py::none(),
        py::arg("follow") = py::none(), py::arg("im_targets") = false, py::arg("no_hud") = false,
        py::arg("renderer") = py::none(),
        R"(Render a replay with micro3d-render (run as a separate program):
`micro3d-render video REPLAY -o OUT` with --frame (game seconds: a still
PNG), --size WxH, --fps, --speed, --camera, --follow, --im-targets,
--no-hud. OUT's extension picks the format (.mp4, .webm, .gif, .webp, .png).
renderer: the program (default: next to this module or in ../render/, as
the experiment finds it). Returns OUT. Bad input raises micro3d.InputError
with the program's one-line message; a failure RuntimeError.)");
}

}  // namespace micro3d::python
