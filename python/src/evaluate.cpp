// Engine.evaluate: NumPy arrays of points in, arrays of outputs (and statuses) out.
#include <pybind11/numpy.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/number.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

namespace {

// evaluate() calls whose x was not used in place (a list, another dtype or memory order): for the
// tests of the no-copy path (fuzzytrack._core._input_copies()).
std::atomic<std::size_t> input_copies{0};

// fuzzytrack.Status, the IntEnum of fuzzy::Status (made in bind_evaluate, kept for the life of the
// interpreter).
py::handle status_type;

/// Batches of at least this many rows are evaluated with the GIL released; a single row holds it,
/// since releasing and taking it back costs about as much as evaluating a row of a small engine.
constexpr std::size_t release_rows = 16;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string expected_shape(const fuzzy::EngineSpec& spec) {
  const std::string n = std::to_string(spec.inputs.size());
  std::string names;
  for (const auto& v : spec.inputs) names += (names.empty() ? "" : ", ") + v.display_name();
  return "(" + n + ",) for one point or (n, " + n + ") for n points (columns " + names + ")";
}

}  // namespace

Points points_of(const PyEngine& engine, py::handle x) {
  const fuzzy::EngineSpec& spec = engine.spec();
  const bool is_array = py::isinstance<py::array>(x);
  py::array a = is_array ? py::reinterpret_borrow<py::array>(x) : py::array::ensure(x);
  if (!a) {
    throw py::type_error("x: expected numbers of shape " + expected_shape(spec) + ", got a " +
                         std::string(py::str(py::type::of(x).attr("__name__"))) + " that NumPy cannot read as an array");
  }
  const char kind = a.dtype().kind();
  if (kind == 'c') throw py::type_error("x: complex values (dtype " + std::string(py::str(a.dtype())) + ") are not inputs");
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error("x: expected real numbers of shape " + expected_shape(spec) + ", got dtype " +
                         std::string(py::str(a.dtype())) + (is_array ? "" : " from a " + std::string(py::str(py::type::of(x).attr("__name__")))));
  }
  const auto ni = static_cast<py::ssize_t>(spec.inputs.size());
  const bool shape_ok = (a.ndim() == 1 && a.shape(0) == ni) || (a.ndim() == 2 && a.shape(1) == ni);
  if (!shape_ok) {
    std::string hint;
    if (a.ndim() == 1 && ni == 1) hint = " (for n points of a one-input engine use x.reshape(-1, 1))";
    throw py::value_error("x has shape " + shape_text(a) + ": expected " + expected_shape(spec) + hint);
  }
  Points p;
  p.single = a.ndim() == 1;
  p.rows = p.single ? 1 : static_cast<std::size_t>(a.shape(0));
  using api = py::detail::npy_api;
  constexpr int in_place = api::NPY_ARRAY_C_CONTIGUOUS_ | api::NPY_ARRAY_ALIGNED_;
  if (is_array && (py::detail::array_proxy(a.ptr())->flags & in_place) == in_place &&
      py::isinstance<py::array_t<double>>(a)) {  // native float64 (isinstance compares dtypes)
    p.values = static_cast<const double*>(a.data());
    p.data = std::move(a);
    return p;
  }
  using Float64 = py::array_t<double, py::array::c_style | py::array::forcecast | api::NPY_ARRAY_ALIGNED_>;
  Float64 converted = Float64::ensure(a);
  if (!converted) throw py::error_already_set();
  input_copies.fetch_add(1, std::memory_order_relaxed);
  p.values = converted.data();
  p.data = std::move(converted);
  return p;
}

py::object status_object(fuzzy::Status status) { return status_type(static_cast<int>(status)); }

namespace {

/// Why row `values` was refused: "input 'de' is nan" or "input 'e' = 1.5 is outside its range
/// [-1, 1] (out_of_range = error)".
std::string refusal(const fuzzy::EngineSpec& spec, const double* values, fuzzy::Status status) {
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    const fuzzy::InputVariable& v = spec.inputs[i];
    const double x = values[i];
    if (status == fuzzy::Status::nan_input && std::isnan(x)) return "input '" + v.display_name() + "' is nan";
    const bool error = v.out_of_range.value_or(spec.out_of_range) == fuzzy::OutOfRange::error;
    if (status == fuzzy::Status::out_of_range && error && (x < v.min || x > v.max)) {
      return "input '" + v.display_name() + "' = " + fuzzy::format_number(x) + " is outside its range [" +
             fuzzy::format_number(v.min) + ", " + fuzzy::format_number(v.max) + "] (out_of_range = error)";
    }
  }
  return "status " + std::to_string(static_cast<int>(status));
}

/// The threads evaluate_batch(in, out, threads) would use: 1 for a batch too small to gain.
unsigned effective_threads(int requested, std::size_t rows) {
  unsigned t = requested == 0 ? std::max(1u, std::thread::hardware_concurrency()) : static_cast<unsigned>(requested);
  t = std::min(t, 256u);
  return static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(1, rows / 2048)));
}

/// Evaluates the rows; writes each row's status when `status` is not null. Returns the number of
/// rows whose status is not ok. Called with the GIL released or held; touches no Python object.
std::size_t run(PyEngine& e, const Points& p, double* out, std::int8_t* status, unsigned threads) {
  const fuzzy::Engine& engine = e.engine();
  const std::size_t ni = engine.input_count(), no = engine.output_count();
  if (threads > 1 && !e.stateful()) {
    const std::size_t bad = engine.evaluate_batch({p.values, p.rows * ni}, {out, p.rows * no}, threads);
    if (status == nullptr) return bad;
    std::fill(status, status + p.rows, std::int8_t{0});
    if (bad == 0) return 0;
    // Only a row with a NaN output can have been refused: evaluate those again for their status.
    PyEngine::Lease lease(e);
    std::vector<double> scratch(no);
    for (std::size_t r = 0; r < p.rows; ++r) {
      const double* o = out + r * no;
      if (std::none_of(o, o + no, [](double v) { return std::isnan(v); })) continue;
      status[r] = static_cast<std::int8_t>(engine.evaluate({p.values + r * ni, ni}, scratch, lease.workspace()));
    }
    return bad;
  }
  PyEngine::Lease lease(e);
  std::size_t bad = 0;
  for (std::size_t r = 0; r < p.rows; ++r) {
    const fuzzy::Status st = engine.evaluate({p.values + r * ni, ni}, {out + r * no, no}, lease.workspace());
    if (st != fuzzy::Status::ok) ++bad;
    if (status != nullptr) status[r] = static_cast<std::int8_t>(st);
  }
  return bad;
}

py::object evaluate(PyEngine& e, py::handle x, int threads, const std::string& errors, bool return_status) {
  if (errors != "nan" && errors != "raise")
    throw py::value_error("errors must be 'nan' or 'raise', got '" + errors + "'");
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: all cores), got " + std::to_string(threads));
  const Points p = points_of(e, x);
  const auto no = static_cast<py::ssize_t>(e.engine().output_count());
  const auto rows = static_cast<py::ssize_t>(p.rows);
  py::array_t<double> out = p.single ? py::array_t<double>(no) : py::array_t<double>({rows, no});
  const bool want_status = return_status || errors == "raise";
  py::array_t<std::int8_t> status;
  if (want_status) status = p.single ? py::array_t<std::int8_t>(std::vector<py::ssize_t>{}) : py::array_t<std::int8_t>(rows);
  std::int8_t* status_data = want_status ? status.mutable_data() : nullptr;
  double* out_data = out.mutable_data();
  const unsigned t = effective_threads(threads, p.rows);
  std::size_t bad = 0;
  if (p.rows >= release_rows || t > 1 || e.stateful()) {
    const py::gil_scoped_release released;
    bad = run(e, p, out_data, status_data, t);
  } else {
    bad = run(e, p, out_data, status_data, t);
  }
  if (errors == "raise" && bad > 0) {
    const std::size_t ni = e.engine().input_count();
    for (std::size_t r = 0; r < p.rows; ++r) {
      if (status_data[r] == 0) continue;
      const std::string why = refusal(e.spec(), p.values + r * ni, static_cast<fuzzy::Status>(status_data[r]));
      throw py::value_error((p.single ? std::string("x: ") : "row " + std::to_string(r) + " of x: ") + why +
                            (bad > 1 ? " (" + std::to_string(bad) + " rows refused)" : ""));
    }
  }
  if (return_status) return py::make_tuple(out, status);
  return out;
}

}  // namespace

void bind_evaluate(py::module_& m) {
  py::options options;  // the docstrings begin with their Python signatures
  options.disable_function_signatures();
  py::list codes;
  codes.append(py::make_tuple("OK", static_cast<int>(fuzzy::Status::ok)));
  codes.append(py::make_tuple("NAN_INPUT", static_cast<int>(fuzzy::Status::nan_input)));
  codes.append(py::make_tuple("OUT_OF_RANGE", static_cast<int>(fuzzy::Status::out_of_range)));
  py::object status = py::module_::import("enum").attr("IntEnum")("Status", codes, py::arg("module") = "fuzzytrack");
  status.attr("__doc__") =
      "The status of one evaluated point (fuzzy::Status): OK; NAN_INPUT (an input is NaN: every "
      "output is NaN); OUT_OF_RANGE (an input is outside its range and the engine's out_of_range is "
      "'error': every output is NaN).";
  m.attr("Status") = status;
  status_type = status.release();
  auto cls = py::reinterpret_borrow<py::class_<PyEngine, std::shared_ptr<PyEngine>>>(m.attr("Engine"));
  cls.def("evaluate", &evaluate, py::arg("x"), py::arg("threads") = 1, py::arg("errors") = "nan",
          py::arg("return_status") = false, R"doc(evaluate(x, threads=1, errors='nan', return_status=False) -> numpy.ndarray | (numpy.ndarray, numpy.ndarray)

Evaluates the engine at one point or at n points.

x: numbers of shape (n_inputs,) (one point) or (n, n_inputs) (one point per row), columns in the
   order of Engine.inputs. Any real array-like: a list, a NumPy array of any integer or float
   dtype, C- or Fortran-ordered. A C-contiguous float64 array is read in place; anything else is
   converted once. (0, n_inputs) gives (0, n_outputs).
threads: 1 (default) evaluates in the calling thread; 0 uses every core, k uses up to k threads
   (a batch uses one thread per 2048 rows at most; results are identical whatever the count).
   The GIL is released while a batch (16 rows or more) is evaluated.
errors: 'nan' (default): a point with a NaN input, or outside its range when the engine's
   out_of_range is 'error' (Octave's rule, load(..., compat='octave')), gives NaN outputs.
   'raise': such a point raises ValueError naming its row and input.
return_status: also return the statuses (int8 array of shape (n,), or () for one point):
   fuzzytrack.Status.OK (0), NAN_INPUT (1), OUT_OF_RANGE (2).

Returns float64 outputs of shape (n_outputs,) or (n, n_outputs), in the order of Engine.outputs;
with return_status, the tuple (outputs, statuses).

The defuzzified value is exact: the centroid is computed in closed form on the aggregated set
(piecewise polynomial for piecewise-linear terms and min/product implication), or by adaptive
Gauss-Kronrod integration to 1e-12 relative otherwise; no sampling of the output range (unless the
engine was loaded with compat='fuzzylite' or 'octave'). A stateful engine (Engine.stateful)
evaluates rows in order, carrying its outputs' previous values from row to row and from call to
call.

Raises TypeError for values that are not real numbers (None, strings, complex, bool), ValueError
for another shape.)doc");
  m.def(
      "_input_copies", [] { return input_copies.load(); },
      "_input_copies() -> int\n\nHow many evaluate() calls converted their x instead of reading it in place (for the tests).");
}

}  // namespace fuzzytrack_python
