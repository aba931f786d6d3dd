#pragma once
// What the module's files share: the loaded configuration, turning Python
// arguments (paths, chromosomes as strings or NumPy arrays) into the texts
// the command line would have read, and handing vectors to NumPy.
//
// Design note: every argument is turned into what the command line passes
// to the libraries (a configs/ directory, a 0/1 string, a file path), and
// the libraries do the rest. Checks therefore happen where the command line
// does them and raise the same one-line message (micro3d.InputError, a
// ValueError); nothing is validated twice with different rules.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "loaders/sim_config.hpp"
#include "nsga2/problem.hpp"

namespace micro3d::python {

namespace py = pybind11;

// micro3d.Config: a configs/ directory (or a profile such as
// configs/paper-words) loaded once by load_sim_config and shared by everything
// made from it.
struct Config {
  std::shared_ptr<const SimConfig> sim;
};

// The `config=` argument: None (the directory the command line uses without
// --config-dir: $MICRO3D_CONFIG_DIR, else the source tree's configs/), a
// path (str or os.PathLike), or a Config.
std::shared_ptr<const SimConfig> config_of(const py::handle& config);
std::shared_ptr<const SimConfig> load_config(const std::string& dir);

// A str or os.PathLike as a path string; `what` names the argument when it is
// neither.
std::string path_of(const py::handle& path, const std::string& what);
// The same, or "" for None.
std::string optional_path(const py::handle& path, const std::string& what);

// One chromosome as the 0/1 text the command line takes: a str as it is, a
// 1-D array (or sequence) of 0/1 integers or booleans as '0'/'1'; any other
// element becomes '?', so that the chromosome parser names its position.
std::string chromosome_text(const py::handle& chromosome, const std::string& what);
// Several: a 2-D array [n, bits] (or a 1-D one: a single chromosome), or a
// sequence of strings or 1-D arrays; each parsed by the parser of `micro3d
// evaluate --chromosomes`, whose errors are prefixed "chromosomes[k]: ".
std::vector<Genome> genomes_of(const py::handle& chromosomes);

// A vector handed to NumPy without a copy: the array owns it.
template <class T>
py::array_t<T> to_numpy(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

// The pieces of the module, in the order module.cpp adds them.
void add_config(py::module_& m);
void add_evaluate(py::module_& m);
void add_outcome(py::module_& m);
void add_simulate(py::module_& m);
void add_skirmish(py::module_& m);

}  // namespace micro3d::python
