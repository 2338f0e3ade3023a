/// \file io/fis/reader.cpp
/// MATLAB / Octave .fis files (docs/formats-fis.md).
///
/// Reading happens in two passes. The first splits the text into sections ([System], [InputN],
/// [OutputN], [Rules]) of `key = value` entries and rule lines, recording where each starts, and
/// rejects binary data and malformed lines. The second interprets the sections in a fixed order
/// (system, inputs, outputs, rules), so that every diagnostic points at file:line:column.
///
/// Rule lines are index lists, `i1 i2 ..., o1 o2 ... (w) : c`, decoded as Octave's toolkit does
/// (get_mf_index_and_hedge.m): |code| = term index + hedge / 10 with hedge = round(100·frac) / 10,
/// a negative code adds NOT (applied after the hedge), 0 = the variable is not used. fuzzylite
/// writes `x is any` as 0.99.
#include "reading.hpp"
#include "sections.hpp"
#include "../point_term.hpp"
#include "../written_names.hpp"

namespace fuzzy {
namespace {

using namespace fis_format;  // NOLINT(google-build-using-namespace)

// ------------------------------------------------------------------------------------------------
// The reader

class Reader {
 public:
  Reader(std::string_view text, const std::string& file, Reading reading)
      : file_(file), lines_(split_lines(text)), reading_(reading) {}

  EngineSpec run() {
    sections_ = read_sections(file_, lines_);
    spec_.name = std::filesystem::path(file_).stem().string();  // unless [System] has a Name
    if (spec_.name.empty()) spec_.name = "engine";
    spec_.sources.push_back(file_);
    set_reading(spec_, reading_);
    read_system();
    read_variables();
    read_rules();
    return std::move(spec_);
  }

 private:
  // ---------------------------------------------------------------------------- positions, errors

  SourceLocation at(int line, int column) const { return position(file_, lines_, line, column); }
  Error error(int line, int column, const std::string& message) const {
    return Error(message, at(line, column));
  }
  Error error(const Entry& e, const std::string& message) const {
    return error(e.line, e.value_column, message);
  }
  /// A library error without a position (make_membership, validate, ...) put at a position.
  Error relocate(const Error& e, int line, int column, const std::string& prefix = {}) const {
    if (e.location() && e.location()->line > 0) return e;
    return error(line, column, prefix + e.message());
  }
  std::string_view line_of(int line) const { return lines_[static_cast<std::size_t>(line - 1)]; }

  // ---------------------------------------------------------------------------- values

  /// A quoted 'text' (or, as fuzzylite accepts, an unquoted word). Nothing may follow the quote.
  std::string string_value(const Entry& e) const {
    const std::string& v = e.value;
    if (v.empty()) throw error(e.line, e.value_column, "missing value for '" + e.key + "'");
    if (v.front() != '\'') return v;
    const std::size_t close = v.find('\'', 1);
    if (close == std::string::npos) {
      throw error(e.line, e.value_column + to_int(v.size()), "missing closing quote (')");
    }
    if (close + 1 != v.size()) {
      throw error(e.line, e.value_column + to_int(close + 1), "unexpected text after the quoted value");
    }
    return v.substr(1, close - 1);
  }

  int count_value(const Entry& e, int minimum) const {
    int n = 0;
    const std::string& v = e.value;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || ec != std::errc() || ptr != v.data() + v.size() || n < minimum) {
      throw error(e, e.key + " must be an integer >= " + std::to_string(minimum) + ", found '" + v + "'");
    }
    return n;
  }

  /// A number token at `column`. NaN is never allowed; infinities only where `allow_infinite`.
  double number_at(std::string_view token, int line, int column, bool allow_infinite,
                   const std::string& what) const {
    double v = 0.0;
    const lex::Number n = lex::decimal(token, v);
    if (n == lex::Number::ok) return v;
    if (n == lex::Number::out_of_range)
      throw error(line, column, what + ": " + out_of_range_message(token));
    if (lex::special_number(token, v) && std::isnan(v)) throw error(line, column, "NaN is not allowed as " + what);
    if (lex::special_number(token, v)) {
      if (allow_infinite) return v;
      throw error(line, column, what + " must be finite, found '" + std::string(token) + "'");
    }
    throw error(line, column, "expected a number for " + what + ", found '" + std::string(token) + "'");
  }

  Cursor cursor(const Entry& e) const {
    const std::string_view l = line_of(e.line);
    const auto start = static_cast<std::size_t>(e.value_column - 1);
    return Cursor{l, start, start + e.value.size()};
  }

  /// Numbers inside [ ... ], separated by white space or commas; the cursor stands on '['.
  struct Numbers {
    std::vector<double> values;
    std::vector<int> columns;
    int open_column = 0;
  };
  Numbers bracket_numbers(Cursor& c, int line, bool allow_infinite, const std::string& what) const {
    Numbers out;
    if (c.peek() != '[') throw error(line, c.column(), "expected '[' before the " + what);
    out.open_column = c.column();
    ++c.pos;
    for (;;) {
      while (c.pos < c.end && (is_space(c.line[c.pos]) || c.line[c.pos] == ',')) ++c.pos;
      if (c.pos >= c.end) throw error(line, c.column(), "missing ']' after the " + what);
      if (c.line[c.pos] == ']') {
        ++c.pos;
        return out;
      }
      const std::size_t start = c.pos;
      while (c.pos < c.end && !is_space(c.line[c.pos]) && c.line[c.pos] != ',' && c.line[c.pos] != ']') ++c.pos;
      const std::string_view token = c.line.substr(start, c.pos - start);
      const int col = to_int(start + 1);
      out.values.push_back(number_at(token, line, col, allow_infinite, what));
      out.columns.push_back(col);
    }
  }

  void expect_end(Cursor& c, int line) const {
    if (!c.at_end()) throw error(line, c.column(), "unexpected text '" + std::string(c.line.substr(c.pos, c.end - c.pos)) + "'");
  }

  /// The identifier a name of the file is known by in rules without quotes (its alias): the
  /// fis_name_to_identifier spelling, or for a name with other characters (spaces, dots, '*', '/',
  /// parentheses, non-ASCII letters) fis_name_alias's, made distinct from `taken`.
  static std::string identifier(const std::string& name, const std::vector<std::string>& taken) {
    return detail::distinct_alias(name, taken);  // written_names.hpp
  }

  // ---------------------------------------------------------------------------- [System]

  const Section* find_section(Section::Kind kind, int index = 0) const {
    for (const Section& s : sections_)
      if (s.kind == kind && s.index == index) return &s;
    return nullptr;
  }

  /// Entries of a section by key, checking unknown and duplicate keys.
  std::vector<const Entry*> keyed(const Section& s, const std::vector<std::string>& known,
                                  const std::string& section_name) const {
    std::vector<const Entry*> out(known.size(), nullptr);
    for (const Entry& e : s.entries) {
      if (e.key.size() > 2 && e.key.compare(0, 2, "MF") == 0 && is_digit(e.key[2])) continue;
      const auto it = std::find(known.begin(), known.end(), e.key);
      if (it == known.end()) {
        throw error(e.line, e.key_column, "unknown key '" + e.key + "' in [" + section_name + "]" + suggest(e.key, known));
      }
      const auto k = static_cast<std::size_t>(it - known.begin());
      if (out[k] != nullptr) {
        throw error(e.line, e.key_column,
                    "duplicate key '" + e.key + "' in [" + section_name + "] (first on line " +
                        std::to_string(out[k]->line) + ")");
      }
      out[k] = &e;
    }
    return out;
  }

  template <class Norm, std::size_t N, std::size_t A>
  std::optional<Norm> norm_value(const Entry* e, const names::Row<Norm> (&table)[N],
                                 const std::pair<std::string_view, Norm> (&aliases)[A], const char* kind,
                                 const char* other_kind, const std::vector<std::string>& other) const {
    if (e == nullptr) return std::nullopt;
    const std::string name = string_value(*e);
    if (name.empty()) return std::nullopt;  // fuzzylite writes '' for "none"
    if (const auto n = fis_norm(table, aliases, name)) return n;
    if (std::find(other.begin(), other.end(), name) != other.end()) {
      throw error(*e, e->key + " '" + name + "' is " + other_kind + ", but " + e->key + " needs " + kind);
    }
    throw error(*e, e->key + " '" + name + "' is not a known " + std::string(std::string_view(kind).substr(std::string_view(kind).find(' ') + 1)) +
                        " (custom MATLAB functions cannot be read)" + suggest(name, fis_names(table, aliases)));
  }

  void read_system() {
    const Section* sys = find_section(Section::Kind::system);
    if (sys == nullptr) {
      const int line = sections_.empty() ? 1 : sections_.front().line;
      throw error(line, 1, "missing section [System]");
    }
    static const std::vector<std::string> keys{"Name",      "Type",      "Version",   "NumInputs",
                                               "NumOutputs", "NumRules",  "AndMethod", "OrMethod",
                                               "ImpMethod", "AggMethod", "DefuzzMethod",
                                               "DisableStructuralChecks"};
    const auto v = keyed(*sys, keys, "System");
    for (const Entry& e : sys->entries) {
      if (e.key.rfind("MF", 0) == 0) throw error(e.line, e.key_column, "membership functions belong in [InputN] or [OutputN] sections");
    }
    system_ = sys;
    if (v[0] != nullptr) {
      spec_.name = string_value(*v[0]);
    }
    if (v[1] != nullptr) {
      type_ = string_value(*v[1]);
      static const std::vector<std::string> types{"mamdani", "sugeno", "hybrid", "tsukamoto"};
      if (std::find(types.begin(), types.end(), type_) == types.end()) {
        throw error(*v[1], "unknown Type '" + type_ + "'" + suggest(type_, types));
      }
    }
    if (v[2] != nullptr) number_at(v[2]->value, v[2]->line, v[2]->value_column, false, "Version");
    if (v[11] != nullptr) {
      // mamfis/sugfis (R2018b and later): whether MATLAB checks edits of the object; no effect on
      // what the file computes.
      const std::string d = lowercase(v[11]->value);
      if (d != "0" && d != "1" && d != "true" && d != "false")
        throw error(*v[11], "DisableStructuralChecks must be 0, 1, true or false, found '" + v[11]->value + "'");
    }
    num_inputs_ = v[3];
    num_outputs_ = v[4];
    num_rules_ = v[5];
    const std::vector<std::string> tnames = fis_names(names::tnorms, names::fis_tnorm_aliases);
    const std::vector<std::string> snames = fis_names(names::snorms, names::fis_snorm_aliases);
    and_ = v[6];
    imp_ = v[8];
    agg_ = v[9];
    if (auto t = norm_value<TNorm>(v[6], names::tnorms, names::fis_tnorm_aliases, "a t-norm", "an s-norm", snames)) {
      spec_.conjunction = *t;
      and_empty_ = false;
    }
    if (auto s = norm_value<SNorm>(v[7], names::snorms, names::fis_snorm_aliases, "an s-norm", "a t-norm", tnames)) {
      spec_.disjunction = *s;
      or_empty_ = false;
    }
    or_ = v[7];
    if (auto t = norm_value<TNorm>(v[8], names::tnorms, names::fis_tnorm_aliases, "a t-norm", "an s-norm", snames)) {
      spec_.implication = *t;
      imp_empty_ = false;
    }
    if (auto s = norm_value<SNorm>(v[9], names::snorms, names::fis_snorm_aliases, "an s-norm", "a t-norm", tnames)) {
      spec_.aggregation = *s;
      agg_empty_ = false;
    }
    if (v[10] != nullptr) {
      const std::string d = string_value(*v[10]);
      const auto found = names::find(names::defuzzifiers, &names::Row<Defuzzifier>::fis, d);
      if (!found) {
        throw error(*v[10], "unknown DefuzzMethod '" + d + "' (custom MATLAB functions cannot be read)" +
                                suggest(d, names::list(names::defuzzifiers, &names::Row<Defuzzifier>::fis)));
      }
      defuzzifier_ = *found;
    }
  }

  // ---------------------------------------------------------------------------- variables

  /// Where each term was defined, for the checks that need all variables (linear arity).
  struct TermSite {
    int line = 0;
    int column = 0;
  };

  void read_variables() {
    const int n_in = count_of(num_inputs_, Section::Kind::input, "NumInputs", "Input");
    for (int i = 1; i <= n_in; ++i) {
      InputVariable v;
      read_variable(*find_section(Section::Kind::input, i), v, false);
      spec_.inputs.push_back(std::move(v));
    }
    const int n_out = count_of(num_outputs_, Section::Kind::output, "NumOutputs", "Output");
    for (int i = 1; i <= n_out; ++i) {
      OutputVariable v;
      read_variable(*find_section(Section::Kind::output, i), v, true);
      spec_.outputs.push_back(std::move(v));
    }
    // Names must be unique across inputs and outputs (the rule language names them).
    std::vector<std::pair<std::string, const SourceLocation*>> seen;
    auto check = [&](const std::string& name, const SourceLocation& where) {
      for (const auto& [other, loc] : seen) {
        if (other == name) {
          throw Error("duplicate variable name '" + name + "' (first on line " +
                          std::to_string(loc->line) + ")",
                      where);
        }
      }
      seen.emplace_back(name, &where);
    };
    for (const InputVariable& v : spec_.inputs) check(v.display_name(), v.where);
    for (const OutputVariable& v : spec_.outputs) check(v.display_name(), v.where);
    // Sugeno linear terms: c_1 ... c_n c_0 over the n inputs.
    for (std::size_t o = 0; o < spec_.outputs.size(); ++o) {
      const OutputVariable& v = spec_.outputs[o];
      for (std::size_t t = 0; t < v.terms.size(); ++t) {
        if (const auto* lin = std::get_if<Linear>(&v.terms[t].mf)) {
          if (lin->coefficients.size() != spec_.inputs.size() + 1) {
            const TermSite& s = output_sites_[o][t];
            throw error(s.line, s.column,
                        "linear term '" + v.terms[t].display_name() + "' needs NumInputs + 1 = " +
                            std::to_string(spec_.inputs.size() + 1) + " coefficients, found " +
                            std::to_string(lin->coefficients.size()));
          }
        }
      }
    }
    // The outputs' defuzzifiers: one DefuzzMethod for all; fuzzylite's 'hybrid' systems mix
    // Mamdani outputs (DefuzzMethod) with Takagi-Sugeno ones (only constant, linear and function
    // terms: weighted average, or weighted sum when DefuzzMethod says so).
    for (OutputVariable& v : spec_.outputs) {
      v.defuzzifier = defuzzifier_;
      if (type_ == "hybrid" && sugeno_terms(v)) {
        v.defuzzifier = defuzzifier_ == Defuzzifier::weighted_sum ? Defuzzifier::weighted_sum
                                                                  : Defuzzifier::weighted_average;
      }
    }
    bool mamdani = false;
    for (const OutputVariable& v : spec_.outputs) {
      if (v.defuzzifier != Defuzzifier::weighted_average && v.defuzzifier != Defuzzifier::weighted_sum)
        mamdani = true;
    }
    if (mamdani && imp_empty_ && imp_ != nullptr)
      throw error(*imp_, "ImpMethod is empty, but the system has Mamdani outputs (write 'min' or 'prod')");
    if (mamdani && agg_empty_ && agg_ != nullptr)
      throw error(*agg_, "AggMethod is empty, but the system has Mamdani outputs (write 'max' or 'sum')");
  }

  static bool sugeno_terms(const OutputVariable& v) {
    return std::all_of(v.terms.begin(), v.terms.end(), [](const Term& t) {
      return std::holds_alternative<Singleton>(t.mf) || std::holds_alternative<Linear>(t.mf) ||
             std::holds_alternative<Function>(t.mf);
    });
  }

  /// NumInputs / NumOutputs against the [InputN] / [OutputN] sections.
  int count_of(const Entry* declared, Section::Kind kind, const char* key, const char* prefix) const {
    int present = 0;
    for (const Section& s : sections_)
      if (s.kind == kind) present = std::max(present, s.index);
    const int n = declared != nullptr ? count_value(*declared, 0) : present;
    for (const Section& s : sections_) {
      if (s.kind == kind && s.index > n) {
        throw error(s.line, s.column,
                    "section [" + std::string(prefix) + std::to_string(s.index) + "] but " + key + " = " +
                        std::to_string(n));
      }
    }
    for (int i = 1; i <= n; ++i) {
      if (find_section(kind, i) == nullptr) {
        const int line = declared != nullptr ? declared->line : system_->line;
        const int column = declared != nullptr ? declared->value_column : system_->column;
        throw error(line, column,
                    "missing section [" + std::string(prefix) + std::to_string(i) + "] (" + key + " = " +
                        std::to_string(n) + ")");
      }
    }
    return n;
  }

  template <class Var>
  void read_variable(const Section& s, Var& v, bool output) {
    const std::string kind = output ? "Output" : "Input";
    const std::string section = kind + std::to_string(s.index);
    static const std::vector<std::string> input_keys{"Name", "Range", "NumMFs", "Enabled", "LockRange"};
    static const std::vector<std::string> output_keys{"Name",    "Range",        "NumMFs",   "Enabled",
                                                      "Default", "LockPrevious", "LockRange"};
    const auto k = keyed(s, output ? output_keys : input_keys, section);
    if (k[0] == nullptr) throw error(s.line, s.column, "[" + section + "] has no Name");
    const std::string fis_name = string_value(*k[0]);
    const std::string what = (output ? "output " : "input ") + std::string("'") + fis_name + "'";
    if (fis_name.empty()) throw error(*k[0], "empty name of " + std::string(output ? "output" : "input"));
    v.name = identifier(fis_name, variable_ids_);
    variable_ids_.push_back(v.name);
    if (v.name != fis_name) v.label = fis_name;  // CSV columns, explain and messages say fis_name
    v.where = at(k[0]->line, k[0]->value_column);
    if (k[1] == nullptr) throw error(s.line, s.column, "[" + section + "] has no Range");
    {
      Cursor c = cursor(*k[1]);
      const Numbers r = bracket_numbers(c, k[1]->line, false, "range");
      expect_end(c, k[1]->line);
      if (r.values.size() != 2) {
        throw error(k[1]->line, r.open_column,
                    "expected two numbers [MIN MAX] for the range, found " + std::to_string(r.values.size()));
      }
      v.min = r.values[0];
      v.max = r.values[1];
      if (!(v.min < v.max)) {
        throw error(k[1]->line, r.open_column,
                    std::string(v.min == v.max ? "empty" : "inverted") + " range [" + format_number(v.min) +
                        " " + format_number(v.max) + "] of " + what + " (MIN < MAX required)");
      }
    }
    if (k[3] != nullptr) {
      if (count_value(*k[3], 0) != 1)
        throw error(*k[3], "disabled variables (Enabled=0) are not supported");
    }
    if (k[output ? 6 : 4] != nullptr) {
      const Entry& e = *k[output ? 6 : 4];
      const int lock = count_value(e, 0);
      if (lock > 1) throw error(e, "LockRange must be 0 or 1");
      if constexpr (std::is_same_v<Var, OutputVariable>) {
        v.lock_range = lock == 1;
      } else {
        v.out_of_range = lock == 1 ? OutOfRange::clamp : OutOfRange::extrapolate;
      }
    }
    if constexpr (std::is_same_v<Var, OutputVariable>) {
      set_no_rule_value(v, reading_);
      if (k[4] != nullptr) {
        if (double nan = 0.0; !(lex::special_number(k[4]->value, nan) && std::isnan(nan))) v.default_value = number_at(k[4]->value, k[4]->line, k[4]->value_column, false, "Default");
      }
      if (k[5] != nullptr) {
        const int lock = count_value(*k[5], 0);
        if (lock > 1) throw error(*k[5], "LockPrevious must be 0 or 1");
        v.lock_previous = lock == 1;
      }
    }
    // MFk lines.
    std::vector<const Entry*> mfs;
    for (const Entry& e : s.entries) {
      if (!(e.key.size() > 2 && e.key.compare(0, 2, "MF") == 0 && is_digit(e.key[2]))) continue;
      int idx = 0;
      const auto [ptr, ec] = std::from_chars(e.key.data() + 2, e.key.data() + e.key.size(), idx);
      if (ec != std::errc() || ptr != e.key.data() + e.key.size() || idx < 1) {
        throw error(e.line, e.key_column, "expected MF followed by a number from 1, found '" + e.key + "'");
      }
      if (static_cast<std::size_t>(idx) > mfs.size()) mfs.resize(static_cast<std::size_t>(idx), nullptr);
      if (mfs[static_cast<std::size_t>(idx - 1)] != nullptr) {
        throw error(e.line, e.key_column,
                    "duplicate " + e.key + " in [" + section + "] (first on line " +
                        std::to_string(mfs[static_cast<std::size_t>(idx - 1)]->line) + ")");
      }
      mfs[static_cast<std::size_t>(idx - 1)] = &e;
    }
    const int declared = k[2] != nullptr ? count_value(*k[2], 1) : to_int(mfs.size());
    if (declared == 0) throw error(s.line, s.column, "[" + section + "] has no membership functions");
    if (mfs.size() > static_cast<std::size_t>(declared)) {
      const Entry& e = *mfs.back();
      throw error(e.line, e.key_column, e.key + " but NumMFs = " + std::to_string(declared));
    }
    for (int i = 1; i <= declared; ++i) {
      if (static_cast<std::size_t>(i) > mfs.size() || mfs[static_cast<std::size_t>(i - 1)] == nullptr) {
        const int line = k[2] != nullptr ? k[2]->line : s.line;
        const int column = k[2] != nullptr ? k[2]->value_column : s.column;
        throw error(line, column,
                    "missing MF" + std::to_string(i) + " in [" + section + "] (NumMFs = " + std::to_string(declared) + ")");
      }
    }
    std::vector<TermSite> sites;
    std::vector<std::string> term_ids;
    for (const Entry* e : mfs) {
      TermSite site;
      v.terms.push_back(read_term(*e, what, site, term_ids));
      sites.push_back(site);
      term_ids.push_back(v.terms.back().name);
      for (std::size_t j = 0; j + 1 < v.terms.size(); ++j) {
        if (v.terms[j].display_name() == v.terms.back().display_name()) {
          throw error(site.line, v.terms.back().where.column,
                      "duplicate membership function name '" + v.terms.back().display_name() +
                          "' in " + what + " (first on line " + std::to_string(v.terms[j].where.line) + ")");
        }
      }
    }
    if (output) output_sites_.push_back(std::move(sites));
    try {
      validate(v);
    } catch (const Error& e) {
      throw relocate(e, v.where.line, v.where.column);
    }
  }

  /// MFk = 'name' : 'type' , [p1 p2 ...]   (fuzzylite: 'function', [formula])
  Term read_term(const Entry& e, const std::string& owner, TermSite& site, const std::vector<std::string>& taken) const {
    Cursor c = cursor(e);
    auto quoted_or_word = [&](char stop, const std::string& what, int& column) {
      c.skip_space();
      column = c.column();
      if (c.pos >= c.end) throw error(e.line, c.column(), "missing " + what);
      std::string out;
      if (c.line[c.pos] == '\'') {
        const std::size_t close = c.line.find('\'', c.pos + 1);
        if (close == std::string_view::npos || close >= c.end)
          throw error(e.line, to_int(c.end + 1), "missing closing quote (') of the " + what);
        out = std::string(c.line.substr(c.pos + 1, close - c.pos - 1));
        column = to_int(c.pos + 2);
        c.pos = close + 1;
      } else {
        const std::size_t start = c.pos;
        while (c.pos < c.end && c.line[c.pos] != stop) ++c.pos;
        std::size_t last = c.pos;
        while (last > start && is_space(c.line[last - 1])) --last;
        out = std::string(c.line.substr(start, last - start));
      }
      if (out.empty()) throw error(e.line, column, "empty " + what);
      return out;
    };
    auto expect = [&](char ch, const std::string& after) {
      if (c.peek() != ch) {
        throw error(e.line, c.column(),
                    std::string("expected '") + ch + "' after the " + after +
                        " (MFk = 'name':'type',[parameters])");
      }
      ++c.pos;
    };
    int name_column = 0;
    const std::string fis_name = quoted_or_word(':', "membership function name", name_column);
    expect(':', "name");
    int type_column = 0;
    const std::string type = quoted_or_word(',', "membership function type", type_column);
    expect(',', "type");
    Term t;
    t.name = identifier(fis_name, taken);
    if (t.name != fis_name) t.label = fis_name;
    t.where = at(e.line, name_column);
    site = TermSite{e.line, 0};
    const MfName* mf = nullptr;
    for (const MfName& m : mf_names)
      if (type == m.fis) mf = &m;
    if (mf == nullptr) {
      throw error(e.line, type_column,
                  "unknown membership function type '" + type + "' (custom MATLAB functions cannot be read)" +
                      suggest(type, names_of(mf_names)));
    }
    const std::string prefix = e.key + " '" + fis_name + "' of " + owner + ": ";
    if (std::string_view(mf->ours) == "function") {
      // fuzzylite: the formula between the brackets, as written.
      if (c.peek() != '[') throw error(e.line, c.column(), "expected '[' before the formula");
      const std::size_t open = c.pos;
      const std::size_t close = c.line.rfind(']', c.end - 1);
      if (close == std::string_view::npos || close <= open || close >= c.end)
        throw error(e.line, to_int(c.end + 1), "missing ']' after the formula");
      std::string formula(c.line.substr(open + 1, close - open - 1));
      const auto b = formula.find_first_not_of(" \t");
      const auto l = formula.find_last_not_of(" \t");
      formula = b == std::string::npos ? std::string{} : formula.substr(b, l - b + 1);
      if (formula.empty()) throw error(e.line, to_int(open + 1), prefix + "empty formula");
      c.pos = close + 1;
      expect_end(c, e.line);
      site.column = to_int(open + 1);
      t.mf = Function{formula};
      return t;
    }
    const Numbers p = bracket_numbers(c, e.line, true, "parameters");
    expect_end(c, e.line);
    site.column = p.open_column;
    const std::string_view ours = mf->ours;
    if (ours == "trimf" || ours == "trapmf") {
      if (auto point = detail::point_term(p.values, ours == "trimf" ? 3 : 4)) {
        t.mf = *point;
        return t;
      }
    }
    try {
      t.mf = make_membership(mf->ours, p.values);
    } catch (const Error& err) {
      throw relocate(err, e.line, p.open_column, prefix);
    }
    return t;
  }

  // ---------------------------------------------------------------------------- [Rules]

  /// One decoded index: the term (or no_term for fuzzylite's "any") and the hedges.
  struct Code {
    bool used = false;
    std::size_t term = 0;
    std::vector<Hedge> hedges;
  };

  Code decode(double v, int line, int column, std::size_t terms, const std::string& who, bool conclusion) const {
    Code out;
    if (v == 0.0) return out;
    out.used = true;
    const double a = std::fabs(v);
    const double index = std::trunc(a);
    if (index == 0.0) {
      if (std::round(100.0 * a) == 99.0 && !conclusion) {  // fuzzylite's "any"
        out.term = no_term;
        if (v < 0) out.hedges.push_back(Hedge::not_);
        out.hedges.push_back(Hedge::any);
        return out;
      }
      throw error(line, column,
                  "index " + format_number(v) + " of " + who +
                      " has no term (0 = not used; 1.." + std::to_string(terms) + " = a membership function)");
    }
    if (index > static_cast<double>(terms)) {
      throw error(line, column,
                  "index " + format_number(v) + " refers to membership function " + format_number(index) + " but " +
                      who + " has " + std::to_string(terms));
    }
    out.term = static_cast<std::size_t>(index) - 1;
    const double e = std::round(100.0 * (a - index)) / 10.0;  // the toolkit's hedge
    if (v < 0) out.hedges.push_back(Hedge::not_);
    if (e == 2.0) {
      out.hedges.push_back(Hedge::very);
    } else if (e == 0.5) {
      out.hedges.push_back(Hedge::somewhat);
    } else if (e != 0.0) {
      out.hedges.push_back(Hedge::power(e));
    }
    return out;
  }

  void read_rules() {
    const Section* rules = find_section(Section::Kind::rules);
    std::size_t count = rules != nullptr ? rules->entries.size() : 0;
    if (num_rules_ != nullptr) {
      const auto declared = static_cast<std::size_t>(count_value(*num_rules_, 0));
      if (declared != count) {
        // MATLAB's readfis reads the rules the file has; Octave's the first NumRules of them.
        const bool first = reading_ == Reading::octave && declared < count;
        spec_.notes.push_back(ReadingNote{
            "NumRules = " + std::to_string(declared) + " but " +
                (rules == nullptr ? std::string("the file has no [Rules] section")
                                  : "[Rules] has " + std::to_string(count) + (count == 1 ? " rule" : " rules")) +
                (first ? ": read the first " + std::to_string(declared) + ", as Octave does (MATLAB reads them all)"
                       : ": read the rules present, as MATLAB does"),
            at(num_rules_->line, num_rules_->value_column)});
        if (first) count = declared;
      }
    }
    if (rules == nullptr) return;
    // Rule::text names the variables as the file does (Food-Quality), for explain and check.
    const std::vector<InputVariable> inputs = displayed(spec_.inputs);
    const std::vector<OutputVariable> outputs = displayed(spec_.outputs);
    for (std::size_t i = 0; i < count; ++i) spec_.rules.push_back(read_rule(rules->entries[i], inputs, outputs));
  }

  Rule read_rule(const Entry& e, const std::vector<InputVariable>& inputs,
                 const std::vector<OutputVariable>& outputs) const {
    Cursor c = cursor(e);
    struct Token {
      std::string_view text;
      int column;
    };
    auto next_number = [&]() -> std::optional<Token> {
      c.skip_space();
      if (c.pos >= c.end) return std::nullopt;
      const char ch = c.line[c.pos];
      if (ch == ',' || ch == '(' || ch == ')' || ch == ':') return std::nullopt;
      const std::size_t start = c.pos;
      while (c.pos < c.end && !is_space(c.line[c.pos]) && c.line[c.pos] != ',' && c.line[c.pos] != '(' &&
             c.line[c.pos] != ')' && c.line[c.pos] != ':')
        ++c.pos;
      return Token{c.line.substr(start, c.pos - start), to_int(start + 1)};
    };
    const std::string shape = " (a rule is 'i1 i2 ..., o1 o2 ... (weight) : 1|2')";
    auto expect = [&](char ch, const std::string& what) {
      if (c.peek() != ch) {
        if (c.pos >= c.end) throw error(e.line, c.column(), "the rule ends early: expected " + what + shape);
        throw error(e.line, c.column(), "expected " + what + shape);
      }
      ++c.pos;
    };
    Rule r;
    r.where = at(e.line, e.value_column);
    // Antecedent.
    const std::size_t n_in = spec_.inputs.size();
    const std::size_t n_out = spec_.outputs.size();
    std::vector<Code> in;
    for (;;) {
      const auto t = next_number();
      if (!t) break;
      if (in.size() == n_in) {
        throw error(e.line, t->column,
                    "too many input indices: the system has " + std::to_string(n_in) +
                        (n_in == 1 ? " input" : " inputs") + " (missing ','?)");
      }
      const double v = number_at(t->text, e.line, t->column, false, "an input index");
      in.push_back(decode(v, e.line, t->column, spec_.inputs[in.size()].terms.size(),
                          "input '" + identifier_to_fis_name(spec_.inputs[in.size()].name) + "'", false));
    }
    if (in.size() < n_in) {
      throw error(e.line, c.column(),
                  "expected " + std::to_string(n_in) + " input indices, found " + std::to_string(in.size()));
    }
    expect(',', "',' after the input indices");
    std::vector<Code> out;
    for (;;) {
      const auto t = next_number();
      if (!t) break;
      if (out.size() == n_out) {
        throw error(e.line, t->column,
                    "too many output indices: the system has " + std::to_string(n_out) +
                        (n_out == 1 ? " output" : " outputs"));
      }
      const double v = number_at(t->text, e.line, t->column, false, "an output index");
      out.push_back(decode(v, e.line, t->column, spec_.outputs[out.size()].terms.size(),
                           "output '" + identifier_to_fis_name(spec_.outputs[out.size()].name) + "'", true));
    }
    if (out.size() < n_out) {
      throw error(e.line, c.column(),
                  "expected " + std::to_string(n_out) + " output indices, found " + std::to_string(out.size()));
    }
    expect('(', "'(' and the rule's weight");
    const auto w = next_number();
    if (!w) throw error(e.line, c.column(), "missing weight inside '( )'");
    r.weight = number_at(w->text, e.line, w->column, false, "the weight");
    if (r.weight < 0.0 || r.weight > 1.0)
      throw error(e.line, w->column, "weight " + std::string(w->text) + " is outside [0, 1]");
    expect(')', "')' after the weight");
    expect(':', "':' and the connective (1 = and, 2 = or)");
    const auto conn = next_number();
    if (!conn) throw error(e.line, c.column(), "missing connective after ':' (1 = and, 2 = or)");
    if (conn->text != "1" && conn->text != "2") {
      throw error(e.line, conn->column,
                  "connective must be 1 (and) or 2 (or), found '" + std::string(conn->text) + "'");
    }
    const Connective connective = conn->text == "1" ? Connective::and_ : Connective::or_;
    if (!c.at_end()) {
      throw error(e.line, c.column(),
                  "unexpected text '" + std::string(c.line.substr(c.pos, c.end - c.pos)) + "' after the rule");
    }
    // Build.
    std::size_t props = 0;
    for (std::size_t i = 0; i < n_in; ++i) {
      if (!in[i].used) continue;
      Condition p = Condition::is(i, in[i].term, in[i].hedges);
      r.antecedent = props++ == 0 ? std::move(p) : Condition::join(connective, std::move(r.antecedent), std::move(p));
    }
    if (props == 0) {
      throw error(e.line, e.value_column,
                  "the rule has no condition (every input index is 0); fuzzylite's exporter writes such "
                  "rules for conditions on output variables (chained systems), which a .fis cannot express");
    }
    if (props >= 2) {
      const bool empty = connective == Connective::and_ ? and_empty_ && and_ != nullptr
                                                        : or_empty_ && or_ != nullptr;
      if (empty) {
        throw error(e.line, conn->column,
                    std::string(connective == Connective::and_ ? "AndMethod" : "OrMethod") +
                        " is empty in [System], but this rule joins its conditions with it");
      }
    }
    for (std::size_t j = 0; j < n_out; ++j) {
      if (!out[j].used) continue;
      r.consequent.push_back(Conclusion{j, out[j].term, out[j].hedges});
    }
    if (r.consequent.empty()) {
      throw error(e.line, e.value_column, "the rule has no conclusion (every output index is 0)");
    }
    try {
      r.text = to_string(r, inputs, outputs);
    } catch (const Error&) {
      r.text = e.value;
    }
    return r;
  }

  std::string file_;
  std::vector<std::string> lines_;
  std::vector<Section> sections_;
  EngineSpec spec_;
  const Section* system_ = nullptr;
  const Entry* num_inputs_ = nullptr;
  const Entry* num_outputs_ = nullptr;
  const Entry* num_rules_ = nullptr;
  const Entry* and_ = nullptr;
  const Entry* or_ = nullptr;
  const Entry* imp_ = nullptr;
  const Entry* agg_ = nullptr;
  bool and_empty_ = true;
  bool or_empty_ = true;
  bool imp_empty_ = true;
  bool agg_empty_ = true;
  std::string type_ = "mamdani";
  Defuzzifier defuzzifier_ = Defuzzifier::centroid;
  std::vector<std::vector<TermSite>> output_sites_;
  Reading reading_ = Reading::matlab;      ///< whose reading where MATLAB's and the peers' differ
  std::vector<std::string> variable_ids_;  ///< the identifiers given to the variables so far
};

}  // namespace

// ------------------------------------------------------------------------------------------------

EngineSpec read_fis(std::string_view text, const std::string& file, const ReadOptions& options) {
  std::vector<ReadingNote> notes;
  const std::string decoded = decode(text, file, options.encoding, notes);
  const fis_format::Reading reading = fis_format::reading_of(options.compat);
  EngineSpec spec = Reader(decoded, file, reading).run();
  spec.notes.insert(spec.notes.begin(), notes.begin(), notes.end());
  detail::apply_semantics_pragma(decoded, file, spec);
  fis_format::note_octave_differences(spec, reading);
  return spec;
}

EngineSpec read_fis_file(const std::string& path, const ReadOptions& options) {
  return read_fis(read_text_file(path, ".fis file"), path, options);
}

}  // namespace fuzzy
