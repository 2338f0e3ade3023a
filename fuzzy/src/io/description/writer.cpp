/// \file io/description/writer.cpp
/// Engine description files written: INI (with .rules files or inline rules), JSON and XML.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "../../text.hpp"
#include "fuzzy/io/file.hpp"
#include "fuzzy/rule_parser.hpp"
#include "../lex.hpp"
#include "document.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/description.hpp"
#include "fuzzy/membership.hpp"
#include "fuzzy/number.hpp"
#include "fuzzy/rule_parser.hpp"

namespace fuzzy {
namespace {

using description::Format;
using lex::is_space;
using lex::join_words;
using lex::split_words;

// ------------------------------------------------------------------------------------------------
// Writing: the spec as sections of (key, name, value) entries, then rendered as INI, JSON or XML.

/// "term NB = triangle ..." is {key "term", name "NB", value "triangle ..."}.
struct Entry {
  std::string key;
  std::string name;
  std::string value;
};

/// [input e] is {kind "input", name "e"}; an unnamed block has an empty name.
struct Section {
  std::string kind;
  std::string name;
  std::vector<Entry> entries;
};

bool has_control(std::string_view s) noexcept {
  return std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

/// Throws unless `s` reads back as itself from a value of `format` (values are trimmed; INI drops a
/// comment started by ';' or '#' after white space; XML collapses runs of white space).
void check_value(std::string_view s, const std::string& what, Format format) {
  auto refuse = [&](const std::string& why) {
    const std::string fmt = format == Format::ini ? "INI" : format == Format::json ? "JSON" : "XML";
    throw Error("cannot write " + what + " '" + std::string(s) + "' as " + fmt + ": " + why);
  };
  if (s.empty()) refuse("it is empty");
  if (has_control(s)) refuse("it contains a line break or another control character");
  if (is_space(s.front()) || is_space(s.back())) refuse("it starts or ends with white space");
  if (format == Format::ini && lex::comment_start(s, 0) != s.size())
    refuse("it contains ';' or '#' at its start or after white space, which starts a comment");
  if (format == Format::xml && s.find("  ") != std::string_view::npos)
    refuse("it contains a run of spaces, which XML collapses");
}

/// Block names are section names: words joined by single spaces, and no ']' in INI.
void check_block_name(const RuleBlock& b, std::size_t index, Format format) {
  const std::string what = "the name of block " + std::to_string(index + 1);
  if (b.name.empty()) return;
  check_value(b.name, what, format == Format::ini ? Format::json : format);
  if (join_words(split_words(b.name)) != b.name)
    throw Error("cannot write " + what + " '" + b.name + "': it contains a run of spaces");
  if (format == Format::ini && b.name.find(']') != std::string::npos)
    throw Error("cannot write " + what + " '" + b.name + "' as INI: it contains ']'");
}

std::string numbers(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : " ") + format_number(v);
  return s;
}

std::string term_value(const Term& t, const std::string& owner, Format format) {
  if (const auto* f = std::get_if<Function>(&t.mf)) {
    check_value(f->formula, "the formula of term '" + t.name + "' of " + owner, format);
    return "function " + f->formula;
  }
  std::string s(type_name(t.mf));
  for (double p : parameters(t.mf)) s += " " + format_number(p);
  return s;
}

/// A variable's or term's name as written (display_name()), quoted as the rule language quotes it
/// (rule_name), so that `[input 'far left']` and `term 'Neg.Big' = ...` read back with their labels.
template <class Named>
std::string written_name(const Named& x, const std::string& what, Format format) {
  std::string n = rule_name(x.display_name());
  check_value(n, what, format == Format::ini ? Format::json : format);
  if (format == Format::ini && n.find_first_of("]=;#") != std::string::npos)
    throw Error("cannot write " + what + " '" + x.display_name() + "' as INI: it contains ']', '=', ';' or '#'");
  return n;
}

template <class Var>
void add_terms(Section& sec, const Var& v, const std::string& owner, Format format) {
  for (const Term& t : v.terms)
    sec.entries.push_back({"term", written_name(t, "the name of a term of " + owner, format), term_value(t, owner, format)});
}

/// The rules of block `block` in spec order, as text.
std::vector<std::string> rule_texts(const EngineSpec& spec, std::size_t block) {
  std::vector<std::string> out;
  const std::size_t blocks = std::max<std::size_t>(spec.blocks.size(), 1);
  for (std::size_t i = 0; i < spec.rules.size(); ++i) {
    const Rule& r = spec.rules[i];
    if (r.block >= blocks) {
      throw Error("cannot write rule " + std::to_string(i + 1) + " of engine '" + spec.name +
                  "': it names block " + std::to_string(r.block + 1) + " but the engine has " +
                  (spec.blocks.empty() ? std::string("no blocks") : std::to_string(blocks) + " blocks"));
    }
    if (r.block != block) continue;
    try {
      out.push_back(to_source(r, spec.inputs, spec.outputs));
    } catch (const Error& e) {
      const std::string msg = "cannot write rule " + std::to_string(i + 1) + " of engine '" + spec.name +
                              "': " + e.message();
      if (e.location()) throw Error(msg, *e.location());
      throw Error(msg);
    }
  }
  return out;
}

/// The rules of a block as entries: inline (`files` null) or `rules = FILE`.
void add_rules(Section& sec, const EngineSpec& spec, std::size_t block, const std::vector<std::string>* files,
               Format format) {
  if (files != nullptr) {
    const std::string& f = (*files)[block];
    check_value(f, "the rule file name", format);
    if (f.find(',') != std::string::npos)
      throw Error("cannot write the rule file name '" + f + "': 'rules' is a comma-separated list");
    sec.entries.push_back({"rules", "", f});
    return;
  }
  for (std::string& r : rule_texts(spec, block)) sec.entries.push_back({"rule", "", std::move(r)});
}

std::vector<Section> sections_of(const EngineSpec& spec, const std::vector<std::string>* files, Format format) {
  lex::refuse_fuzzylite_weighted_terms(spec, format == Format::ini ? "INI" : format == Format::json ? "JSON" : "XML");
  check_value(spec.name, "the engine name", format);
  std::vector<Section> out;
  Section engine{"engine", "", {}};
  engine.entries = {{"name", "", spec.name},
                    {"conjunction", "", std::string(name(spec.conjunction))},
                    {"disjunction", "", std::string(name(spec.disjunction))},
                    {"implication", "", std::string(name(spec.implication))},
                    {"aggregation", "", std::string(name(spec.aggregation))},
                    {"out_of_range", "", std::string(name(spec.out_of_range))},
                    {"integration", "", std::string(name(spec.integration))},
                    {"resolution", "", std::to_string(spec.resolution)},
                    {"sugeno", "", std::string(name(spec.sugeno))},
                    {"conclusion_hedges", "",
                     std::string(name(spec.conclusion_hedges))}};
  if (spec.blocks.empty()) add_rules(engine, spec, 0, files, format);
  out.push_back(std::move(engine));

  for (const InputVariable& v : spec.inputs) {
    Section sec{"input", written_name(v, "the name of input '" + v.display_name() + "'", format), {}};
    sec.entries.push_back({"range", "", numbers({v.min, v.max})});
    if (v.out_of_range) sec.entries.push_back({"out_of_range", "", std::string(name(*v.out_of_range))});
    add_terms(sec, v, "input '" + v.display_name() + "'", format);
    out.push_back(std::move(sec));
  }
  for (const OutputVariable& v : spec.outputs) {
    Section sec{"output", written_name(v, "the name of output '" + v.display_name() + "'", format), {}};
    sec.entries.push_back({"range", "", numbers({v.min, v.max})});
    sec.entries.push_back({"defuzzifier", "", std::string(name(v.defuzzifier))});
    if (v.default_value) sec.entries.push_back({"default", "", format_number(*v.default_value)});
    if (v.aggregation) sec.entries.push_back({"aggregation", "", std::string(name(*v.aggregation))});
    if (v.resolution != 0) sec.entries.push_back({"resolution", "", std::to_string(v.resolution)});
    if (v.lock_previous) sec.entries.push_back({"lock_previous", "", "true"});
    if (v.lock_range) sec.entries.push_back({"lock_range", "", "true"});
    add_terms(sec, v, "output '" + v.display_name() + "'", format);
    out.push_back(std::move(sec));
  }
  for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
    const RuleBlock& block = spec.blocks[b];
    check_block_name(block, b, format);
    Section sec{"block", block.name, {}};
    if (block.conjunction) sec.entries.push_back({"conjunction", "", std::string(name(*block.conjunction))});
    if (block.disjunction) sec.entries.push_back({"disjunction", "", std::string(name(*block.disjunction))});
    if (block.implication) sec.entries.push_back({"implication", "", std::string(name(*block.implication))});
    add_rules(sec, spec, b, files, format);
    out.push_back(std::move(sec));
  }
  if (spec.blocks.empty()) rule_texts(spec, 0);  // checks every rule's block even when written to files
  return out;
}

std::string render_ini(const std::vector<Section>& sections) {
  std::string s = "; engine description (docs/engine-files.md)\n";
  for (const Section& sec : sections) {
    s += "\n[" + sec.kind + (sec.name.empty() ? "" : " " + sec.name) + "]\n";
    for (const Entry& e : sec.entries) s += e.key + (e.name.empty() ? "" : " " + e.name) + " = " + e.value + "\n";
  }
  return s;
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string render_json(const std::vector<Section>& sections) {
  std::string s = "{\n";
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Section& sec = sections[i];
    s += "  " + json_string(sec.kind + (sec.name.empty() ? "" : " " + sec.name)) + ": {";
    bool first = true;
    std::vector<const Entry*> rules;
    for (const Entry& e : sec.entries) {
      if (e.key == "rule") {
        rules.push_back(&e);
        continue;
      }
      s += std::string(first ? "" : ",") + "\n    " + json_string(e.key + (e.name.empty() ? "" : " " + e.name)) +
           ": " + json_string(e.value);
      first = false;
    }
    if (!rules.empty()) {
      s += std::string(first ? "" : ",") + "\n    \"rule\": [";
      for (std::size_t r = 0; r < rules.size(); ++r)
        s += std::string(r == 0 ? "" : ",") + "\n      " + json_string(rules[r]->value);
      s += "\n    ]";
      first = false;
    }
    s += std::string(first ? "" : "\n  ") + "}" + (i + 1 < sections.size() ? ",\n" : "\n");
  }
  return s + "}\n";
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_open(const std::string& tag, const std::string& name) {
  return "<" + tag + (name.empty() ? "" : " name=\"" + xml_escape(name) + "\"") + ">";
}

std::string render_xml(const std::vector<Section>& sections) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- engine description (docs/engine-files.md) -->\n<fuzzy>\n";
  for (const Section& sec : sections) {
    s += "  " + xml_open(sec.kind, sec.name) + "\n";
    for (const Entry& e : sec.entries)
      s += "    " + xml_open(e.key, e.name) + xml_escape(e.value) + "</" + e.key + ">\n";
    s += "  </" + sec.kind + ">\n";
  }
  return s + "</fuzzy>\n";
}

}  // namespace

std::string write_ini(const EngineSpec& spec) { return render_ini(sections_of(spec, nullptr, Format::ini)); }
std::string write_json(const EngineSpec& spec) { return render_json(sections_of(spec, nullptr, Format::json)); }
std::string write_xml(const EngineSpec& spec) { return render_xml(sections_of(spec, nullptr, Format::xml)); }

std::vector<std::string> rule_file_names(const EngineSpec& spec, std::string_view rules_file_name) {
  if (spec.blocks.empty()) return {std::string(rules_file_name)};
  const std::filesystem::path p{std::string(rules_file_name)};
  std::vector<std::string> out;
  for (std::size_t b = 0; b < spec.blocks.size(); ++b) {
    const std::string& name = spec.blocks[b].name;
    const bool unique = std::count_if(spec.blocks.begin(), spec.blocks.end(),
                                      [&](const RuleBlock& o) { return o.name == name; }) == 1;
    const std::string tag = is_identifier(name) && unique ? name : std::to_string(b + 1);
    out.push_back((p.parent_path() / (p.stem().string() + "_" + tag + p.extension().string())).string());
  }
  return out;
}

std::string write_engine_description(const EngineSpec& spec, std::string_view rules_file_name) {
  const std::vector<std::string> files = rule_file_names(spec, rules_file_name);
  return render_ini(sections_of(spec, &files, Format::ini));
}

std::string write_rules(const EngineSpec& spec, std::size_t block) {
  const std::size_t blocks = std::max<std::size_t>(spec.blocks.size(), 1);
  if (block >= blocks) {
    throw Error("cannot write the rules of block " + std::to_string(block + 1) + ": the engine has " +
                (spec.blocks.empty() ? std::string("no blocks") : std::to_string(blocks) + " blocks"));
  }
  std::string s = "# rules, one per line (docs/rule-language.md)";
  if (!spec.blocks.empty()) s += ": block " + std::to_string(block + 1) + " of " + std::to_string(blocks);
  s += "\n";
  for (const std::string& r : rule_texts(spec, block)) s += r + "\n";
  return s;
}

std::vector<std::string> write_native(const EngineSpec& spec, const std::string& ini_path) {
  const std::filesystem::path ini(ini_path);
  const std::string rules_file_name = ini.stem().string() + ".rules";
  const std::vector<std::string> names = rule_file_names(spec, rules_file_name);
  // Everything is rendered before anything is written: an error leaves no half-written engine.
  std::vector<std::pair<std::string, std::string>> files{{ini_path, write_engine_description(spec, rules_file_name)}};
  for (std::size_t b = 0; b < names.size(); ++b)
    files.emplace_back((ini.parent_path() / names[b]).string(), write_rules(spec, b));
  std::vector<std::string> written;
  for (const auto& [path, text] : files) {
    write_text_file(path, text);
    written.push_back(path);
  }
  return written;
}

}  // namespace fuzzy
