/// \file io/written_names.cpp
/// The names as written of an engine in a format that needs identifiers (written_names.hpp).
#include "written_names.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/io/fis.hpp"
#include "fuzzy/rule_parser.hpp"
#include "lex.hpp"
#include "semantics_pragma.hpp"

namespace fuzzy::detail {

std::string distinct_alias(const std::string& name, const std::vector<std::string>& taken) {
  std::string id = fis_name_alias(name);
  const auto free = [&taken](const std::string& c) { return std::find(taken.begin(), taken.end(), c) == taken.end(); };
  if (free(id)) return id;
  for (int k = 2;; ++k) {
    std::string candidate = id + "_" + std::to_string(k);
    if (free(candidate)) return candidate;
  }
}

namespace {

constexpr std::string_view tag = "fuzzytrack:";
constexpr std::string_view keyword = "names";

template <class Item>
void entry(std::string& out, const std::string& key, const Item& x) {
  if (x.label.empty() || x.label == x.name) return;
  try {
    out += " " + key + "=" + rule_name(x.label);
  } catch (const Error& e) {
    throw Error("the name of '" + key + "': " + e.message());
  }
}

template <class Vars>
void entries(std::string& out, const Vars& vars) {
  for (const auto& v : vars) {
    entry(out, v.name, v);
    for (const Term& t : v.terms) entry(out, v.name + "." + t.name, t);
  }
}

/// The entries of the names lines, each resolved against the file's identifiers when it is read,
/// and applied by finish() once every entry is read (so that a renamed variable's terms resolve).
class Labeller {
 public:
  explicit Labeller(EngineSpec& spec) : spec_(spec) {}

  void add(std::string_view key, const std::string& label, const SourceLocation& where) {
    const std::size_t dot = key.find('.');
    const std::string_view var = key.substr(0, dot);
    const std::string shown = "'" + label + "'";
    for (auto& v : spec_.inputs)
      if (v.name == var) return add(v, key, dot, label, shown, where);
    for (auto& v : spec_.outputs)
      if (v.name == var) return add(v, key, dot, label, shown, where);
    ignore("gives the name " + shown + " to '" + std::string(key) + "', but the file has no variable '" +
               std::string(var) + "'",
           where);
  }

  /// Applies the entries. When one applied, the rules' texts (with the file's identifiers) are
  /// dropped, so that `explain` writes each rule with the names as written, as it does for the
  /// .fis the file was converted from.
  void finish() {
    for (const auto& apply : pending_) apply();
    if (applied_)
      for (Rule& r : spec_.rules) r.text.clear();
  }

 private:
  template <class Var>
  void add(Var& v, std::string_view key, std::size_t dot, const std::string& label, const std::string& shown,
           const SourceLocation& where) {
    const std::string entry(key);
    if (dot == std::string_view::npos) {
      pending_.emplace_back([this, &v, label, shown, where] {
        if (taken_by_variable(&v, label))
          return ignore("gives the name " + shown + " to '" + v.name + "', but another variable is called so",
                        where);
        rename(v, label, [&](const std::string& id) { return !taken_by_variable(&v, id); });
      });
      return;
    }
    const std::string_view term = key.substr(dot + 1);
    for (Term& t : v.terms) {
      if (t.name != term) continue;
      pending_.emplace_back([this, &v, &t, entry, label, shown, where] {
        const auto free = [&](const std::string& id) {
          return std::none_of(v.terms.begin(), v.terms.end(), [&](const Term& other) {
            return &other != &t && (other.name == id || other.label == id);
          });
        };
        if (!free(label))
          return ignore("gives the name " + shown + " to '" + entry + "', but another term of '" + v.name +
                            "' is called so",
                        where);
        rename(t, label, free);
      });
      return;
    }
    ignore("gives the name " + shown + " to '" + entry + "', but '" + v.name + "' has no term '" +
               std::string(term) + "'",
           where);
  }

  /// Gives `x` its name as written, and the identifier the other readers give that name
  /// (distinct_alias: `gauss` for the `gauss_` an FCL file needed, `_1st` for `1st`, `__2` for the
  /// second of two names whose alias is `_`): the first of fis_name_alias's spelling, then it
  /// numbered _2, _3, ..., that is `free` or already x's.
  template <class Item, class Free>
  void rename(Item& x, const std::string& label, Free free) {
    const std::string alias = fis_name_alias(label);
    std::string id = alias;
    for (int k = 2; id != x.name && !free(id); ++k) id = alias + "_" + std::to_string(k);
    x.name = id;
    x.label = label == x.name ? std::string() : label;
    applied_ = true;
  }

  bool taken_by_variable(const void* self, const std::string& label) const {
    for (const auto& v : spec_.inputs)
      if (&v != self && v.is_called(label)) return true;
    for (const auto& v : spec_.outputs)
      if (&v != self && v.is_called(label)) return true;
    return false;
  }

  void ignore(const std::string& why, const SourceLocation& where) {
    spec_.notes.push_back({"the fuzzytrack names line " + why + ": that entry is ignored", where});
  }

  EngineSpec& spec_;
  std::vector<std::function<void()>> pending_;
  bool applied_ = false;
};

/// The offset after "<marker> fuzzytrack: names" in `line`, or npos when it is not such a line.
std::size_t names_start(std::string_view line) {
  std::size_t p = fuzzytrack_comment(line);
  if (p == std::string_view::npos || line.substr(p, keyword.size()) != keyword) return std::string_view::npos;
  p += keyword.size();
  if (p < line.size() && line[p] != ' ' && line[p] != '\r') return std::string_view::npos;
  return p;
}

}  // namespace

std::string written_names_line(const EngineSpec& spec) {
  std::string out;
  entries(out, spec.inputs);
  entries(out, spec.outputs);
  return out.empty() ? out : std::string(tag) + " " + std::string(keyword) + out;
}

void apply_written_names(std::string_view text, const std::string& file, EngineSpec& spec) {
  Labeller labeller(spec);
  int line_no = 0;
  for (const std::string& whole : lex::split_lines(text)) {
    const std::string_view line = whole;
    ++line_no;
    std::size_t p = names_start(line);
    if (p == std::string_view::npos) continue;
    const auto at = [&](std::size_t column) {
      return SourceLocation{file, line_no, static_cast<int>(column + 1), std::string(line)};
    };
    while (p < line.size()) {
      while (p < line.size() && (line[p] == ' ' || line[p] == '\r')) ++p;
      if (p >= line.size()) break;
      const std::size_t item = p;
      while (p < line.size() && line[p] != '=' && line[p] != ' ' && line[p] != '\r') ++p;
      const std::string_view key = line.substr(item, p - item);
      if (p >= line.size() || line[p] != '=' || key.empty()) {
        spec.notes.push_back({"the fuzzytrack names line has '" + std::string(key) +
                                  "' where identifier='name' is expected: that entry is ignored",
                              at(item)});
        continue;
      }
      ++p;
      std::string label;
      if (p < line.size() && (line[p] == '\'' || line[p] == '"')) {
        const std::size_t close = line.find(line[p], p + 1);
        if (close == std::string_view::npos) {
          spec.notes.push_back(
              {"the fuzzytrack names line has a name without its closing quote: the rest of the "
               "line is ignored",
               at(p)});
          break;
        }
        label = std::string(line.substr(p + 1, close - p - 1));
        p = close + 1;
      } else {
        const std::size_t b = p;
        while (p < line.size() && line[p] != ' ' && line[p] != '\r') ++p;
        label = std::string(line.substr(b, p - b));
      }
      if (label.empty()) {
        spec.notes.push_back({"the fuzzytrack names line gives '" + std::string(key) +
                                  "' an empty name: that entry is ignored",
                              at(item)});
        continue;
      }
      labeller.add(key, label, at(item));
    }
  }
  labeller.finish();
}

}  // namespace fuzzy::detail
