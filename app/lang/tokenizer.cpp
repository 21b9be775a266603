#include "app/lang/tokenizer.hpp"

#include <cctype>
#include <cstdlib>

namespace knot::app {
namespace {

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

class Lexer {
 public:
  explicit Lexer(const SourcePtr& f) : file_(f), s_(f->text) {}

  std::vector<Token> run() {
    bool space = true;  // the start of a line counts as blank
    while (i_ < s_.size()) {
      char c = s_[i_];
      if (isBlank(c)) {
        advance();
        space = true;
        continue;
      }
      if (c == '\\' && continuesLine()) {
        space = true;
        continue;
      }
      if (c == '#' && space) {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
        continue;
      }
      if (c == '\n' || c == ';') {
        Token t = start(TokenKind::Newline, space);
        t.text = c == '\n' ? "\n" : ";";
        advance();
        finish(t);
        out_.push_back(t);
        space = true;
        continue;
      }
      out_.push_back(next(space));
      space = false;
    }
    Token end = start(TokenKind::End, true);
    end.loc.length = 0;
    out_.push_back(end);
    return out_;
  }

 private:
  // "\" followed by optional blanks and a newline joins two lines.
  bool continuesLine() {
    std::size_t j = i_ + 1;
    while (j < s_.size() && isBlank(s_[j])) ++j;
    if (j < s_.size() && s_[j] != '\n') return false;
    while (i_ < j) advance();
    if (i_ < s_.size()) advance();
    return true;
  }

  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else if ((static_cast<unsigned char>(s_[i_]) & 0xC0) != 0x80) {
      ++col_;
    }
    ++i_;
    // Continuation bytes of a UTF-8 character do not move the column.
    while (i_ < s_.size() && (static_cast<unsigned char>(s_[i_]) & 0xC0) == 0x80) ++i_;
  }

  SourceLoc here() const {
    SourceLoc l;
    l.file = file_;
    l.line = line_;
    l.col = col_;
    l.offset = i_;
    return l;
  }

  Token start(TokenKind k, bool space) const {
    Token t;
    t.kind = k;
    t.loc = here();
    t.spaceBefore = space;
    return t;
  }

  void finish(Token& t) const { t.loc.length = i_ - t.loc.offset; }

  [[noreturn]] void fail(const SourceLoc& at, const std::string& msg) const { throw ScriptError(at, msg); }

  Token next(bool space) {
    char c = s_[i_];
    if (isDigit(c)) return number(space);
    if (isIdentStart(c)) return word(space);
    if (c == '"') return quoted(space);
    if (c == '\'') return raw(space);
    if (c == '$') return variable(space);
    if (c == '#') return colour(space);
    Token t = start(TokenKind::Punct, space);
    if (c == '.' && i_ + 1 < s_.size() && s_[i_ + 1] == '.') {
      advance();
      advance();
      t.text = "..";
    } else if (std::string("={}()[],+-*/%").find(c) != std::string::npos) {
      t.text = std::string(1, c);
      advance();
    } else {
      SourceLoc at = here();
      std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : "\\x" + hex(c);
      fail(at, "unexpected character '" + shown + "'");
    }
    finish(t);
    return t;
  }

  static std::string hex(char c) {
    const char* d = "0123456789abcdef";
    unsigned char u = static_cast<unsigned char>(c);
    return std::string{d[u >> 4], d[u & 15]};
  }

  // Identifier characters, with inner hyphens before a letter ("figure-eight").
  void identTail() {
    while (i_ < s_.size()) {
      if (isIdentChar(s_[i_])) {
        advance();
      } else if (s_[i_] == '-' && i_ + 1 < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_ + 1]))) {
        advance();
      } else {
        break;
      }
    }
  }

  Token word(bool space) {
    Token t = start(TokenKind::Word, space);
    identTail();
    finish(t);
    t.text = s_.substr(t.loc.offset, t.loc.length);
    return t;
  }

  Token number(bool space) {
    Token t = start(TokenKind::Number, space);
    while (i_ < s_.size() && isDigit(s_[i_])) advance();
    // A '.' belongs to the number only before a digit, so 0..359 is a range.
    if (i_ + 1 < s_.size() && s_[i_] == '.' && isDigit(s_[i_ + 1])) {
      advance();
      while (i_ < s_.size() && isDigit(s_[i_])) advance();
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      std::size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j < s_.size() && isDigit(s_[j])) {
        while (i_ < j) advance();
        while (i_ < s_.size() && isDigit(s_[i_])) advance();
      }
    }
    // Digits glued to letters make a word: 8_18, 1280x720, 3_1.
    if (i_ < s_.size() && isIdentChar(s_[i_])) {
      t.kind = TokenKind::Word;
      identTail();
    }
    finish(t);
    t.text = s_.substr(t.loc.offset, t.loc.length);
    if (t.kind == TokenKind::Number) t.number = std::strtod(t.text.c_str(), nullptr);
    return t;
  }

  // '#rrggbb' glued to what precedes it (after '=' or '(') is a colour word.
  Token colour(bool space) {
    Token t = start(TokenKind::Word, space);
    advance();
    while (i_ < s_.size() && isIdentChar(s_[i_])) advance();
    finish(t);
    t.text = s_.substr(t.loc.offset, t.loc.length);
    return t;
  }

  std::string variableName(const SourceLoc& at) {
    if (i_ >= s_.size() || !isIdentStart(s_[i_]))
      fail(at, "'$' must be followed by a variable name ($name or ${name}); write \\$ for a dollar sign");
    std::size_t b = i_;
    while (i_ < s_.size() && isIdentChar(s_[i_])) advance();
    return s_.substr(b, i_ - b);
  }

  // $name or ${name}; the caller is at '$'.
  std::string readVariable(const SourceLoc& at) {
    advance();
    if (i_ < s_.size() && s_[i_] == '{') {
      advance();
      std::string name = variableName(at);
      if (i_ >= s_.size() || s_[i_] != '}') fail(here(), "expected '}' to close '${" + name + "'");
      advance();
      return name;
    }
    return variableName(at);
  }

  Token variable(bool space) {
    Token t = start(TokenKind::Variable, space);
    t.text = readVariable(t.loc);
    finish(t);
    return t;
  }

  Token quoted(bool space) {
    Token t = start(TokenKind::String, space);
    advance();
    StringPart lit;
    lit.loc = here();
    auto flush = [&] {
      if (!lit.text.empty()) t.parts.push_back(lit);
      lit = StringPart{};
      lit.loc = here();
    };
    for (;;) {
      if (i_ >= s_.size() || s_[i_] == '\n') fail(t.loc, "unterminated string (a string ends on its line)");
      char c = s_[i_];
      if (c == '"') {
        advance();
        break;
      }
      if (c == '$') {
        flush();
        StringPart v;
        v.isVariable = true;
        v.loc = here();
        v.text = readVariable(v.loc);
        v.loc.length = i_ - v.loc.offset;
        t.parts.push_back(v);
        t.text += "${" + v.text + "}";
        lit.loc = here();
        continue;
      }
      if (c == '\\') {
        SourceLoc at = here();
        advance();
        char e = i_ < s_.size() ? s_[i_] : '\0';
        std::string decoded;
        switch (e) {
          case 'n': decoded = "\n"; break;
          case 't': decoded = "\t"; break;
          case 'r': decoded = "\r"; break;
          case '\\': decoded = "\\"; break;
          case '"': decoded = "\""; break;
          case '\'': decoded = "'"; break;
          case '$': decoded = "$"; break;
          default:
            at.length = 2;
            fail(at, std::string("unknown escape '\\") + (e == '\n' || e == '\0' ? std::string() : std::string(1, e)) +
                         "' (use \\n \\t \\r \\\\ \\\" \\' or \\$)");
        }
        advance();
        lit.text += decoded;
        t.text += decoded;
        continue;
      }
      std::size_t b = i_;
      advance();
      lit.text += s_.substr(b, i_ - b);
      t.text += s_.substr(b, i_ - b);
    }
    // Keep the literal piece whose location points inside the quotes.
    if (!lit.text.empty()) t.parts.push_back(lit);
    finish(t);
    return t;
  }

  // 'single quotes': no escapes, no variables.
  Token raw(bool space) {
    Token t = start(TokenKind::String, space);
    t.raw = true;
    advance();
    StringPart lit;
    lit.loc = here();
    while (i_ < s_.size() && s_[i_] != '\'') {
      if (s_[i_] == '\n') break;
      std::size_t b = i_;
      advance();
      lit.text += s_.substr(b, i_ - b);
    }
    if (i_ >= s_.size() || s_[i_] != '\'') fail(t.loc, "unterminated string (a string ends on its line)");
    advance();
    t.text = lit.text;
    if (!lit.text.empty()) t.parts.push_back(lit);
    finish(t);
    return t;
  }

  SourcePtr file_;
  const std::string& s_;
  std::size_t i_ = 0;
  int line_ = 1;
  int col_ = 1;
  std::vector<Token> out_;
};

}  // namespace

std::vector<Token> tokenize(const SourcePtr& file) { return Lexer(file).run(); }

std::string describeToken(const Token& t) {
  switch (t.kind) {
    case TokenKind::Word: return "word '" + t.text + "'";
    case TokenKind::Number: return "number " + t.text;
    case TokenKind::String: return "string \"" + t.text + "\"";
    case TokenKind::Variable: return "variable $" + t.text;
    case TokenKind::Punct: return "'" + t.text + "'";
    case TokenKind::Newline: return "end of line";
    case TokenKind::End: return "end of file";
  }
  return "token";
}

}  // namespace knot::app
