// `import micro3d`: the simulator, evaluation and replays from Python
// (docs/PYTHON.md). Errors of the user's input are micro3d.InputError, a
// ValueError whose text is the one line the command line prints (without
// its "micro3d: "); a replay that cannot be read is micro3d.ReplayError, an
// InputError.
#include "base/input_error.hpp"
#include "python/py_common.hpp"
#include "replays/replay_error.hpp"

PYBIND11_MODULE(micro3d, m) {
  namespace py = pybind11;
  using namespace micro3d::python;
  m.doc() = "micro3d: a 3D RTS skirmish simulator, its evaluation and replays (docs/PYTHON.md)";
  m.attr("__version__") = MICRO3D_VERSION;
  static py::exception<micro3d::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<micro3d::replay::ReplayError> replay_error(m, "ReplayError",
                                                                  input_error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const micro3d::replay::ReplayError& e) {
      replay_error(e.what());
    } catch (const micro3d::InputError& e) {
      input_error(e.what());
    }
  });
  add_config(m);
  add_outcome(m);
  add_evaluate(m);
  add_simulate(m);
  add_skirmish(m);
}
