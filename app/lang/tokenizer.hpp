#pragma once
// The tokenizer of the knotbench command language (docs/language.md): every token
// carries its file:line:col.

#include <string>
#include <vector>

#include "app/lang/source.hpp"

namespace knot::app {

// What a token is.
enum class TokenKind {
  Word,      // overhand, figure-eight, rope, 8_18, 1280x720, #ff8800
  Number,    // 12, 0.5, 1e-3
  String,    // "text with $vars and \n escapes" or 'raw text'
  Variable,  // $name or ${name}
  Punct,     // = { } ( ) [ ] , + - * / % ..
  Newline,   // end of a line, or ';'
  End,       // end of the file
};

// A piece of a double-quoted string: literal text or a $variable to interpolate.
struct StringPart {
  bool isVariable = false;
  std::string text;  // the literal text, or the variable's name
  SourceLoc loc;     // where the piece starts
};

// One token and where it was read.
struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;  // Word/Punct: as written; Variable: the name; String: the decoded text
                     // with variables left as written; Number: as written
  double number = 0;                // Number: its value
  std::vector<StringPart> parts;    // String: literal pieces and variables, in order
  SourceLoc loc;                    // first character; loc.length covers the token
  bool spaceBefore = false;         // preceded by blanks (or at the start of a line)
  bool raw = false;                 // String: 'single-quoted' (no variables, no templates)

  bool is(TokenKind k, const char* t) const { return kind == k && text == t; }
  bool isPunct(const char* t) const { return is(TokenKind::Punct, t); }
};

// Splits a script into tokens. Comments run from '#' (at the start of a line or after
// blanks) to the end of the line; '\' at the end of a line joins it to the next.
// Throws ScriptError, located, for a malformed token.
std::vector<Token> tokenize(const SourcePtr& file);

// A readable name for a token in messages: "word 'rope'", "end of line", "'='".
std::string describeToken(const Token& t);

}  // namespace knot::app
