#include "document.hpp"

// Boost.PropertyTree's JSON parser includes the deprecated <boost/bind.hpp>; keep it quiet.
#ifndef BOOST_BIND_GLOBAL_PLACEHOLDERS
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#endif
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../../text.hpp"
#include "../lex.hpp"
#include "fuzzy/io/ini.hpp"

namespace fuzzy::description {
namespace {

using detail::lowercase;
using lex::to_int;

/// INI through fuzzy::ini (which keeps every position), turned into the common tree layout.
Document parse_ini(const std::string& file, const std::string& text) {
  ini::Document parsed = ini::parse(text, file);
  Document doc;
  doc.file = file;
  doc.positions = true;
  doc.lines = std::move(parsed.lines);
  for (const ini::Section& s : parsed.sections) {
    ptree* section = &doc.tree.push_back(ptree::value_type(s.name, ptree()))->second;
    doc.origins[section] = Origin{s.line, s.column, s.name_column, 0};
    for (const ini::Entry& e : s.entries) {
      ptree& node = section->push_back(ptree::value_type(e.key, ptree(e.value)))->second;
      doc.origins[&node] = Origin{e.line, e.key_column, e.name_column, e.value_column};
    }
  }
  return doc;
}

[[noreturn]] void fail_at_path(const std::string& file, const std::string& path, const std::string& message) {
  throw Error(path + ": " + message, SourceLocation{file, 0, 0, {}});
}

bool is_array(const ptree& node) {
  if (node.empty()) return false;
  return std::all_of(node.begin(), node.end(), [](const ptree::value_type& c) { return c.first.empty(); });
}

/// JSON: {"engine": {...}, "input e": {"range": "-1 1", "term NB": "triangle -1.5 -1 -0.5"}}.
/// Arrays are accepted for values: words are joined with spaces ("range": [-1, 1]), "rules" files
/// with commas, and each element of "rule" is one rule.
ptree normalize_json(const ptree& raw, const std::string& file) {
  ptree out;
  for (const auto& [section, body] : raw) {
    if (section.empty()) fail_at_path(file, "(top level)", "expected an object of sections, not an array");
    if (body.empty() && !body.data().empty())
      fail_at_path(file, section, "expected a section (an object of keys), not a value");
    if (is_array(body)) fail_at_path(file, section, "expected a section (an object of keys), not an array");
    ptree& sec = out.push_back(ptree::value_type(section, ptree()))->second;
    for (const auto& [key, value] : body) {
      const std::string path = section + "." + key;
      if (value.empty()) {
        sec.push_back(ptree::value_type(key, ptree(value.data())));
        continue;
      }
      if (!is_array(value)) fail_at_path(file, path, "expected a value or an array of values, not an object");
      std::vector<std::string> items;
      for (const auto& item : value) {
        if (!item.second.empty()) fail_at_path(file, path, "expected an array of plain values");
        items.push_back(item.second.data());
      }
      if (key == "rule") {
        for (const std::string& r : items) sec.push_back(ptree::value_type(key, ptree(r)));
        continue;
      }
      std::string joined;
      for (const std::string& s : items) {
        if (!joined.empty()) joined += key == "rules" ? ", " : " ";
        joined += s;
      }
      sec.push_back(ptree::value_type(key, ptree(joined)));
    }
  }
  return out;
}

/// The name="..." attribute of an XML element, appended to its tag ("input" -> "input e").
std::string xml_key(const std::string& tag, const ptree& element, const std::string& file,
                    const std::string& path) {
  const auto attrs = element.get_child_optional("<xmlattr>");
  if (!attrs) return tag;
  std::string key = tag;
  for (const auto& [attr, value] : *attrs) {
    if (attr != "name") fail_at_path(file, path, "unknown attribute '" + attr + "' (only 'name' is allowed)");
    key += " " + value.data();
  }
  return key;
}

/// XML: <fuzzy><engine><name>kp</name>...</engine><input name="e"><range>-1 1</range>
/// <term name="NB">triangle -1.5 -1 -0.5</term></input>...</fuzzy>. The root's tag is free.
ptree normalize_xml(const ptree& raw, const std::string& file) {
  const ptree* root = nullptr;
  for (const auto& [tag, element] : raw) {
    if (tag == "<xmlcomment>") continue;
    if (root != nullptr) fail_at_path(file, tag, "expected a single root element");
    root = &element;
  }
  if (root == nullptr) fail_at_path(file, "(document)", "no root element");
  ptree out;
  for (const auto& [tag, element] : *root) {
    if (tag == "<xmlcomment>") continue;
    if (tag == "<xmlattr>") fail_at_path(file, "(root)", "the root element takes no attributes");
    const std::string section = xml_key(tag, element, file, tag);
    ptree& sec = out.push_back(ptree::value_type(section, ptree()))->second;
    for (const auto& [child_tag, child] : element) {
      if (child_tag == "<xmlattr>" || child_tag == "<xmlcomment>") continue;
      const std::string path = section + "." + child_tag;
      const std::string key = xml_key(child_tag, child, file, path);
      for (const auto& [grandchild, unused] : child) {
        if (grandchild != "<xmlattr>" && grandchild != "<xmlcomment>")
          fail_at_path(file, section + "." + key, "expected text, found element <" + grandchild + ">");
      }
      sec.push_back(ptree::value_type(key, ptree(child.data())));
    }
  }
  return out;
}

}  // namespace

Format format_of(const std::string& path) {
  const std::string ext = lowercase(std::filesystem::path(path).extension().string());
  return ext == ".json" ? Format::json : ext == ".xml" ? Format::xml : Format::ini;
}

Document parse_document(const std::string& path, const std::string& text, Format format) {
  if (format == Format::ini) return parse_ini(path, text);

  Document doc;
  doc.file = path;
  doc.lines = lex::split_lines(text);
  // A UTF-8 byte order mark is accepted as in INI files (Boost's parsers reject it).
  std::istringstream in(text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text);
  ptree raw;
  try {
    if (format == Format::json) {
      boost::property_tree::read_json(in, raw);
      doc.tree = normalize_json(raw, path);
    } else {
      namespace xml = boost::property_tree::xml_parser;
      xml::read_xml(in, raw, xml::no_comments | xml::trim_whitespace);
      doc.tree = normalize_xml(raw, path);
    }
  } catch (const boost::property_tree::file_parser_error& e) {
    throw Error(e.message(), doc.at(to_int(e.line()), 0));
  }
  return doc;
}

}  // namespace fuzzy::description
