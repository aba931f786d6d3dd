#include "python/py_common.hpp"

#include "base/input_error.hpp"
#include "sim/chromosome.hpp"

namespace micro3d::python {

std::shared_ptr<const SimConfig> load_config(const std::string& dir) {
  return std::make_shared<const SimConfig>(load_sim_config(resolve_config_dir(dir)));
}

std::shared_ptr<const SimConfig> config_of(const py::handle& config) {
  if (config.is_none()) return load_config("");
  if (py::isinstance<Config>(config)) return config.cast<const Config&>().sim;
  return load_config(path_of(config, "config"));
}

std::string path_of(const py::handle& path, const std::string& what) {
  if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  const py::module_ os = py::module_::import("os");
  if (py::hasattr(path, "__fspath__")) return py::str(os.attr("fspath")(path)).cast<std::string>();
  throw py::type_error(what + ": expected a path (str or os.PathLike), not " +
                       py::str(py::type::of(path).attr("__name__")).cast<std::string>());
}

std::string optional_path(const py::handle& path, const std::string& what) {
  return path.is_none() ? std::string() : path_of(path, what);
}

namespace {

using Integers = py::array_t<long long, py::array::c_style | py::array::forcecast>;

// '0'/'1' for each of `count` values; '?' for any other value (the parser
// then names the position, as for a bad character).
std::string bits_of(const long long* v, py::ssize_t count) {
  std::string text(count, '?');
  for (py::ssize_t k = 0; k < count; ++k)
    if (v[k] == 0 || v[k] == 1) text[k] = static_cast<char>('0' + v[k]);
  return text;
}

std::string bits_of_row(const py::array& row) {
  const Integers values(row);
  return bits_of(values.data(), values.size());
}

bool is_integral_array(const py::array& a) {
  const char kind = a.dtype().kind();
  return kind == 'i' || kind == 'u' || kind == 'b';
}

std::string element_text(const py::handle& item, const std::string& what) {
  if (py::isinstance<py::str>(item)) return item.cast<std::string>();
  const py::array a = py::array::ensure(item);
  if (!a || a.ndim() != 1 || !is_integral_array(a))
    throw py::type_error(what +
                         ": expected a 0/1 string or a 1-D array of 0/1 integers or booleans");
  return bits_of_row(a);
}

}  // namespace

std::string chromosome_text(const py::handle& chromosome, const std::string& what) {
  return element_text(chromosome, what);
}

std::vector<Genome> genomes_of(const py::handle& chromosomes) {
  std::vector<std::string> texts;
  if (py::isinstance<py::str>(chromosomes)) {
    texts.push_back(chromosomes.cast<std::string>());
  } else if (py::isinstance<py::array>(chromosomes)) {
    const py::array a = py::reinterpret_borrow<py::array>(chromosomes);
    if (!is_integral_array(a) || a.ndim() < 1 || a.ndim() > 2)
      throw py::type_error(
          "chromosomes: expected a [n, bits] array of 0/1 integers or booleans (uint8), or a list "
          "of 0/1 strings");
    if (a.ndim() == 1) {
      texts.push_back(bits_of_row(a));
    } else {
      const Integers values(a);
      for (py::ssize_t r = 0; r < values.shape(0); ++r)
        texts.push_back(bits_of(values.data() + r * values.shape(1), values.shape(1)));
    }
  } else {
    int k = 0;
    for (const py::handle item : py::iter(chromosomes))
      texts.push_back(element_text(item, "chromosomes[" + std::to_string(k++) + "]"));
  }
  if (texts.empty()) throw InputError("chromosomes: none given");
  std::vector<Genome> genomes;
  genomes.reserve(texts.size());
  for (std::size_t k = 0; k < texts.size(); ++k) {
    try {
      genomes.push_back(parse_chromosome_blocks(texts[k]));
    } catch (const InputError& e) {
      throw InputError("chromosomes[" + std::to_string(k) + "]: " + e.what());
    }
  }
  return genomes;
}

}  // namespace micro3d::python
