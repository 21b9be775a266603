#pragma once
// The parser of the command language: tokens to a syntax tree of statements
// (commands, set, for, include). The evaluator (app/lang/evaluator.hpp) walks the tree and
// calls a ScriptTarget with one method per command.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/lang/tokenizer.hpp"

namespace knot::app {

// An expression: a literal, a variable, an operator or a function call.
struct Expr {
  enum class Kind { Number, String, Word, Variable, Unary, Binary, Call };
  Kind kind = Kind::Number;
  Token tok;               // the literal, variable, operator or function name
  std::vector<Expr> args;  // operands or call arguments
  SourceLoc span;          // the whole expression, for messages
};

// One argument of a command: positional, or name=value.
struct Arg {
  bool named = false;
  std::string name;
  SourceLoc nameLoc;
  Expr value;
};

struct Statement;
// A sequence of statements: a script, or the body of a loop.
using Block = std::vector<Statement>;

// One statement of a script.
struct Statement {
  enum class Kind { Command, Set, For, Include };
  Kind kind = Kind::Command;
  SourceLoc loc;          // the command word or keyword
  std::string name;       // command name, variable of set, or loop variable
  SourceLoc nameLoc;      // where `name` is written
  std::vector<Arg> args;  // Command: its arguments; Set/Include: one value
  // For loops: `for v in FROM..TO [step S] { … }` or `for v in A B C { … }`.
  bool isRange = false;
  std::vector<Expr> items;  // range: from, to[, step]; list: the values
  Block body;
};

// A parsed script.
struct Script {
  SourcePtr file;
  Block statements;
};

// Parses a whole source; throws ScriptError at the first syntax error.
Script parseScript(const SourcePtr& file);

// True if `text` ends inside an open '{' block or with a '\' continuation, so a REPL
// should read another line before parsing.
bool needsMoreInput(const std::string& text);

// The REPL's entries assembled line by line: an entry is complete when no block is left
// open and its last line does not end in a backslash (or when it cannot be tokenized,
// so that the parser reports why). Each line is read once.
class EntryAssembler {
 public:
  void add(const std::string& line);
  bool complete() const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  int depth_ = 0;
  bool continued_ = false;
  bool broken_ = false;
};

}  // namespace knot::app
