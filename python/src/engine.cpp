// fuzzytrack.Engine: loading and saving engines, their variables and rules, and calls by name.
#include "engine.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/rule_parser.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

namespace {

bool has_state(const fuzzy::EngineSpec& spec) {
  for (const fuzzy::OutputVariable& o : spec.outputs) {
    if (o.lock_previous) return true;
    for (const fuzzy::Term& t : o.terms)
      if (std::holds_alternative<fuzzy::Function>(t.mf)) return true;
  }
  return false;
}

}  // namespace

PyEngine::PyEngine(fuzzy::Engine engine) : engine_(std::move(engine)), stateful_(has_state(engine_.spec())) {
  if (stateful_) state_ = engine_.make_workspace();
}

PyEngine::Lease::Lease(PyEngine& owner) : owner_(owner) {
  if (owner_.stateful_) {
    state_lock_ = std::unique_lock<std::mutex>(owner_.state_mutex_);
    ws_ = &owner_.state_;
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(owner_.pool_mutex_);
    if (!owner_.pool_.empty()) {
      pooled_ = std::move(owner_.pool_.back());
      owner_.pool_.pop_back();
    }
  }
  if (!pooled_) pooled_ = std::make_unique<fuzzy::Workspace>(owner_.engine_.make_workspace());
  ws_ = pooled_.get();
}

PyEngine::Lease::~Lease() {
  if (!pooled_) return;
  const std::lock_guard<std::mutex> lock(owner_.pool_mutex_);
  owner_.pool_.push_back(std::move(pooled_));
}

void PyEngine::reset() {
  if (!stateful_) return;
  fuzzy::Workspace fresh = engine_.make_workspace();
  const std::lock_guard<std::mutex> lock(state_mutex_);
  state_ = std::move(fresh);
}

namespace {

template <class Var>
std::size_t find_variable(const std::vector<Var>& vars, const std::string& name) {
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].is_called(name)) return i;
  return std::string::npos;
}

template <class Var>
std::vector<std::string> display_names(const std::vector<Var>& vars) {
  std::vector<std::string> names;
  for (const Var& v : vars) names.push_back(v.display_name());
  return names;
}

}  // namespace

std::size_t find_input(const fuzzy::EngineSpec& spec, const std::string& name) {
  return find_variable(spec.inputs, name);
}

std::size_t find_output(const fuzzy::EngineSpec& spec, const std::string& name) {
  return find_variable(spec.outputs, name);
}

std::size_t variable_index(const fuzzy::EngineSpec& spec, const std::string& name, bool output) {
  const std::size_t i = output ? find_output(spec, name) : find_input(spec, name);
  if (i != std::string::npos) return i;
  const std::vector<std::string> known = output ? display_names(spec.outputs) : display_names(spec.inputs);
  throw fuzzy::Error("unknown " + std::string(output ? "output" : "input") + " '" + name + "' of engine '" +
                     spec.name + "'" + fuzzy::suggest(name, known));
}

namespace {

/// An engine built from a spec; errors of the construction without a position name `file`.
std::shared_ptr<PyEngine> build(fuzzy::EngineSpec spec, const std::string& file,
                                const std::optional<std::string>& compat) {
  std::optional<fuzzy::Engine> engine;
  try {
    engine.emplace(std::move(spec));
  } catch (const fuzzy::Error& e) {
    throw e.at(fuzzy::SourceLocation{file, 0, 0, {}});
  }
  if (compat) {
    const std::vector<std::string> known{"fuzzylite", "octave", "exact"};
    if (std::find(known.begin(), known.end(), *compat) == known.end())
      throw py::value_error("unknown compat '" + *compat + "'" + fuzzy::suggest(*compat, known));
    engine = engine->emulating(fuzzy::parse_integration(*compat));
  }
  return std::make_shared<PyEngine>(std::move(*engine));
}

/// Runs a reader; its errors without a position name `file` (a file that cannot be opened).
template <class F>
fuzzy::EngineSpec read_naming(const std::string& file, F&& read) {
  try {
    return read();
  } catch (const fuzzy::Error& e) {
    throw e.at(fuzzy::SourceLocation{file, 0, 0, {}});
  }
}

fuzzy::EngineSpec read_text(const std::string& text, std::string format, const std::string& file,
                            const fuzzy::ReadOptions& options) {
  std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!format.empty() && format.front() == '.') format.erase(0, 1);
  if (format == "ini") return fuzzy::read_ini(text, file);
  if (format == "json") return fuzzy::read_json(text, file);
  if (format == "xml") return fuzzy::read_xml(text, file);
  if (format == "fis") return fuzzy::read_fis(text, file, options);
  if (format == "fll") return fuzzy::read_fll(text, file);
  if (format == "fcl") return fuzzy::read_fcl(text, file);
  const std::vector<std::string> known{"ini", "json", "xml", "fis", "fll", "fcl"};
  throw py::value_error("unknown format '" + format + "'" + fuzzy::suggest(format, known));
}

// The namedtuple types fuzzytrack.Term and fuzzytrack.Variable (made in bind_engine, kept for the
// life of the interpreter).
py::handle term_type;
py::handle variable_type;

template <class Var>
py::tuple variables(const std::vector<Var>& vars) {
  py::tuple out(vars.size());
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Var& v = vars[i];
    py::tuple terms(v.terms.size());
    for (std::size_t k = 0; k < v.terms.size(); ++k) {
      const fuzzy::Term& t = v.terms[k];
      const auto* f = std::get_if<fuzzy::Function>(&t.mf);
      const std::vector<double> p = fuzzy::parameters(t.mf);
      terms[k] = term_type(t.display_name(), std::string(fuzzy::type_name(t.mf)),
                           py::tuple(py::cast(p)), f ? py::object(py::str(f->formula)) : py::object(py::none()));
    }
    out[i] = variable_type(v.display_name(), py::make_tuple(v.min, v.max), terms);
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string repr(const PyEngine& e) {
  const fuzzy::EngineSpec& s = e.spec();
  const auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  std::string r = "<fuzzytrack.Engine '" + s.name + "': " + count(s.inputs.size(), "input") + " (" +
                  joined(display_names(s.inputs)) + "), " + count(s.outputs.size(), "output") + " (" +
                  joined(display_names(s.outputs)) + "), " + count(s.rules.size(), "rule");
  if (!s.sources.empty()) r += ", from " + s.sources.front();
  return r + ">";
}

/// e(**named): one row by name.
py::dict call(PyEngine& e, const py::kwargs& named) {
  const fuzzy::EngineSpec& spec = e.spec();
  std::vector<double> in(spec.inputs.size(), std::nan(""));
  std::vector<bool> given(in.size(), false);
  for (const auto& [key, value] : named) {
    const std::string name = py::cast<std::string>(key);
    const std::size_t i = variable_index(spec, name, false);
    if (given[i])
      throw py::type_error("input '" + spec.inputs[i].display_name() + "' given twice ('" + spec.inputs[i].name +
                           "' and '" + spec.inputs[i].label + "' are the same input)");
    const double v = PyFloat_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw py::type_error("input '" + name + "': expected a number, got " +
                           std::string(py::str(py::type::of(value).attr("__name__"))));
    }
    in[i] = v;
    given[i] = true;
  }
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!given[i]) {
      throw fuzzy::Error("missing value for input '" + spec.inputs[i].display_name() + "' of engine '" + spec.name +
                         "' (give " + joined(display_names(spec.inputs)) + ")");
    }
  }
  std::vector<double> out(spec.outputs.size());
  if (e.stateful()) {
    const py::gil_scoped_release released;
    PyEngine::Lease lease(e);
    e.engine().evaluate(in, out, lease.workspace());
  } else {
    PyEngine::Lease lease(e);
    e.engine().evaluate(in, out, lease.workspace());
  }
  py::dict result;
  for (std::size_t o = 0; o < out.size(); ++o) result[py::str(spec.outputs[o].display_name())] = out[o];
  return result;
}

std::vector<std::string> rule_texts(const fuzzy::EngineSpec& spec) {
  const auto inputs = fuzzy::displayed(spec.inputs);
  const auto outputs = fuzzy::displayed(spec.outputs);
  std::vector<std::string> texts;
  for (const fuzzy::Rule& r : spec.rules) texts.push_back(r.text.empty() ? fuzzy::to_string(r, inputs, outputs) : r.text);
  return texts;
}

}  // namespace

void bind_engine(py::module_& m) {
  py::options options;  // the docstrings begin with their Python signatures
  options.disable_function_signatures();
  const py::object namedtuple = py::module_::import("collections").attr("namedtuple");
  py::object term = namedtuple("Term", py::make_tuple("name", "type", "parameters", "formula"));
  term.attr("__module__") = "fuzzytrack";
  term.attr("__doc__") =
      "A term of a variable: name (as the file spells it), type (the long name: 'triangle', "
      "'gaussian', ...), parameters (a tuple of floats in the order of docs/membership-functions.md; "
      "points are flattened x0, y0, x1, y1, ...), formula (the text of a 'function' term, else None).";
  py::object variable = namedtuple("Variable", py::make_tuple("name", "range", "terms"));
  variable.attr("__module__") = "fuzzytrack";
  variable.attr("__doc__") =
      "An input or output variable: name (as the file spells it), range (min, max), terms (a tuple of "
      "Term).";
  m.attr("Term") = term;
  m.attr("Variable") = variable;
  term_type = term.release();
  variable_type = variable.release();

  py::class_<PyEngine, std::shared_ptr<PyEngine>> cls(m, "Engine", R"doc(
An immutable, validated fuzzy engine (fuzzy::Engine), made by load(), loads() or Engine.from_spec().

Evaluation is exact by default: the centroid (and bisector) of the aggregated output set is
computed in closed form where the set is piecewise polynomial, adaptively to 1e-12 relative
otherwise (docs/defuzzification.md); load(path, compat='fuzzylite' | 'octave') computes as those
programs do instead.

Thread safety: any number of Python threads may call one Engine; evaluate() releases the GIL for
batches. See docs/python.md.)doc");
  cls.attr("__module__") = "fuzzytrack";  // the public name, fuzzytrack.Engine
  cls.def(py::init([](const py::args&, const py::kwargs&) -> std::shared_ptr<PyEngine> {
            throw py::type_error("an Engine is made by fuzzytrack.load(path), loads(text, format) or "
                                 "Engine.from_spec(dict)");
          }),
          "Engine(...) raises TypeError: use fuzzytrack.load, loads or Engine.from_spec.");
  cls.def_property_readonly(
         "name", [](const PyEngine& e) { return e.spec().name; }, "The engine's name (from its file).")
      .def_property_readonly(
          "inputs", [](const PyEngine& e) { return variables(e.spec().inputs); },
          "The input variables in column order of evaluate(): a tuple of Variable(name, range, terms).")
      .def_property_readonly(
          "outputs", [](const PyEngine& e) { return variables(e.spec().outputs); },
          "The output variables in column order of evaluate()'s result: a tuple of Variable.")
      .def_property_readonly(
          "rules", [](const PyEngine& e) { return rule_texts(e.spec()); },
          "The rules as their file wrote them (a table's cells as 'if ... then ...'), in order.")
      .def_property_readonly(
          "stateful", &PyEngine::stateful,
          "True when an output has lock_previous (or a term is a Function, which may read outputs): "
          "then the engine carries its outputs' previous values from call to call (see reset()).")
      .def("reset", &PyEngine::reset,
           "reset() -> None\n\nForgets the previous values a stateful engine carries (nothing for a stateless engine).")
      .def("__repr__", &repr, "__repr__() -> str")
      .def("__call__", &call, R"doc(__call__(**inputs) -> dict[str, float]

Evaluates one point given by name: e(e=0.0, de=0.0) -> {'kp': 0.666...}.

Names are the inputs' names as the file spells them (or their identifiers: a .fis 'Food-Quality'
is also Food__Quality); pass others through a dict: e(**{'Food-Quality': 3}). Every input must be
given. Returns a dict of output name -> float. An input that is NaN (or outside its range with
out_of_range = error) gives NaN outputs, as evaluate(errors='nan').

Raises fuzzytrack.Error for an unknown or missing name (with a suggestion), TypeError for a value
that is not a number.)doc")
      .def(
          "save",
          [](const PyEngine& e, const std::string& path) { return fuzzy::write_any_engine(e.spec(), path); },
          py::arg("path"), R"doc(save(path) -> list[str]

Writes the engine to `path` in the format of its extension: .ini (the description and its rule
files NEXT TO IT: NAME.rules, or one file per rule block), .json and .xml (one self-contained
file), .fis, .fll, .fcl. Returns the list of paths written, the description first.

Raises fuzzytrack.Error for another extension, for what the format cannot express (e.g. several
rule blocks in a .fis) and when a file cannot be written.)doc");

  m.def(
      "load",
      [](const std::string& path, const std::optional<std::string>& compat) {
        return build(read_naming(path, [&] { return fuzzy::read_any_engine(path, fuzzy::ReadOptions{compat.value_or(""), ""}); }), path, compat);
      },
      py::arg("path"), py::arg("compat") = py::none(), R"doc(load(path, compat=None) -> Engine

Reads an engine file of any format the fuzzy program reads, by extension: .ini, .json, .xml
(docs/engine-files.md), .fis (MATLAB / Octave), .fll (fuzzylite), .fcl (IEC 61131-7).

compat: None (compute as the file says: exact by default), 'fuzzylite' or 'octave' (compute as
that program would if it read this engine, as `fuzzy eval --compat`: its sampling, tolerances,
Sugeno averaging, conclusion hedges and out-of-range rule), or 'exact'. The reader gets it too:
a .fis is read as MATLAB documents it by default, as Octave's toolkit reads it under 'octave'.

Raises fuzzytrack.Error with e.file, e.line, e.column pointing into the file (or its rule file);
e.file is the path when the file cannot be read.)doc");
  m.def(
      "loads",
      [](const std::string& text, const std::string& format, const std::optional<std::string>& compat,
         const std::string& file) {
        return build(read_naming(file, [&] { return read_text(text, format, file, fuzzy::ReadOptions{compat.value_or(""), ""}); }), file, compat);
      },
      py::arg("text"), py::arg("format"), py::arg("compat") = py::none(), py::arg("file") = "<string>", R"doc(loads(text, format, compat=None, file='<string>') -> Engine

Reads an engine from text: format is 'ini', 'json', 'xml', 'fis', 'fll' or 'fcl'.

file names the text in errors (e.file; '<string>' by default) and gives the engine's name when the
text has none (its stem) and the folder that rule files named in it (rules = kp.rules) are read
from (the current directory by default). compat as in load().)doc");
}

}  // namespace fuzzytrack_python
