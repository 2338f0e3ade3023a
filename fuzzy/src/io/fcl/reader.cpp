/// \file io/fcl/reader.cpp
/// IEC 61131-7 Fuzzy Control Language (docs/formats-fcl.md): a reader for the standard, fuzzylite
/// 6.0's dialect (its FclImporter and FclExporter) and jFuzzyLogic's (jfuzzylogic.cpp); the writer
/// is writer.cpp.
///
/// Reading: one lexer over the whole text (reader.hpp: keywords case-insensitive, names
/// case-sensitive; comments `//`, `#`, `(* *)`, `/* */` and fuzzylite's `%` lines are skipped in
/// Lexer::skip_blanks), one recursive-descent pass over each FUNCTION_BLOCK recording every
/// position (BlockReader: this file, variables.cpp, terms.cpp, ruleblock.cpp), then its rules.
/// Each rule is translated token by token into the native rule language (`NOT (a IS b)` and
/// `NOT a IS b` become `a is not b`, `,` between conclusions becomes `and`) and parsed with
/// fuzzy::parse_rules, given a fuzzy::RulePlacement that maps each piece of the translation to the
/// FCL token it came from (rules.cpp), so that the parser's errors carry the .fcl line and column.
/// A file may hold several function blocks (jFuzzyLogic's `fcl : (function_block)+`): all are
/// read, one is returned (ReadOptions::function_block, else the first).
#include <algorithm>

#include "block_reader.hpp"
#include "../decode.hpp"

namespace fuzzy {
namespace fcl_format {

EngineSpec BlockReader::run(const Token& start) {
  Token t = start;
  {
    const auto [raw, where] = lex_.raw_to_end_of_statement();
    spec_.name = std::string(raw);
    // The name may stand on a later line (jFuzzyLogic's `FUNCTION_BLOCK (ID)? (declaration)*`):
    // a word that does not start a block, followed by one that does (a misspelt VAR_INPUT is
    // left to the error that suggests the keyword).
    const auto names_block = [this](const Token& n) {
      if (n.kind != Token::Kind::word || is_block_keyword(n)) return false;
      const Token after = peek_second();
      return is_block_keyword(after) || after.sym(";") || after.kind == Token::Kind::end;
    };
    if (const Token n = lex_.peek(); raw.empty() && names_block(n)) {
      lex_.next();
      spec_.name = std::string(n.text);
    }
    if (spec_.name.empty()) spec_.name = std::filesystem::path(file_).stem().string();
    if (spec_.name.empty()) spec_.name = "engine";
    optional_semicolon();
  }
  for (;;) {
    t = lex_.next();
    if (t.kind == Token::Kind::end) {
      lex_.fail(t, "missing END_FUNCTION_BLOCK (the file ends inside the FUNCTION_BLOCK of line " +
                       std::to_string(start.line) + ")");
    }
    if (t.is("END_FUNCTION_BLOCK")) break;
    if (t.is("VAR_INPUT") || t.is("VAR_OUTPUT")) {
      read_declarations(t);
    } else if (t.is("FUZZIFY")) {
      read_fuzzify(t);
    } else if (t.is("DEFUZZIFY")) {
      read_defuzzify(t);
    } else if (t.is("RULEBLOCK")) {
      read_ruleblock(t);
    } else if (t.is("VAR")) {
      lex_.fail(t,
                "VAR blocks (internal variables) are not supported: declare VAR_INPUT and VAR_OUTPUT only");
    } else if (t.is("OPTION")) {
      lex_.fail(t, "OPTION blocks (manufacturer-specific settings) are not supported");
    } else {
      std::vector<std::string> known(std::begin(block_keywords), std::end(block_keywords));
      lex_.fail(t,
                "expected a block (VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK) or "
                "END_FUNCTION_BLOCK, found " +
                    describe(t) + (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
    }
  }
  optional_semicolon();
  finish();
  return std::move(spec_);
}

void BlockReader::finish() {
  const DeclaredVariable* missing = nullptr;  // the first one declared
  for (const auto& [name, d] : declared_) {
    if (!d.block && (!missing || d.name.offset < missing->name.offset)) missing = &d;
  }
  if (missing) {
    lex_.fail(missing->name, std::string(missing->output ? "output" : "input") + " '" +
                                 std::string(missing->name.text) + "' has no " +
                                 (missing->output ? "DEFUZZIFY" : "FUZZIFY") + " block");
  }
  read_rules(lex_, rules_, spec_, compat_);
  apply_block_accumulation(lex_, block_accu_, output_accu_, spec_, jfl_context_.accumulated);
  complete_de_morgan(spec_);
  if (lex_.c_comment()) jfl();
  // What fuzzylite's import implies (docs/formats-fcl.md, "Semantics").
  spec_.out_of_range = OutOfRange::extrapolate;
  spec_.conclusion_hedges = ConclusionHedges::degree;
  spec_.sugeno = SugenoSemantics::rules;
  spec_.sources = {file_};
  jfl_readings(spec_, jfl_context_, compat_);
}

}  // namespace fcl_format

namespace {

using namespace fcl_format;  // NOLINT(google-build-using-namespace)

struct ReadBlock {
  EngineSpec spec;
  Token start;  ///< its FUNCTION_BLOCK
};

std::string quoted_names(const std::vector<ReadBlock>& blocks) {
  std::string out;
  for (const ReadBlock& b : blocks) out += (out.empty() ? "'" : ", '") + b.spec.name + "'";
  return out;
}

/// The block `name` names (the last of that name, as jFuzzyLogic's map of blocks by name keeps it),
/// or the first when `name` is empty; a note names the others.
EngineSpec choose(std::vector<ReadBlock> blocks, const std::string& name, const Lexer& lex,
                  const std::string& file) {
  std::size_t chosen = 0;
  if (!name.empty()) {
    std::size_t found = blocks.size();
    for (std::size_t b = 0; b < blocks.size(); ++b)
      if (blocks[b].spec.name == name) found = b;
    if (found == blocks.size()) {
      std::vector<std::string> names;
      names.reserve(blocks.size());
      for (const ReadBlock& b : blocks) names.push_back(b.spec.name);
      const std::string hint = suggest(name, names);  // only its "did you mean": the names are listed
      throw Error("no FUNCTION_BLOCK '" + name + "' in this file (it holds " + quoted_names(blocks) + ")" +
                      (hint.find("did you mean") != std::string::npos ? hint : ""),
                  SourceLocation{file, 0, 0, {}});
    }
    chosen = found;
  }
  EngineSpec spec = std::move(blocks[chosen].spec);
  if (blocks.size() > 1) {
    spec.dialect = "jFuzzyLogic FCL";
    std::vector<ReadBlock> others;
    for (std::size_t b = 0; b < blocks.size(); ++b)
      if (b != chosen) others.push_back(std::move(blocks[b]));
    spec.notes.push_back({"the file holds " + std::to_string(others.size() + 1) + " function blocks: read '" +
                              spec.name + "'" + (name.empty() ? " (the first)" : "") + ", not " +
                              quoted_names(others) + " (--block NAME reads another)",
                          lex.at(blocks[chosen].start)});
  }
  return spec;
}

}  // namespace

EngineSpec read_fcl(std::string_view bytes, const std::string& file, const ReadOptions& options) {
  return detail::read_engine_text(bytes, file, options, [&](const std::string& text) {  // decode.hpp
    Lexer lex(text, file);
    Token t = lex.next();
    if (t.kind == Token::Kind::end) lex.fail(t, "empty file: expected FUNCTION_BLOCK");
    if (!t.is("FUNCTION_BLOCK")) {
      lex.fail(t, "expected FUNCTION_BLOCK at the start of the file, found " + describe(t) +
                      (t.kind == Token::Kind::word ? suggest(t.text, std::vector<std::string>{"FUNCTION_BLOCK"}) : ""));
    }
    std::vector<ReadBlock> blocks;
    for (;;) {
      blocks.push_back({BlockReader(lex, file, options.compat == "jfuzzylogic").run(t), t});
      t = lex.next();
      if (t.kind == Token::Kind::end) break;
      if (!t.is("FUNCTION_BLOCK")) {
        lex.fail(t, "unexpected " + describe(t) + " after END_FUNCTION_BLOCK (expected another FUNCTION_BLOCK or "
                                                    "the end of the file)");
      }
    }
    return choose(std::move(blocks), options.function_block, lex, file);
  });
}

EngineSpec read_fcl_file(const std::string& path, const ReadOptions& options) {
  // The file's text, as read_fcl reads it.
  return read_fcl(read_text_file(path, "FCL file"), path, options);
}

}  // namespace fuzzy
