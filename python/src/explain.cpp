// Engine.explain and Engine.surface: what one evaluation did, and the outputs over a grid.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// {term: degree} of a variable's terms (NaN when the evaluation was refused).
template <class Var>
py::dict degrees(const Var& v, const std::vector<double>* values) {
  py::dict d;
  for (std::size_t k = 0; k < v.terms.size(); ++k) d[py::str(v.terms[k].display_name())] = values ? (*values)[k] : nan;
  return d;
}

/// The abscissae where the aggregated set of `v` is sampled: `points` equal steps over its range
/// (both ends) and its terms' vertices and support ends inside it, sorted, without duplicates.
std::vector<double> set_abscissae(const fuzzy::OutputVariable& v, int points) {
  std::vector<double> z;
  for (int k = 0; k < points; ++k) z.push_back(k == points - 1 ? v.max : v.min + (v.max - v.min) * k / (points - 1));
  for (const fuzzy::Term& t : v.terms) {
    std::vector<double> at = fuzzy::vertices(t.mf);
    const auto [lo, hi] = fuzzy::support(t.mf);
    at.push_back(lo);
    at.push_back(hi);
    for (double x : at)
      if (x > v.min && x < v.max) z.push_back(x);
  }
  std::sort(z.begin(), z.end());
  z.erase(std::unique(z.begin(), z.end()), z.end());
  return z;
}

py::dict explain(PyEngine& e, py::handle x, int points) {
  if (points < 2 || points > 1000000) throw py::value_error("points must be in [2, 1000000], got " + std::to_string(points));
  const Points p = points_of(e, x);
  if (!p.single) throw py::value_error("explain takes one point: x of shape (" + std::to_string(e.engine().input_count()) + ",)");
  const fuzzy::Engine& engine = e.engine();
  const fuzzy::EngineSpec& spec = engine.spec();
  const std::span<const double> in(p.values, engine.input_count());
  const fuzzy::Trace t = engine.trace(in);
  const bool ok = t.status == fuzzy::Status::ok;

  py::dict inputs;
  for (std::size_t i = 0; i < spec.inputs.size(); ++i)
    inputs[py::str(spec.inputs[i].display_name())] = degrees(spec.inputs[i], ok ? &t.input_degrees[i] : nullptr);

  py::array_t<double> rules(static_cast<py::ssize_t>(spec.rules.size()));
  for (std::size_t r = 0; r < spec.rules.size(); ++r) rules.mutable_at(static_cast<py::ssize_t>(r)) = ok ? t.rule_degrees[r] : nan;
  const auto shown_in = fuzzy::displayed(spec.inputs);
  const auto shown_out = fuzzy::displayed(spec.outputs);
  py::list rule_text;
  for (const fuzzy::Rule& r : spec.rules) rule_text.append(r.text.empty() ? fuzzy::to_string(r, shown_in, shown_out) : r.text);

  py::dict outputs;
  for (std::size_t o = 0; o < spec.outputs.size(); ++o) {
    const fuzzy::OutputVariable& v = spec.outputs[o];
    std::vector<double> z, mu;
    if (!fuzzy::is_weighted(v.defuzzifier)) {
      z = set_abscissae(v, points);
      for (double at : z) mu.push_back(engine.aggregated_membership(in, o, at));
    }
    py::dict d;
    d["terms"] = degrees(v, ok ? &t.term_activation[o] : nullptr);
    d["z"] = py::array_t<double>(static_cast<py::ssize_t>(z.size()), z.data());
    d["membership"] = py::array_t<double>(static_cast<py::ssize_t>(mu.size()), mu.data());
    d["value"] = t.outputs[o];
    d["defuzzifier"] = std::string(fuzzy::name(v.defuzzifier));
    outputs[py::str(v.display_name())] = d;
  }
  py::dict result;
  result["status"] = status_object(t.status);
  result["inputs"] = inputs;
  result["rules"] = rules;
  result["rule_text"] = rule_text;
  result["outputs"] = outputs;
  return result;
}

std::vector<double> axis(const fuzzy::InputVariable& v, int n) {
  std::vector<double> xs;
  for (int k = 0; k < n; ++k) xs.push_back(k == n - 1 ? v.max : v.min + (v.max - v.min) * k / (n - 1));
  return xs;
}

/// A name given as `what` (a str), else TypeError.
std::string name_of(py::handle name, const char* what) {
  if (!py::isinstance<py::str>(name))
    throw py::type_error(std::string(what) + ": expected input names, got " + std::string(py::str(py::type::of(name).attr("__name__"))));
  return py::cast<std::string>(name);
}

py::array_t<double> grid_array(const std::vector<double>& values, py::ssize_t rows, py::ssize_t cols) {
  py::array_t<double> a(rows == 0 ? std::vector<py::ssize_t>{cols} : std::vector<py::ssize_t>{rows, cols});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::tuple surface(PyEngine& e, const std::optional<std::string>& output, const std::optional<py::object>& inputs,
                  int n, const std::optional<py::dict>& fixed) {
  const fuzzy::Engine& engine = e.engine();
  const fuzzy::EngineSpec& spec = engine.spec();
  if (n < 2 || n > 100000) throw py::value_error("n must be in [2, 100000] points per input, got " + std::to_string(n));
  std::size_t o = 0;
  if (output) {
    o = variable_index(spec, *output, true);
  } else if (spec.outputs.size() != 1) {
    throw py::value_error("engine '" + spec.name + "' has " + std::to_string(spec.outputs.size()) +
                          " outputs: name the one to draw");
  }
  std::vector<std::size_t> axes;
  if (!inputs) {
    if (spec.inputs.size() > 2)
      throw py::value_error("engine '" + spec.name + "' has " + std::to_string(spec.inputs.size()) +
                            " inputs: name the one or two to vary (inputs=['a', 'b'])");
    for (std::size_t i = 0; i < spec.inputs.size(); ++i) axes.push_back(i);
  } else if (py::isinstance<py::str>(*inputs)) {
    axes.push_back(variable_index(spec, py::cast<std::string>(*inputs), false));
  } else if (py::isinstance<py::iterable>(*inputs)) {
    for (const py::handle name : *inputs) axes.push_back(variable_index(spec, name_of(name, "inputs"), false));
  } else {
    throw py::type_error("inputs: expected a name or a sequence of one or two names");
  }
  if (axes.empty() || axes.size() > 2) throw py::value_error("inputs: name one or two inputs, got " + std::to_string(axes.size()));
  if (axes.size() == 2 && axes[0] == axes[1]) throw py::value_error("inputs: the same input twice");

  std::vector<double> point(spec.inputs.size());
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) point[i] = 0.5 * (spec.inputs[i].min + spec.inputs[i].max);
  if (fixed) {
    for (const auto& [key, value] : *fixed) {
      const std::size_t i = variable_index(spec, name_of(key, "fixed"), false);
      if (std::find(axes.begin(), axes.end(), i) != axes.end())
        throw py::value_error("fixed: input '" + spec.inputs[i].display_name() + "' is one of the varied inputs");
      point[i] = PyFloat_AsDouble(value.ptr());
      if (point[i] == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw py::type_error("fixed: input '" + spec.inputs[i].display_name() + "': expected a number");
      }
    }
  }
  const std::vector<double> xs = axis(spec.inputs[axes[0]], n);
  const std::vector<double> ys = axes.size() == 2 ? axis(spec.inputs[axes[1]], n) : std::vector<double>{0.0};
  const std::size_t ni = spec.inputs.size(), no = spec.outputs.size();
  const std::size_t rows = xs.size() * ys.size();
  std::vector<double> in(rows * ni), out(rows * no), gx(rows), gy(rows), gz(rows);
  for (std::size_t r = 0; r < ys.size(); ++r) {  // row r: y fixed, x varies along the columns
    for (std::size_t c = 0; c < xs.size(); ++c) {
      double* row = in.data() + (r * xs.size() + c) * ni;
      std::copy(point.begin(), point.end(), row);
      row[axes[0]] = xs[c];
      if (axes.size() == 2) row[axes[1]] = ys[r];
    }
  }
  {
    const py::gil_scoped_release released;
    engine.evaluate_batch(in, out, 0u);  // its own workspaces: the engine's state is left alone
  }
  for (std::size_t k = 0; k < rows; ++k) {
    gx[k] = in[k * ni + axes[0]];
    gy[k] = axes.size() == 2 ? in[k * ni + axes[1]] : 0.0;
    gz[k] = out[k * no + o];
  }
  const auto sn = static_cast<py::ssize_t>(n);
  if (axes.size() == 1) return py::make_tuple(grid_array(gx, 0, sn), grid_array(gz, 0, sn));
  return py::make_tuple(grid_array(gx, sn, sn), grid_array(gy, sn, sn), grid_array(gz, sn, sn));
}

}  // namespace

void bind_explain(py::module_& m) {
  py::options options;  // the docstrings begin with their Python signatures
  options.disable_function_signatures();
  auto cls = py::reinterpret_borrow<py::class_<PyEngine, std::shared_ptr<PyEngine>>>(m.attr("Engine"));
  cls.def("explain", &explain, py::arg("x"), py::arg("points") = 201, R"doc(explain(x, points=201) -> dict

What the engine does at one point x (shape (n_inputs,)), as `fuzzy explain` prints it, as data:

  {'status': Status.OK,
   'inputs': {input: {term: degree}},            # each input term's membership at x
   'rules': ndarray (n_rules,),                  # each rule's degree after its weight (0: not fired)
   'rule_text': [str],                           # the rules, as Engine.rules
   'outputs': {output: {'terms': {term: activation},   # aggregated activation of each term
                        'z': ndarray, 'membership': ndarray,  # the aggregated set mu(z)
                        'value': float, 'defuzzifier': str}}}

z holds `points` equal steps over the output's range and its terms' vertices inside it (so a
triangle's peak is drawn exactly); membership is the aggregated set there. Outputs with a weighted
defuzzifier (Takagi-Sugeno) have no aggregated set: z and membership are empty. When the point
is refused (status NAN_INPUT or OUT_OF_RANGE) the degrees, rules and values are NaN. explain
starts from the engine's initial state and leaves a stateful engine's state alone.)doc");
  cls.def("surface", &surface, py::arg("output") = py::none(), py::arg("inputs") = py::none(), py::arg("n") = 41,
          py::arg("fixed") = py::none(), R"doc(surface(output=None, inputs=None, n=41, fixed=None) -> (X, Y, Z) | (x, y)

The output `output` over a grid of one or two inputs, for plotting.

output: an output's name (may be omitted when there is one). inputs: one name or a sequence of
one or two names (may be omitted for an engine of one or two inputs). n: points per input, over
its range, both ends included. fixed: {name: value} for the other inputs (default: the middle of
their range).

Two inputs: returns (X, Y, Z), arrays of shape (n, n) as numpy.meshgrid makes them (X[i, j] the
j-th value of the first input, Y[i, j] the i-th of the second, Z the output there), for
matplotlib's ax.plot_surface(X, Y, Z) or ax.contourf(X, Y, Z). One input: (x, y), shape (n,).
Evaluated on fresh workspaces: a stateful engine's state is left alone.)doc");
}

}  // namespace fuzzytrack_python
