/// \file io/fcl/ruleblock.cpp
/// The FCL reader's RULEBLOCKs (docs/formats-fcl.md): their operators, and each rule's tokens as
/// collected for read_rules (rules.cpp), which parses them once every variable is known.
#include "block_reader.hpp"

namespace fuzzy::fcl_format {

void BlockReader::read_ruleblock(const Token& opener) {
  RuleBlock block;
  block.where = lex_.at(opener);
  if (const Token n = lex_.peek(); n.kind == Token::Kind::word && n.line == opener.line && !is_setting(n)) {
    lex_.next();
    block.name = std::string(n.text);
  }
  optional_semicolon();
  const std::size_t index = spec_.blocks.size();
  const std::string where = block.name.empty() ? "RULEBLOCK" : "RULEBLOCK '" + block.name + "'";
  std::map<std::string, Token> seen;
  std::map<long long, Token> numbers;
  BlockOps ops;
  for (;;) {
    const Token t = lex_.next();
    if (t.kind == Token::Kind::end || is_block_keyword(t)) {
      lex_.fail(t, "missing END_RULEBLOCK (RULEBLOCK at line " + std::to_string(opener.line) + ") before " +
                       describe(t));
    }
    if (t.is("END_RULEBLOCK")) break;
    if (t.is("AND")) {
      once(seen, t, where);
      block.conjunction = read_named(names::tnorms, "AND", "t-norm");
      if (block.conjunction) ops = {true, true, lex_.at(t)};
      end_statement(last_, "AND");
    } else if (t.is("OR")) {
      once(seen, t, where);
      block.disjunction = read_named(names::snorms, "OR", "s-norm");
      if (block.disjunction) ops = {true, false, lex_.at(t)};
      end_statement(last_, "OR");
    } else if (t.is("ACT")) {
      once(seen, t, where);
      block.implication = read_named(names::tnorms, "ACT", "activation method");
      end_statement(last_, "ACT");
    } else if (t.is("ACCU")) {  // the standard's place for it; ours is per output
      once(seen, t, where);
      const std::optional<SNorm> s = read_named(names::snorms, "ACCU", "accumulation method");
      if (s) block_accu_.push_back({index, *s, t});
      end_statement(last_, "ACCU");
    } else if (t.is("ENABLED")) {
      once(seen, t, where);
      read_enabled();
    } else if (t.is("RULE")) {
      const Token num = lex_.next();
      if (num.kind == Token::Kind::word && lex_.peek().sym(":")) {  // jFuzzyLogic's rule_name : ID
        jfl();
        lex_.next();
        read_rule(t, index);
        continue;
      }
      long long n = 0;
      const auto [ptr, ec] = std::from_chars(num.text.data(), num.text.data() + num.text.size(), n);
      if (num.kind != Token::Kind::number || ec != std::errc() ||
          ptr != num.text.data() + num.text.size() || n < 0)
        lex_.fail(num, "expected the rule's number after RULE, found " + describe(num));
      if (const auto it = numbers.find(n); it != numbers.end()) {
        // jFuzzyLogic keeps a block's rules in a list (RuleBlock.rules) and evaluates every one.
        spec_.notes.push_back({"duplicate rule number " + std::to_string(n) + " in " + where + first_at(it->second) +
                                   ": both rules are read, as jFuzzyLogic reads them",
                               lex_.at(num)});
      }
      numbers.emplace(n, num);
      expect_symbol(":", "after the rule's number");
      read_rule(t, index);
    } else {
      const std::vector<std::string> known{"AND", "OR", "ACT", "ACCU", "RULE", "END_RULEBLOCK"};
      lex_.fail(t, "unexpected " + describe(t) +
                       " in RULEBLOCK (expected AND, OR, ACT, ACCU, RULE or END_RULEBLOCK)" +
                       (t.kind == Token::Kind::word ? suggest(t.text, known) : ""));
    }
  }
  optional_semicolon();
  spec_.blocks.push_back(std::move(block));
  jfl_context_.block_ops.push_back(ops);
}

/// A word that starts a RULEBLOCK setting rather than naming the block ("RULEBLOCK" alone on its
/// line is followed by them in fuzzylite's files).
bool BlockReader::is_setting(const Token& t) {
  return t.is("AND") || t.is("OR") || t.is("ACT") || t.is("ACCU") || t.is("RULE") ||
         t.is("END_RULEBLOCK") || t.is("ENABLED");
}

/// The rule's tokens: to ';' or to the end of the line, continuing on the next line when the line
/// ends inside the rule (after a connective, IS, a hedge, THEN, WITH, '(' or ',', or inside
/// parentheses).
void BlockReader::read_rule(const Token& keyword, std::size_t block) {
  PendingRule r;
  r.block = block;
  r.keyword = keyword;
  int depth = 0;
  for (;;) {
    const Token t = lex_.peek();
    if (t.kind == Token::Kind::end) break;
    if (t.sym(";")) {
      lex_.next();
      break;
    }
    if (!r.tokens.empty() && t.line != r.tokens.back().line) {
      const Token& b = r.tokens.back();
      const bool open =
          depth > 0 || b.sym("(") || b.sym(",") ||
          (b.kind == Token::Kind::word &&
           (b.is("IF") || b.is("THEN") || b.is("AND") || b.is("OR") || b.is("IS") || b.is("NOT") ||
            b.is("WITH") || b.is("VERY") || b.is("SOMEWHAT") || b.is("EXTREMELY") || b.is("SELDOM")));
      // a line that starts with THEN, AND, OR or WITH continues the rule (jFuzzyLogic's rules end at ';')
      const bool continues = t.is("THEN") || t.is("AND") || t.is("OR") || t.is("WITH");
      if ((!open && !continues) || t.is("RULE") || t.is("END_RULEBLOCK") || is_block_keyword(t)) break;
      if (t.kind == Token::Kind::word) {  // "AND : MIN" on the next line is a setting, not a continuation
        const Token n = peek_second();
        if (n.sym(":")) break;
      }
    }
    if (t.kind == Token::Kind::symbol && !t.sym("(") && !t.sym(")") && !t.sym(",")) {
      lex_.fail(t, "unexpected " + describe(t) + " in a rule");
    }
    if (r.tokens.empty() && t.line != keyword.line && (t.is("RULE") || t.is("END_RULEBLOCK"))) break;
    if (t.sym("(")) ++depth;
    if (t.sym(")")) --depth;
    r.tokens.push_back(lex_.next());
  }
  if (r.tokens.empty()) throw Error("empty rule: expected IF ... THEN ...", lex_.after(keyword));
  rules_.push_back(std::move(r));
}

Token BlockReader::peek_second() {
  // The lexer restores its state on peek; two-token lookahead by copying it.
  Lexer copy = lex_;
  copy.next();
  return copy.next();
}

}  // namespace fuzzy::fcl_format
