#include "fuzzy/variable.hpp"

#include <cctype>
#include <cmath>
#include <string>
#include <utility>
#include <vector>
#include "text.hpp"

namespace fuzzy {
namespace {

template <class V>
std::optional<std::size_t> find(const V& v, std::string_view term) noexcept {
  for (std::size_t i = 0; i < v.terms.size(); ++i) {
    if (v.terms[i].name == term) return i;
  }
  return std::nullopt;
}

Error located(std::string message, const SourceLocation& where) {
  if (where.line > 0 || !where.file.empty()) return Error(std::move(message), where);
  return Error(std::move(message));
}

bool is_keyword(std::string_view s) noexcept {
  const std::string low = detail::lowercase(s);
  for (const char* k : {"if", "then", "and", "or", "is", "with", "table", "end", "not", "very",
                        "somewhat", "extremely", "seldom", "any"}) {
    if (low == k) return true;
  }
  return false;
}

template <class V>
void validate_common(const V& v, std::string_view kind) {
  const std::string who = std::string(kind) + " '" + v.display_name() + "'";
  if (!is_identifier(v.name)) {
    throw located(std::string(kind) + " name '" + v.name +
                      "' is not an identifier (a letter or '_', then letters, digits or '_')",
                  v.where);
  }
  if (is_keyword(v.name)) {
    throw located(std::string(kind) + " name '" + v.name + "' is a keyword of the rule language", v.where);
  }
  if (!std::isfinite(v.min) || !std::isfinite(v.max)) {
    throw located("range of " + who + " must be finite", v.where);
  }
  if (!(v.min < v.max)) {
    throw located("empty range of " + who + ": min (" + std::to_string(v.min) +
                      ") must be below max (" + std::to_string(v.max) + ")",
                  v.where);
  }
  if (v.terms.empty()) throw located(who + " has no terms", v.where);
  for (std::size_t i = 0; i < v.terms.size(); ++i) {
    const Term& t = v.terms[i];
    if (!is_identifier(t.name)) {
      throw located("term name '" + t.name + "' of " + who + " is not an identifier", t.where);
    }
    if (is_keyword(t.name)) {
      throw located("term name '" + t.name + "' of " + who + " is a keyword of the rule language", t.where);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (v.terms[j].name == t.name) {
        std::string msg = "duplicate term '" + t.display_name() + "' in " + who;
        if (v.terms[j].where.line > 0) {
          msg += " (first defined on line " + std::to_string(v.terms[j].where.line) + ")";
        }
        throw located(msg, t.where);
      }
    }
  }
}

}  // namespace

std::optional<std::size_t> InputVariable::find_term(std::string_view term) const noexcept {
  return find(*this, term);
}
std::optional<std::size_t> OutputVariable::find_term(std::string_view term) const noexcept {
  return find(*this, term);
}

void validate(const InputVariable& v) { validate_common(v, "input"); }

void validate(const OutputVariable& v) {
  validate_common(v, "output");
  if (v.default_value && std::isinf(*v.default_value)) {
    throw located("default of output '" + v.display_name() + "' must be finite or nan", v.where);
  }
}

namespace {
template <class V>
std::vector<V> named_for_display(std::vector<V> vars) {
  for (V& v : vars) {
    v.name = v.display_name();
    for (Term& t : v.terms) t.name = t.display_name();
  }
  return vars;
}
}  // namespace

std::vector<InputVariable> displayed(std::vector<InputVariable> vars) { return named_for_display(std::move(vars)); }
std::vector<OutputVariable> displayed(std::vector<OutputVariable> vars) { return named_for_display(std::move(vars)); }

bool is_identifier(std::string_view s) noexcept {
  if (s.empty()) return false;
  const auto first = static_cast<unsigned char>(s.front());
  if (!(std::isalpha(first) || first == '_')) return false;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (!(std::isalnum(c) || c == '_')) return false;
  }
  return true;
}

}  // namespace fuzzy
