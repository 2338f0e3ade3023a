#pragma once
/// \file rule_parser.hpp
/// The rule language: rule text files parsed into fuzzy::Rule, resolved against the engine's
/// variables. Full description in docs/rule-language.md; the grammar, in EBNF:
///
///     file        = { line } ;
///     line        = [ rule | table ] [ comment ] newline ;
///     comment     = ( "#" | "//" ) { any character } ;
///     rule        = "if" antecedent "then" consequent [ "with" number ] ;
///     antecedent  = disjunction ;
///     disjunction = conjunction { "or" conjunction } ;
///     conjunction = primary { "and" primary } ;          (* "and" binds tighter than "or" *)
///     primary     = "(" disjunction ")" | proposition ;
///     proposition = name "is" { hedge } name
///                 | name "is" { hedge } "any" ;
///     consequent  = conclusion { "and" conclusion } ;
///     conclusion  = name "is" { hedge } name ;
///     name        = identifier | "'" { character } "'" | '"' { character } '"' ;
///                   (* a quoted name: a variable's or term's name as written, e.g. 'far left' *)
///     hedge       = "not" | "very" | "somewhat" | "extremely" | "seldom"
///                 | "power" "(" number ")" ;               (* μ^e, e > 0: MATLAB's .fis hedges *)
///     table       = "table" name "\" name "->" name [ "with" number ] newline
///                   header-row newline { table-row newline } "end" ;
///     header-row  = name { name } ;                  (* terms of the column variable *)
///     table-row   = name { cell } ;                  (* a row term, then one cell per column *)
///     cell        = name | "-" ;                     (* "-": no rule for this cell *)
///
/// Keywords are case-insensitive; variable and term names are case-sensitive. A rule may continue
/// on the next line when the line ends inside it (before "then" or after a connective).
///
/// A table block writes a two-input rule table as papers print it, rows = first variable:
///
///     table e \ de -> kp
///            NB  NS  Z   PS  PB
///       NB   ZE  PS  PS  PS  ZE
///       ...
///     end
///
/// Cell (r, c) is the rule "if e is r and de is c then kp is CELL". A table whose header names the
/// variables the other way round ("table de \ e -> kp") is read as the transposed table.
///
/// Errors throw fuzzy::Error with file, line and column (1-based), and a suggestion for unknown
/// names, e.g.
///
///     kp.rules:3:36: error: unknown term 'PX' of output 'kp' (did you mean 'PS'?)
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/rule.hpp"
#include "fuzzy/variable.hpp"

namespace fuzzy {

/// Where a rule text lies in the user's file, so that errors (and Rule::where) point into it.
struct RulePlacement {
  /// The file position of the text's first character (line_text: that line). The text's later
  /// lines are the file's next lines, from column 1.
  SourceLocation start{"<string>", 1, 1, {}};
  /// For a text assembled from several places of the file: where its pieces come from. A position
  /// inside a piece maps into it (to its first character when the piece is not `verbatim`); one
  /// between pieces, to the next piece; one after the last piece, to `end`.
  struct Piece {
    std::size_t begin = 0, end = 0;  ///< [begin, end): offsets in the text
    int line = 0, column = 0;        ///< the file position of its first character
    bool verbatim = true;            ///< the piece is the file's text, character for character
  };
  std::vector<Piece> pieces{};
  SourceLocation end{};  ///< with pieces: the position just after the text in the file
  /// With pieces: the text of the file's line n (for the caret display).
  std::function<std::string(int)> line_text{};
  std::string_view line_end = "the end of the line";  ///< how errors name a line's end
  std::string_view text_end = "the end of the file";  ///< and the text's end
};

/// Parses rule text that lies in a file at `placement`: errors carry the file's positions.
/// @throws fuzzy::Error at the first error, with its position.
std::vector<Rule> parse_rules(std::string_view text, const RulePlacement& placement,
                              std::span<const InputVariable> inputs,
                              std::span<const OutputVariable> outputs);

/// Parses rule text. `file` names the source in diagnostics. Names are resolved against `inputs`
/// and `outputs`: consequents use outputs; a condition names an input, or an output (chained
/// systems: Proposition::output, see rule.hpp) when no input has that name. Rules come out in file order; a
/// table's rules row by row, each with `where` at its cell and `text` the equivalent rule.
/// @throws fuzzy::Error at the first error, with its position.
std::vector<Rule> parse_rules(std::string_view text, std::string_view file,
                              std::span<const InputVariable> inputs,
                              std::span<const OutputVariable> outputs);

/// Reads and parses a rule file. @throws fuzzy::Error (also when the file cannot be read).
std::vector<Rule> read_rules(const std::string& path, std::span<const InputVariable> inputs,
                             std::span<const OutputVariable> outputs);

/// True for the rule language's reserved words (case-insensitive: if, then, and, or, is, with,
/// table, end and the hedges): they cannot name variables or terms.
bool is_rule_keyword(std::string_view word) noexcept;

/// The rule written back in the language with the variables' and terms' `name`s as they are, e.g.
/// "if e is NB and de is not Z then kp is PM with 0.8" (with displayed() copies: the names users
/// see, unquoted, for messages and `explain`).
std::string to_string(const Rule& rule, std::span<const InputVariable> inputs,
                      std::span<const OutputVariable> outputs);

/// The rule in the language with the names as written (display_name()), each through rule_name:
/// "if 'far left' is 'Neg.Big' then y is low". Reads back (parse_rules) to the same rule.
std::string to_source(const Rule& rule, std::span<const InputVariable> inputs,
                      std::span<const OutputVariable> outputs);

/// A name as the rule language writes it: bare when it is an identifier and no keyword, else in
/// single quotes, or double quotes when it holds a single quote (docs/rule-language.md, "Names").
/// The one quoting of names every writer uses. @throws fuzzy::Error when `name` is empty or holds
/// a line break or both quotes.
std::string rule_name(std::string_view name);

}  // namespace fuzzy
