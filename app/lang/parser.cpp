#include "app/lang/parser.hpp"

#include "app/exec/values.hpp"

#include <algorithm>

namespace knot::app {
namespace {

class Parser {
 public:
  explicit Parser(const SourcePtr& f) : toks_(tokenize(f)) {}

  Script run(const SourcePtr& f) {
    Script s;
    s.file = f;
    s.statements = block(false);
    return s;
  }

 private:
  const Token& peek(std::size_t ahead = 0) const { return toks_[std::min(pos_ + ahead, toks_.size() - 1)]; }
  const Token& take() {
    const Token& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool atLineEnd() const {
    const Token& t = peek();
    return t.kind == TokenKind::Newline || t.kind == TokenKind::End || t.isPunct("}");
  }
  void skipNewlines() {
    while (peek().kind == TokenKind::Newline) take();
  }
  [[noreturn]] void fail(const Token& at, const std::string& msg) const { throw ScriptError(at.loc, msg); }

  // Counts nesting (blocks, parentheses, signs) while a construct is parsed, so that no
  // script can exhaust the stack: deeper than kMaxNesting is an error.
  struct Nest {
    Parser& p;
    explicit Nest(Parser& parser) : p(parser) {
      if (++p.depth_ > kMaxNesting)
        p.fail(p.peek(), "the script nests blocks, parentheses or signs deeper than the limit of " +
                             std::to_string(kMaxNesting));
    }
    ~Nest() { --p.depth_; }
  };

  // The end of a statement: a newline, ';', the end, or a '}' closing the block.
  void endOfStatement(const char* what) {
    if (!atLineEnd()) fail(peek(), "unexpected " + describeToken(peek()) + " after " + what);
  }

  Block block(bool braced) {
    Nest nest(*this);
    Block out;
    for (;;) {
      skipNewlines();
      const Token& t = peek();
      if (t.kind == TokenKind::End) {
        if (braced) fail(t, "missing '}' at the end of the file to close a block");
        return out;
      }
      if (t.isPunct("}")) {
        if (!braced) fail(t, "'}' without a matching '{'");
        take();
        return out;
      }
      out.push_back(statement());
    }
  }

  Statement statement() {
    const Token& t = peek();
    if (t.kind != TokenKind::Word)
      fail(t, "expected a command at the start of a statement, found " + describeToken(t));
    if (t.text == "set") return setStatement();
    if (t.text == "for") return forStatement();
    if (t.text == "include") return includeStatement();
    return command();
  }

  Statement command() {
    const Token& w = take();
    Statement s;
    s.kind = Statement::Kind::Command;
    s.loc = w.loc;
    s.name = w.text;
    s.nameLoc = w.loc;
    while (!atLineEnd()) {
      Arg a;
      const Token& t = peek();
      if (t.kind == TokenKind::Word && peek(1).isPunct("=")) {
        a.named = true;
        a.name = t.text;
        a.nameLoc = t.loc;
        take();
        const Token& eq = take();
        if (atLineEnd()) fail(eq, "option '" + a.name + "' needs a value after '='");
      } else if (t.isPunct("=")) {
        fail(t, "'=' must follow an option name (name=value)");
      }
      a.value = expression();
      s.args.push_back(std::move(a));
    }
    return s;
  }

  Statement setStatement() {
    Statement s;
    s.kind = Statement::Kind::Set;
    s.loc = take().loc;
    const Token& n = peek();
    if (n.kind != TokenKind::Word || n.text.find('-') != std::string::npos)
      fail(n, "'set' needs a variable name (letters, digits and _), found " + describeToken(n));
    s.name = n.text;
    s.nameLoc = n.loc;
    take();
    if (!peek().isPunct("=")) fail(peek(), "expected '=' after 'set " + s.name + "'");
    const Token& eq = take();
    if (atLineEnd()) fail(eq, "'set " + s.name + " =' needs a value");
    Arg a;
    a.value = expression();
    s.args.push_back(std::move(a));
    endOfStatement("the value of 'set'");
    return s;
  }

  Statement includeStatement() {
    Statement s;
    s.kind = Statement::Kind::Include;
    const Token& kw = take();
    s.loc = kw.loc;
    if (atLineEnd()) fail(kw, "'include' needs a file name: include \"file.kb\"");
    Arg a;
    a.value = expression();
    s.args.push_back(std::move(a));
    endOfStatement("the file name of 'include'");
    return s;
  }

  Statement forStatement() {
    Statement s;
    s.kind = Statement::Kind::For;
    s.loc = take().loc;
    const Token& v = peek();
    if (v.kind != TokenKind::Word || v.text.find('-') != std::string::npos)
      fail(v, "'for' needs a loop variable name, found " + describeToken(v));
    s.name = v.text;
    s.nameLoc = v.loc;
    take();
    if (!peek().is(TokenKind::Word, "in")) fail(peek(), "expected 'in' after 'for " + s.name + "'");
    take();
    if (peek().isPunct("{") || atLineEnd()) fail(peek(), "expected a range (0..359 step 5) or a list of values");
    Expr first = expression();
    if (peek().isPunct("..")) {
      take();
      s.isRange = true;
      s.items.push_back(std::move(first));
      if (peek().isPunct("{") || atLineEnd()) fail(peek(), "expected the end of the range after '..'");
      s.items.push_back(expression());
      if (peek().is(TokenKind::Word, "step")) {
        const Token& st = take();
        if (peek().isPunct("{") || atLineEnd()) fail(st, "'step' needs a number");
        s.items.push_back(expression());
      }
    } else {
      s.items.push_back(std::move(first));
      while (!peek().isPunct("{") && !atLineEnd()) s.items.push_back(expression());
    }
    skipNewlines();
    if (!peek().isPunct("{")) fail(peek(), "expected '{' to open the body of the loop");
    take();
    s.body = block(true);
    endOfStatement("the '}' of a loop");
    return s;
  }

  // Expressions. A '+' or '-' with a blank before it and none after starts a new
  // argument ("size 640 -480" is two numbers); otherwise it is binary.
  bool binaryAhead(const char* const* ops) const {
    const Token& t = peek();
    if (t.kind != TokenKind::Punct) return false;
    for (const char* const* o = ops; *o; ++o) {
      if (t.text != *o) continue;
      if ((t.text == "-" || t.text == "+") && t.spaceBefore && !peek(1).spaceBefore) return false;
      return true;
    }
    return false;
  }

  static SourceLoc spanOf(const SourceLoc& a, const SourceLoc& b) {
    SourceLoc s = a;
    if (a.file == b.file && a.line == b.line && b.offset >= a.offset) s.length = b.offset + b.length - a.offset;
    return s;
  }

  Expr binary(Expr lhs, const Token& op, Expr rhs) {
    Expr e;
    e.kind = Expr::Kind::Binary;
    e.tok = op;
    e.span = spanOf(lhs.span, rhs.span);
    e.args.push_back(std::move(lhs));
    e.args.push_back(std::move(rhs));
    return e;
  }

  // A chain of binary operators nests its tree one level per operator: at most
  // kMaxOperators in one expression.
  static constexpr int kMaxOperators = 1000;
  void countOperator(int& n, const Token& op) const {
    if (++n > kMaxOperators)
      fail(op, "the expression has more than " + std::to_string(kMaxOperators) + " operators");
  }

  Expr expression() {
    Nest nest(*this);
    static const char* const kAdd[] = {"+", "-", nullptr};
    Expr lhs = term();
    int n = 0;
    while (binaryAhead(kAdd)) {
      const Token& op = take();
      countOperator(n, op);
      lhs = binary(std::move(lhs), op, term());
    }
    return lhs;
  }

  Expr term() {
    static const char* const kMul[] = {"*", "/", "%", nullptr};
    Expr lhs = unary();
    int n = 0;
    while (binaryAhead(kMul)) {
      const Token& op = take();
      countOperator(n, op);
      lhs = binary(std::move(lhs), op, unary());
    }
    return lhs;
  }

  Expr unary() {
    const Token& t = peek();
    if (t.isPunct("-") || t.isPunct("+")) {
      Nest nest(*this);
      take();
      Expr inner = unary();
      Expr e;
      e.kind = Expr::Kind::Unary;
      e.tok = t;
      e.span = spanOf(t.loc, inner.span);
      e.args.push_back(std::move(inner));
      return e;
    }
    return primary();
  }

  Expr primary() {
    const Token& t = peek();
    Expr e;
    e.tok = t;
    e.span = t.loc;
    switch (t.kind) {
      case TokenKind::Number: e.kind = Expr::Kind::Number; take(); return e;
      case TokenKind::String: e.kind = Expr::Kind::String; take(); return e;
      case TokenKind::Variable: e.kind = Expr::Kind::Variable; take(); return e;
      case TokenKind::Word:
        take();
        if (peek().isPunct("(") && !peek().spaceBefore) return call(std::move(e));
        e.kind = Expr::Kind::Word;
        return e;
      case TokenKind::Punct:
        if (t.isPunct("(")) {
          take();
          Expr inner = expression();
          if (!peek().isPunct(")")) fail(peek(), "expected ')' to close '(' at " + t.loc.str());
          e = std::move(inner);
          e.span = spanOf(t.loc, take().loc);
          return e;
        }
        break;
      default: break;
    }
    fail(t, "expected a value, found " + describeToken(t));
  }

  Expr call(Expr fn) {
    fn.kind = Expr::Kind::Call;
    take();  // '('
    if (!peek().isPunct(")")) {
      for (;;) {
        fn.args.push_back(expression());
        if (peek().isPunct(",")) {
          take();
          continue;
        }
        break;
      }
    }
    if (!peek().isPunct(")")) fail(peek(), "expected ',' or ')' in the call of " + fn.tok.text + "()");
    fn.span = spanOf(fn.tok.loc, take().loc);
    return fn;
  }

  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Script parseScript(const SourcePtr& file) { return Parser(file).run(file); }

void EntryAssembler::add(const std::string& line) {
  if (!text_.empty()) text_ += '\n';
  text_ += line;
  // A trailing backslash continues the line; the rest of the line is read on its own
  // (strings and comments end on their line), so each line is tokenized once.
  const std::size_t e = line.find_last_not_of(" \t\r");
  continued_ = e != std::string::npos && line[e] == '\\';
  if (broken_) return;
  try {
    for (const Token& t : tokenize(makeSource("<input>", continued_ ? line.substr(0, e) : line))) {
      if (t.isPunct("{")) ++depth_;
      if (t.isPunct("}")) --depth_;
    }
  } catch (const ScriptError&) {
    broken_ = true;  // the parser reports it
  }
}

bool EntryAssembler::complete() const { return broken_ || (depth_ <= 0 && !continued_); }

bool needsMoreInput(const std::string& text) {
  EntryAssembler a;
  std::size_t start = 0;
  for (;;) {
    const std::size_t nl = text.find('\n', start);
    a.add(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return !a.complete();
}

}  // namespace knot::app
