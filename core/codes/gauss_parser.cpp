#include "core/codes/gauss_parser.hpp"

#include <cctype>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace knot::core {
namespace {

struct Token {
  std::string_view text;
  std::size_t offset = 0;
};

bool isSeparator(char c) {
  return std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '{' || c == '}' || c == '[' ||
         c == ']' || c == '(' || c == ')';
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (isSeparator(s[i])) { ++i; continue; }
    std::size_t b = i;
    while (i < s.size() && !isSeparator(s[i])) ++i;
    out.push_back({s.substr(b, i - b), b});
  }
  return out;
}

bool allDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// Reads a positive label; false if it does not fit.
bool readLabel(std::string_view digits, int& out) {
  if (!allDigits(digits) || digits.size() > 6) return false;
  out = std::atoi(std::string(digits).c_str());
  return out > 0;
}

enum class TokKind { Paper, OverUnder, Integer, Bad };

TokKind classify(std::string_view t) {
  if (t.size() >= 2 && (t.back() == '+' || t.back() == '-')) {
    std::string_view d = t.substr(0, t.size() - 1);
    if (!d.empty() && d.back() == '^') d.remove_suffix(1);
    if (allDigits(d)) return TokKind::Paper;
  }
  if (t.size() >= 2 && (t[0] == 'O' || t[0] == 'o' || t[0] == 'U' || t[0] == 'u') && allDigits(t.substr(1)))
    return TokKind::OverUnder;
  std::string_view d = t;
  if (!d.empty() && (d[0] == '-' || d[0] == '+')) d.remove_prefix(1);
  if (allDigits(d)) return TokKind::Integer;
  return TokKind::Bad;
}

const char* kindName(TokKind k) {
  switch (k) {
    case TokKind::Paper: return "paper notation (3+)";
    case TokKind::OverUnder: return "O/U notation (O3)";
    case TokKind::Integer: return "integers";
    case TokKind::Bad: return "unknown";
  }
  return "";
}

// Re-runs validation on token positions so that the error points at a token.
std::optional<Error> validateAt(const std::vector<Pass>& passes, const std::vector<Token>& toks) {
  std::map<int, std::vector<std::size_t>> where;
  for (std::size_t i = 0; i < passes.size(); ++i) {
    auto& w = where[passes[i].label];
    w.push_back(i);
    if (w.size() == 3)
      return Error::at(toks[i].offset, toks[i].text.size(),
                       "crossing " + std::to_string(passes[i].label) + " appears three or more times");
    if (w.size() == 2 && passes[w[0]].over == passes[i].over)
      return Error::at(toks[i].offset, toks[i].text.size(),
                       "crossing " + std::to_string(passes[i].label) + " is passed " +
                           (passes[i].over ? "over" : "under") + " twice");
  }
  for (const auto& [label, w] : where)
    if (w.size() == 1)
      return Error::at(toks[w[0]].offset, toks[w[0]].text.size(),
                       "crossing " + std::to_string(label) + " appears only once");
  return std::nullopt;
}

struct Lexed {
  std::vector<Token> tokens;
  TokKind kind = TokKind::Bad;
};

Result<Lexed> lex(std::string_view text) {
  Lexed lx;
  lx.tokens = tokenize(text);
  if (lx.tokens.size() > 2 * kMaxCrossings)
    return Error::at(0, 0, "the code has " + std::to_string(lx.tokens.size()) + " entries, more than the limit of " +
                               std::to_string(2 * kMaxCrossings) + " (" + std::to_string(kMaxCrossings) + " crossings)");
  if (lx.tokens.empty()) return Error::at(0, 0, "empty code: a knot needs at least one crossing");
  for (const Token& t : lx.tokens) {
    TokKind k = classify(t.text);
    if (k == TokKind::Bad)
      return Error::at(t.offset, t.text.size(),
                       "unknown token '" + shown(t.text, 40) + "': expected a pass such as 3+, 3^-, O3, U3 or -3")
          .about(ErrorSubject::UnknownToken);
    if (lx.kind == TokKind::Bad) lx.kind = k;
    else if (k != lx.kind)
      return Error::at(t.offset, t.text.size(),
                       "notations mixed in one code: '" + shown(t.text, 40) + "' is " + kindName(k) +
                           " but the code began in " + kindName(lx.kind));
  }
  return lx;
}

Result<std::vector<int>> readIntegers(const std::vector<Token>& toks) {
  std::vector<int> v;
  for (const Token& t : toks) {
    std::string_view d = t.text;
    bool neg = false;
    if (d[0] == '-' || d[0] == '+') { neg = d[0] == '-'; d.remove_prefix(1); }
    int x = 0;
    if (!readLabel(d, x))
      return Error::at(t.offset, t.text.size(),
                       "'" + shown(t.text, 40) + "' is not a label: labels are whole numbers from 1 to 999999");
    v.push_back(neg ? -x : x);
  }
  return v;
}

// Passes of paper or O/U tokens, or signed integers.
Result<std::vector<Pass>> readPasses(const Lexed& lx) {
  std::vector<Pass> passes;
  if (lx.kind == TokKind::Integer) {
    auto ints = readIntegers(lx.tokens);
    if (!ints) return ints.error();
    for (int x : ints.value()) passes.push_back({std::abs(x), x > 0});
    return passes;
  }
  for (const Token& t : lx.tokens) {
    std::string_view d = t.text;
    Pass p;
    if (lx.kind == TokKind::Paper) {
      p.over = d.back() == '+';
      d.remove_suffix(1);
      if (d.back() == '^') d.remove_suffix(1);
    } else {
      p.over = d[0] == 'O' || d[0] == 'o';
      d.remove_prefix(1);
    }
    if (!readLabel(d, p.label))
      return Error::at(t.offset, t.text.size(),
                       "'" + shown(t.text, 40) + "': crossing labels are whole numbers from 1 to 999999");
    passes.push_back(p);
  }
  return passes;
}

bool looksLikeDT(const std::vector<int>& v) {
  // DT entries are all even; a signed Gauss code has odd labels (label 1 at least,
  // once normalised). An all-even list is read as DT and checked as such.
  for (int x : v)
    if (x % 2 != 0) return false;
  return true;
}

}  // namespace

Result<ClosedGaussCode> closedCodeFromDT(const std::vector<int>& dt) {
  const int n = static_cast<int>(dt.size());
  if (n == 0) return Error::input("empty DT code");
  // Pairing (2i-1, |a_i|): passes 2i-1 and |a_i| are the two visits of crossing i.
  std::vector<int> crossingAt(2 * n + 1, 0);
  std::vector<bool> overAt(2 * n + 1, false);
  for (int i = 0; i < n; ++i) {
    int odd = 2 * i + 1, even = std::abs(dt[i]);
    if (even % 2 != 0 || even < 2 || even > 2 * n || crossingAt[even] != 0)
      return Error::input("DT code is not a permutation of the even numbers 2.." + std::to_string(2 * n) +
                          " (entry " + std::to_string(i + 1) + " is " + std::to_string(dt[i]) + ")");
    crossingAt[odd] = crossingAt[even] = i + 1;
    // Alternating convention: odd passes over, even under; a negative entry flips both.
    bool oddOver = dt[i] > 0;
    overAt[odd] = oddOver;
    overAt[even] = !oddOver;
  }
  std::vector<Pass> passes;
  for (int pos = 1; pos <= 2 * n; ++pos) passes.push_back({crossingAt[pos], overAt[pos]});
  return ClosedGaussCode::fromPasses(std::move(passes));
}

Result<ClosedGaussCode> parseDTCode(std::string_view text) {
  auto lx = lex(text);
  if (!lx) return lx.error();
  if (lx->kind != TokKind::Integer)
    return Error::at(lx->tokens[0].offset, lx->tokens[0].text.size(), "a DT code is a list of even integers");
  auto ints = readIntegers(lx->tokens);
  if (!ints) return ints.error();
  const auto& v = ints.value();
  const int n = static_cast<int>(v.size());
  std::set<int> seen;
  for (int i = 0; i < n; ++i) {
    const Token& t = lx->tokens[i];
    int a = std::abs(v[i]);
    if (a % 2 != 0)
      return Error::at(t.offset, t.text.size(), "DT entry " + shown(t.text, 40) + " is odd: DT codes list even numbers");
    if (a > 2 * n)
      return Error::at(t.offset, t.text.size(),
                       "DT entry " + shown(t.text, 40) + " exceeds 2n = " + std::to_string(2 * n) +
                           ": not a permutation of the even numbers 2.." + std::to_string(2 * n));
    if (!seen.insert(a).second)
      return Error::at(t.offset, t.text.size(),
                       "DT entry " + shown(t.text, 40) + " repeats: not a permutation of the even numbers 2.." +
                           std::to_string(2 * n));
  }
  auto closed = closedCodeFromDT(v);
  if (!closed) {
    Error e = closed.error();
    e.offset = lx->tokens[0].offset;
    return e;
  }
  return closed;
}

Result<GaussCode> cutClosedCode(const ClosedGaussCode& closed, std::size_t cut) {
  if (closed.size() == 0) return Error::input("the code has no pass to cut at").about(ErrorSubject::Cut);
  if (cut >= closed.size())
    return Error::input("cut point " + std::to_string(cut) + " is out of range 0.." +
                        std::to_string(closed.size() - 1))
        .about(ErrorSubject::Cut);
  return closed.cut(cut);
}

Result<ParsedCode> parseKnotCode(std::string_view text, std::size_t cut) {
  auto lx = lex(text);
  if (!lx) return lx.error();
  ParsedCode out;
  if (lx->kind == TokKind::Integer) {
    auto ints = readIntegers(lx->tokens);
    if (!ints) return ints.error();
    if (looksLikeDT(ints.value())) {
      auto closed = parseDTCode(text);
      if (!closed) return closed.error();
      out.format = CodeFormat::DT;
      out.closed = closed.value();
    } else {
      auto passes = readPasses(lx.value());
      if (!passes) return passes.error();
      if (auto e = validateAt(passes.value(), lx->tokens)) return *e;
      auto closed = ClosedGaussCode::fromPasses(passes.value());
      if (!closed) return closed.error();
      out.format = CodeFormat::Signed;
      out.closed = closed.value();
    }
    auto open = cutClosedCode(*out.closed, cut);
    if (!open) return open.error();
    out.open = open.value();
    return out;
  }
  auto passes = readPasses(lx.value());
  if (!passes) return passes.error();
  if (auto e = validateAt(passes.value(), lx->tokens)) return *e;
  auto code = GaussCode::fromPasses(passes.value());
  if (!code) return code.error();
  out.format = lx->kind == TokKind::Paper ? CodeFormat::Paper : CodeFormat::OverUnder;
  out.open = code.value().normalized();
  if (cut != 0) {
    // An open string is cut through its closure.
    auto open = cutClosedCode(out.open.closure(), cut);
    if (!open) return open.error();
    out.open = open.value();
  }
  return out;
}

Result<GaussCode> parseGaussCode(std::string_view text) {
  auto lx = lex(text);
  if (!lx) return lx.error();
  auto passes = readPasses(lx.value());
  if (!passes) return passes.error();
  if (auto e = validateAt(passes.value(), lx->tokens)) return *e;
  return GaussCode::fromPasses(passes.value());
}

}  // namespace knot::core
