#include "robot/tuning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fuzzy/io/file.hpp>
#include <fuzzy/io/ini.hpp>
#include <limits>
#include <nlopt.hpp>

#include "robot/detail/ensemble_reader.hpp"
#include "robot/detail/ini_reader.hpp"
#include "robot/error.hpp"

namespace robot {

namespace fs = std::filesystem;

double Objective::operator()(std::span<const Metrics> runs) const noexcept {
  if (runs.empty()) return 1e9;
  double iae = 0.0, tv = 0.0;
  for (const auto& m : runs) {  // in index order: the same sum whatever the thread count
    iae += m.IAE_p;
    tv += m.TV_w;
  }
  const double n = static_cast<double>(runs.size());
  const double j = iae / n + lambda * (tv / n);
  return std::isfinite(j) ? j : 1e9;
}

std::string exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

const char* gain_names[3] = {"kp", "ki", "kd"};

// The scenario number a parameter stands for.
double& field(Scenario& s, const std::string& section, const std::string& key) {
  for (std::size_t c = 0; c < 3; ++c) {
    const std::string ch(channel_names[c]);
    if (section == "pid " + ch) {
      PidChannelConfig& p = s.pid.channels[c];
      if (key == "gp") return p.gp;
      if (key == "gi") return p.gi;
      if (key == "gd") return p.gd;
      if (key == "e_max") return p.e_max;
      if (key == "de_max") return p.de_max;
    }
    if (section == "flc " + ch) {
      FlcChannelConfig& f = s.flc.channels[c];
      if (key == "gain") return f.gain;
      if (key == "e_max") return f.e_max;
      if (key == "de_max") return f.de_max;
    }
  }
  if (section == "kanayama") {
    if (key == "kx") return s.kanayama.kx;
    if (key == "ky") return s.kanayama.ky;
    if (key == "ktheta") return s.kanayama.ktheta;
  }
  if (section == "samson") {
    if (key == "zeta") return s.samson.zeta;
    if (key == "g") return s.samson.g;
  }
  throw ConfigError("no tunable number [" + section + "] " + key);
}

std::size_t gain_output(const fuzzy::Engine& e, const char* name) {
  const auto& outs = e.spec().outputs;
  for (std::size_t i = 0; i < outs.size(); ++i)
    if (outs[i].name == name) return i;
  if (outs.size() == 1) return 0;
  throw ConfigError("engine '" + e.spec().name + "' has no output '" + name + "'");
}

// Peaks of an output whose terms are triangles forming a partition (term j's feet on the peaks of
// its neighbours, the outer feet mirrored); empty when they are not.
std::vector<double> partition_peaks(const fuzzy::OutputVariable& out) {
  std::vector<double> peaks;
  for (const auto& t : out.terms) {
    const auto* tri = std::get_if<fuzzy::Triangle>(&t.mf);
    if (!tri) return {};
    peaks.push_back(tri->b);
  }
  if (peaks.size() < 3 || !std::is_sorted(peaks.begin(), peaks.end())) return {};
  const std::size_t n = peaks.size();
  for (std::size_t j = 0; j < n; ++j) {
    const auto& tri = std::get<fuzzy::Triangle>(out.terms[j].mf);
    const double left = j > 0 ? peaks[j - 1] : 2 * peaks[0] - peaks[1];
    const double right = j + 1 < n ? peaks[j + 1] : 2 * peaks[n - 1] - peaks[n - 2];
    if (std::abs(tri.a - left) > 1e-9 || std::abs(tri.c - right) > 1e-9) return {};
  }
  return peaks;
}

const fs::path& shared_engine_file(const Experiment& ex, std::size_t g) {
  const auto& files = ex.scenario().fpid_engines;
  if (files[0][g] != files[1][g] || files[0][g] != files[2][g])
    throw ConfigError(std::string("tune_terms needs the same ") + gain_names[g] +
                      " rule file in all three channels");
  return files[0][g];
}

}  // namespace

std::vector<TunedParameter> tunable_parameters(const Experiment& ex, std::string_view controller,
                                               const TuningSettings& settings) {
  Scenario s = ex.scenario();
  std::vector<std::pair<std::string, std::string>> keys;
  if (controller == "pid" || controller == "fpid") {
    for (const auto& ch : channel_names)
      for (const char* k : {"gp", "gi", "gd"}) keys.emplace_back("pid " + std::string(ch), k);
    if (controller == "fpid")
      for (const auto& ch : channel_names)
        for (const char* k : {"e_max", "de_max"}) keys.emplace_back("pid " + std::string(ch), k);
  } else if (controller == "flc") {
    for (const auto& ch : channel_names)
      for (const char* k : {"gain", "e_max", "de_max"}) keys.emplace_back("flc " + std::string(ch), k);
  } else if (controller == "kanayama") {
    for (const char* k : {"kx", "ky", "ktheta"}) keys.emplace_back("kanayama", k);
  } else if (controller == "samson") {
    for (const char* k : {"zeta", "g"}) keys.emplace_back("samson", k);
  } else {
    throw ConfigError("unknown controller '" + std::string(controller) + "'");
  }
  if (!(settings.range > 1.0)) throw ConfigError("the search range must be > 1");
  std::vector<TunedParameter> out;
  for (const auto& [section, key] : keys) {
    TunedParameter p;
    p.name = section + "." + key;
    p.section = section;
    p.key = key;
    p.start = p.value = field(s, section, key);
    if (!(p.start > 0.0))
      throw ConfigError("[" + section + "] " + key + " is " + exact(p.start) +
                        ": a gain searched on a log scale must start above 0");
    p.lower = p.start / settings.range;
    p.upper = p.start * settings.range;
    out.push_back(p);
  }
  if (controller == "fpid" && settings.tune_terms) {
    for (std::size_t g = 0; g < 3; ++g) {
      const fuzzy::Engine& e = ex.engine(shared_engine_file(ex, g));
      const auto& o = e.spec().outputs[gain_output(e, gain_names[g])];
      const std::vector<double> peaks = partition_peaks(o);
      if (peaks.empty())
        throw ConfigError("tune_terms: the output terms of " + shared_engine_file(ex, g).string() +
                          " are not a partition of triangles");
      for (std::size_t j = 1; j + 1 < peaks.size();
           ++j) {  // interior peaks; each stays between its neighbours
        TunedParameter p;
        p.name = std::string(gain_names[g]) + "." + o.terms[j].name;
        p.section = gain_names[g];
        p.key = o.terms[j].name;
        p.term = true;
        p.start = p.value = peaks[j];
        p.lower = peaks[j] - 0.45 * (peaks[j] - peaks[j - 1]);
        p.upper = peaks[j] + 0.45 * (peaks[j + 1] - peaks[j]);
        out.push_back(p);
      }
    }
  }
  return out;
}

Scenario apply_parameters(Scenario s, const std::vector<TunedParameter>& params) {
  for (const auto& p : params)
    if (!p.term) field(s, p.section, p.key) = p.value;
  return s;
}

std::map<fs::path, fuzzy::Engine> tuned_engines(const Experiment& ex,
                                                const std::vector<TunedParameter>& params) {
  std::map<fs::path, fuzzy::Engine> out;
  for (std::size_t g = 0; g < 3; ++g) {
    bool any = false;
    for (const auto& p : params) any = any || (p.term && p.section == gain_names[g]);
    if (!any) continue;
    const fs::path& file = shared_engine_file(ex, g);
    const fuzzy::Engine& e = ex.engine(file);
    fuzzy::EngineSpec spec = e.spec();
    auto& o = spec.outputs[gain_output(e, gain_names[g])];
    std::vector<double> peaks = partition_peaks(o);
    for (const auto& p : params)
      if (p.term && p.section == gain_names[g])
        for (std::size_t j = 0; j < o.terms.size(); ++j)
          if (o.terms[j].name == p.key) peaks[j] = p.value;
    const std::size_t n = peaks.size();
    for (std::size_t j = 0; j < n; ++j) {
      const double left = j > 0 ? peaks[j - 1] : 2 * peaks[0] - peaks[1];
      const double right = j + 1 < n ? peaks[j + 1] : 2 * peaks[n - 1] - peaks[n - 2];
      o.terms[j].mf = fuzzy::Triangle{left, peaks[j], right};
    }
    out.emplace(file, fuzzy::Engine(std::move(spec)));
  }
  return out;
}

double evaluate_objective(const Experiment& ex, std::string_view controller,
                          const std::vector<TunedParameter>& params,
                          const std::vector<EnsembleMember>& members, const std::string& case_name,
                          const Objective& objective, const EnsembleOptions& options) {
  Scenario s = apply_parameters(ex.scenario(), params);
  const std::vector<std::string> names{std::string(controller)};
  auto engines = tuned_engines(ex, params);
  if (engines.empty()) return objective(run_ensemble(ex, s, names, members, case_name, options).runs);
  std::map<fs::path, fuzzy::Engine> all = ex.engines();
  for (auto& [p, e] : engines) all.insert_or_assign(p, e);
  s.controllers = names;
  const Experiment edited(s, std::move(all));
  return objective(run_ensemble(edited, s, names, members, case_name, options).runs);
}

namespace {

// NLopt's return code in words, for the summary and tuning.json. No stage sets a tolerance or a
// stop value, so the stops seen in practice are the budget and the method's own convergence.
const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached (J changed less than the tolerance)";
    case nlopt::XTOL_REACHED:
      return "xtol reached (the parameters moved less than the tolerance)";
    case nlopt::MAXEVAL_REACHED:
      return "max evaluations reached";
    case nlopt::MAXTIME_REACHED:
      return "max time reached";
    default:
      return "failure";
  }
}

struct Search {
  const Experiment* ex;
  std::string controller;
  std::vector<TunedParameter> params;
  std::vector<EnsembleMember> members;
  std::string case_name;
  Objective objective;
  EnsembleOptions options;
  TuningProgress progress;
  unsigned budget = 0, evaluations = 0;
  unsigned stage_end = 0;  // the current stage stops here (some NLopt methods overrun maxeval)
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;

  void set(const std::vector<double>& x) {
    for (std::size_t i = 0; i < params.size(); ++i)
      params[i].value = params[i].term ? x[i] : params[i].start * std::exp(x[i]);
  }
  double operator()(const std::vector<double>& x) {
    if (evaluations >= stage_end) throw nlopt::forced_stop();  // the budget is strict
    set(x);
    const double j = evaluate_objective(*ex, controller, params, members, case_name, objective, options);
    ++evaluations;
    if (j < best) {
      best = j;
      best_x = x;
    }
    if (progress) progress(evaluations, budget, best);
    return j;
  }
  static double call(const std::vector<double>& x, std::vector<double>& /*grad*/, void* self) {
    return (*static_cast<Search*>(self))(x);
  }
};

std::string run_stage(Search& s, const std::string& algorithm, unsigned evaluations, std::vector<double> x,
                      const std::vector<double>& lb, const std::vector<double>& ub) {
  if (evaluations == 0) return "skipped (no budget)";
  s.stage_end = s.evaluations + evaluations;
  nlopt::opt opt(algorithm.c_str(), static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(&Search::call, &s);
  opt.set_maxeval(static_cast<int>(evaluations));
  double f = 0.0;
  try {
    return result_name(opt.optimize(x, f));
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff limited (no further progress in floating point)";
  } catch (const nlopt::forced_stop&) {
    return "max evaluations reached (stopped at the budget)";
  }
}

}  // namespace

TuningResult tune(const Experiment& ex, const TuningFile& file, std::string_view controller,
                  const EnsembleOptions& options, const TuningProgress& progress) {
  const TuningSettings& st = file.settings;
  for (const auto* a : {&st.global_algorithm, &st.local_algorithm})
    if (nlopt_algorithm_from_string(a->c_str()) < 0) throw ConfigError("unknown NLopt algorithm " + *a);
  Search s;
  s.ex = &ex;
  s.controller = std::string(controller);
  s.params = tunable_parameters(ex, controller, st);
  s.members = expand(file.training, ex.scenario());
  s.case_name = file.training.case_name;
  s.objective = st.objective;
  s.options = options;
  s.progress = progress;
  s.budget = 1 + st.global_evaluations + st.local_evaluations;

  const std::size_t n = s.params.size();
  std::vector<double> x0(n), lb(n), ub(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = s.params[i];
    x0[i] = p.term ? p.start : 0.0;
    lb[i] = p.term ? p.lower : -std::log(st.range);
    ub[i] = p.term ? p.upper : std::log(st.range);
  }
  TuningResult r;
  r.controller = s.controller;
  s.stage_end = 1;
  r.start_objective = s(x0);
  nlopt::srand(st.seed);
  r.global_result = run_stage(s, st.global_algorithm, st.global_evaluations, x0, lb, ub);
  r.global_objective = s.best;
  r.global_used = s.evaluations - 1;
  r.local_result = run_stage(s, st.local_algorithm, st.local_evaluations, s.best_x, lb, ub);
  r.local_used = s.evaluations - 1 - r.global_used;
  s.set(s.best_x);
  r.parameters = s.params;
  r.tuned_objective = s.best;
  r.evaluations = s.evaluations;
  return r;
}

TuningSettings with_budget(TuningSettings st, unsigned evaluations) {
  const unsigned rest = evaluations > 0 ? evaluations - 1 : 0;
  const unsigned long long both = std::uint64_t{st.global_evaluations} + st.local_evaluations;
  const auto global =
      both == 0 ? rest
                : static_cast<unsigned>((std::uint64_t{rest} * st.global_evaluations + both / 2) / both);
  st.global_evaluations = global;
  st.local_evaluations = rest - global;
  return st;
}

// ---- files ---------------------------------------------------------------------------------------

namespace {

// Where [section] and its "key = value" are in INI text, as fuzzy::ini read it (0 = absent).
struct Found {
  std::vector<std::string> lines;
  int section_line = 0;  ///< the header
  int last_line = 0;     ///< the section's last key, else its header
  int entry_line = 0;
  std::string value;     ///< the entry's value, comment stripped
};

Found find_entry(const std::string& text, const std::string& section, const std::string& key) {
  fuzzy::ini::Document doc = detail::parse_ini(text, "<text>");
  Found f;
  if (const fuzzy::ini::Section* s = doc.find(section)) {
    f.section_line = s->line;
    f.last_line = s->entries.empty() ? s->line : s->entries.back().line;
    for (const auto& e : s->entries)
      if (e.key == key) {
        f.entry_line = e.line;
        f.value = e.value;
      }
  }
  f.lines = std::move(doc.lines);
  return f;
}

// The value of [section] key in INI text (comment stripped), or "".
std::string ini_value(const std::string& text, const std::string& section, const std::string& key) {
  return find_entry(text, section, key).value;
}

void write_file(const fs::path& p, const std::string& text) {
  as_config_error([&] { fuzzy::write_text_file(p, text); });
}

void make_directory(const fs::path& dir) {
  as_config_error([&] { fuzzy::make_output_directory(dir); });
}

// How a file written into `dir` names `target`: relative when the target is inside `dir` (it moves
// with the folder), else absolute (the folder can be moved or zipped without breaking the path, and
// two runs into different folders write the same text).
std::string path_from(const fs::path& target, const fs::path& dir) {
  const fs::path t = fs::weakly_canonical(fs::absolute(target));
  const fs::path rel = fs::relative(t, fs::weakly_canonical(fs::absolute(dir)));
  const bool inside = !rel.empty() && *rel.begin() != "..";
  return inside ? rel.generic_string() : t.generic_string();
}

}  // namespace

std::string set_ini_value(const std::string& text, const std::string& section, const std::string& key,
                          const std::string& value) {
  Found f = find_entry(text, section, key);
  std::vector<std::string>& lines = f.lines;
  if (text.empty() || text.back() == '\n') lines.pop_back();  // the empty "line" after the last '\n'
  const std::string line = key + " = " + value;
  if (f.entry_line > 0) {
    lines[static_cast<std::size_t>(f.entry_line - 1)] = line;
  } else if (f.section_line > 0) {  // after the section's last key, else after its header
    lines.insert(lines.begin() + f.last_line, line);
  } else {
    if (!lines.empty() && !detail::trim(lines.back()).empty()) lines.emplace_back();
    lines.push_back("[" + section + "]");
    lines.push_back(line);
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

fs::path write_tuned(const TuningResult& result, const TuningFile& file, const Experiment& ex,
                     const fs::path& out) {
  make_directory(out);
  const Scenario& sc = ex.scenario();
  std::string text = detail::read_text(file.scenario, "scenario");
  const fs::path src_dir = file.scenario.parent_path();
  text = "; Written by `tune` (docs/robustness.md): " + sc.name + " with the " + result.controller +
         " parameters tuned\n; on the training ensemble of " + file.file.filename().string() +
         " (J = mean IAE_p + " + exact(file.settings.objective.lambda) +
         " * mean TV_w: " + exact(result.start_objective) + " -> " + exact(result.tuned_objective) + ").\n" +
         text;
  text = set_ini_value(text, "scenario", "name", sc.name + "_tuned_" + result.controller);
  text = set_ini_value(text, "scenario", "controllers", result.controller);
  for (const auto& p : result.parameters)
    if (!p.term) text = set_ini_value(text, p.section, p.key, exact(p.value));

  // every file path of the original, as seen from the new location (the keys a scenario may hold)
  std::vector<std::pair<std::string, std::string>> path_keys{{"trajectory", "file"}, {"flc", "engine"}};
  for (const char* sec : {"fpid", "fpid x", "fpid y", "fpid phi"})
    for (const char* g : gain_names) path_keys.emplace_back(sec, g);
  for (const auto& [sec, key] : path_keys)
    if (const std::string w = ini_value(text, sec, key); !w.empty()) {
      const fs::path p = fs::path(w).is_relative() ? src_dir / w : fs::path(w);
      text = set_ini_value(text, sec, key, path_from(p, out));
    }
  if (result.controller == "flc")
    text = set_ini_value(text, "flc", "engine", path_from(sc.flc_engine, out));
  if (result.controller == "fpid") {
    const auto engines = tuned_engines(ex, result.parameters);
    for (std::size_t g = 0; g < 3; ++g) {
      // a tuned engine: the original description with the output terms rewritten, its rules copied
      std::string engine_path;
      const fs::path& original = sc.fpid_engines[0][g];
      if (auto e = engines.find(original); e != engines.end()) {
        make_directory(out / "rules");
        std::string desc = detail::read_text(original, "engine");
        const auto& o = e->second.spec().outputs[gain_output(e->second, gain_names[g])];
        for (const auto& t : o.terms) {
          const auto& tri = std::get<fuzzy::Triangle>(t.mf);
          desc = set_ini_value(desc, "output " + o.name, "term " + t.name,
                               "triangle " + exact(tri.a) + " " + exact(tri.b) + " " + exact(tri.c));
        }
        if (const std::string rules = ini_value(desc, "engine", "rules"); !rules.empty()) {
          const fs::path rp =
              fs::path(rules).is_relative() ? original.parent_path() / rules : fs::path(rules);
          const std::string copy = result.controller + "_" + rp.filename().string();
          write_file(out / "rules" / copy, detail::read_text(rp, "rule"));
          desc = set_ini_value(desc, "engine", "rules", copy);
        }
        const std::string name = result.controller + "_" + gain_names[g] + ".ini";
        write_file(out / "rules" / name, "; Written by `tune`: " + original.filename().string() +
                                             " with tuned output-term peaks.\n" + desc);
        engine_path = "rules/" + name;
      }
      for (std::size_t c = 0; c < 3; ++c) {
        const std::string path = engine_path.empty() ? path_from(sc.fpid_engines[c][g], out) : engine_path;
        if (c == 0) text = set_ini_value(text, "fpid", gain_names[g], path);
        text = set_ini_value(text, "fpid " + std::string(channel_names[c]), gain_names[g], path);
      }
    }
  }
  fs::path target = out / ("tuned_" + result.controller + ".ini");
  write_file(target, text);
  return target;
}

TuningFile parse_tuning_file(std::string_view text, const fs::path& file) {
  detail::Reader r(text, file);
  TuningFile f;
  f.file = file;
  const std::string s = "tuning";
  if (!r.has_section(s)) throw ConfigError("a tuning file needs a section [tuning]", r.where(0, 0));
  const Scenario sc = detail::read_scenario_key(r, s, f.scenario);
  f.controllers = detail::read_controllers(r, s, sc);
  TuningSettings& st = f.settings;
  st.objective.lambda = r.non_negative(s, "lambda", st.objective.lambda);
  st.global_algorithm = r.text(s, "global", st.global_algorithm);
  st.local_algorithm = r.text(s, "local", st.local_algorithm);
  auto check_algorithm = [&](const char* key, const std::string& name, const char* prefix) {
    if (nlopt_algorithm_from_string(name.c_str()) < 0 || name.rfind(prefix, 0) != 0)
      r.fail(s, key,
             "expected a derivative-free NLopt algorithm named " + std::string(prefix) +
                 "... (e.g. GN_CRS2_LM, GN_DIRECT_L, GN_ISRES; LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD), found '" +
                 name + "'");
  };
  check_algorithm("global", st.global_algorithm, "GN_");
  check_algorithm("local", st.local_algorithm, "LN_");
  st.global_evaluations =
      static_cast<unsigned>(r.integer(s, "global_evaluations", st.global_evaluations, 0, 10'000'000));
  st.local_evaluations =
      static_cast<unsigned>(r.integer(s, "local_evaluations", st.local_evaluations, 0, 10'000'000));
  st.range = r.number(s, "range", st.range);
  if (!(st.range > 1.0)) r.fail(s, "range", "expected a factor > 1, found " + detail::Reader::show(st.range));
  st.seed = static_cast<unsigned>(r.integer(s, "seed", st.seed, 0, 4294967295LL));
  const std::string terms = r.text(s, "tune_terms", "false");
  if (terms == "true" || terms == "yes" || terms == "1")
    st.tune_terms = true;
  else if (terms == "false" || terms == "no" || terms == "0")
    st.tune_terms = false;
  else
    r.fail(s, "tune_terms", "expected true or false, found '" + terms + "'");

  for (const char* sec : {"training", "validation"})
    if (!r.has_section(sec))
      throw ConfigError("a tuning file needs a section [" + std::string(sec) + "] (ensemble keys)",
                        r.where(0, 0));
  f.training = detail::read_ensemble_spec(r, "training", sc);
  f.validation = detail::read_ensemble_spec(r, "validation", sc);
  // validation seeds never used in training (same random case)
  const auto* tc = sc.find_case(f.training.case_name);
  if (f.training.case_name == f.validation.case_name && is_random(tc->disturbance)) {
    const unsigned long long a0 = f.training.first_seed, a1 = a0 + f.training.seeds;
    const unsigned long long b0 = f.validation.first_seed, b1 = b0 + f.validation.seeds;
    if (a0 < b1 && b0 < a1)
      r.fail("validation", r.has("validation", "first_seed") ? "first_seed" : "seeds",
             "the validation seeds " + std::to_string(b0) + ".." + std::to_string(b1 - 1) +
                 " overlap the training seeds " + std::to_string(a0) + ".." + std::to_string(a1 - 1));
  }
  r.check_unknown();
  // every controller's parameters must be tunable (zero gains, term shapes) — checked by the caller
  // with the experiment; here only the names
  return f;
}

TuningFile load_tuning_file(const fs::path& file) {
  return parse_tuning_file(detail::read_text(file, "tuning"), file);
}

}  // namespace robot
