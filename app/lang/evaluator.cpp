#include "app/lang/evaluator.hpp"

#include "app/exec/values.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace knot::app {

namespace fs = std::filesystem;

namespace {
// The widest field and the longest precision a template conversion may ask for.
constexpr long kMaxField = 100;
}  // namespace

Evaluator::Evaluator(ScriptTarget& target, EvalOptions options) : target_(target), opt_(options) {
  vars_["pi"] = Value::makeNumber(M_PI);
}

void Evaluator::overrideVariable(const std::string& name, Value v) {
  overrides_[name] = v;
  vars_[name] = std::move(v);
}

void Evaluator::setVariable(const std::string& name, Value v) {
  if (overrides_.count(name)) return;
  vars_[name] = std::move(v);
}

const Value* Evaluator::variable(const std::string& name) const {
  auto it = vars_.find(name);
  return it == vars_.end() ? nullptr : &it->second;
}

void Evaluator::clearDiagnostics() {
  diags_.clear();
  stopped_ = false;
  stopCode_ = 0;
}

int Evaluator::exitCode() const {
  if (stopCode_ != 0) return stopCode_;
  int code = 0;
  for (const Diagnostic& d : diags_) {
    int c = d.exitCode();
    // A script or runtime error outranks a failed expectation.
    if (code == 0 || (code == 1 && c != 1)) code = c;
  }
  return code;
}

void Evaluator::record(Diagnostic d) {
  for (auto it = context_.rbegin(); it != context_.rend(); ++it) d.notes.emplace_back(it->loc, it->note);
  // In check mode a loop repeats its errors: keep each one once.
  for (const Diagnostic& old : diags_)
    if (old.message == d.message && old.loc.str() == d.loc.str()) return;
  if (d.kind != DiagnosticKind::Mismatch) {
    std::size_t errors = 0;
    for (const Diagnostic& old : diags_) errors += old.kind != DiagnosticKind::Mismatch;
    if (!opt_.keepGoing || errors + 1 >= opt_.maxErrors) {
      stopped_ = true;
      stopCode_ = d.exitCode();
    }
  }
  diags_.push_back(d);
  if (onDiag_) onDiag_(diags_.back());
}

bool Evaluator::shouldStop() const { return stopped_; }

bool Evaluator::runFile(const std::string& path) {
  auto src = loadSourceFile(path);
  if (!src) {
    record(Diagnostic{src.error().userSide() ? DiagnosticKind::Script : DiagnosticKind::Runtime, {},
                      "cannot read script: " + src.error().message, {}});
    return false;
  }
  return runSource(*src);
}

bool Evaluator::runSource(const SourcePtr& source) {
  // A script read from a file joins the include stack, so that including itself is a cycle.
  std::error_code ec;
  const bool isFile = !source->name.empty() && source->name[0] != '<' && fs::is_regular_file(source->name, ec);
  if (isFile) includeStack_.push_back(fs::weakly_canonical(source->name, ec).string());
  bool ok = runScript(source, {});
  if (isFile) includeStack_.pop_back();
  return ok;
}

bool Evaluator::runScript(const SourcePtr& src, const SourceLoc& includedFrom) {
  std::size_t before = diags_.size();
  Script script;
  try {
    script = parseScript(src);
  } catch (const ScriptError& e) {
    record(e.diagnostic());
    return false;
  }
  (void)includedFrom;
  runBlock(script.statements);
  for (std::size_t i = before; i < diags_.size(); ++i)
    if (diags_[i].kind != DiagnosticKind::Mismatch) return false;
  return diags_.size() == before;
}

void Evaluator::runBlock(const Block& b) {
  for (const Statement& s : b) {
    if (shouldStop()) return;
    try {
      runStatement(s);
    } catch (const ScriptError& e) {
      record(e.diagnostic());
    } catch (const std::exception& e) {
      record(Diagnostic{DiagnosticKind::Runtime, s.loc, std::string("internal error: ") + e.what(), {}});
    }
  }
}

void Evaluator::runStatement(const Statement& s) {
  switch (s.kind) {
    case Statement::Kind::Command: runCommand(s); return;
    case Statement::Kind::Set: {
      Value v = eval(s.args.at(0).value);
      setVariable(s.name, v);
      return;
    }
    case Statement::Kind::For: runFor(s); return;
    case Statement::Kind::Include: runInclude(s); return;
  }
}

void Evaluator::runCommand(const Statement& s) {
  const CommandInfo* info = findScriptCommand(s.name);
  if (!info) {
    SourceLoc at = s.nameLoc;
    throw ScriptError(at, "unknown command '" + s.name + "'" + didYouMean(s.name, scriptCommandNames()));
  }
  ParamDict p(s.name, s.loc);
  for (const Arg& a : s.args) {
    Value v = info->keepsTemplates ? evalKeepingTemplate(a.value) : evalTop(a.value);
    if (a.named) {
      p.addNamed(a.name, a.nameLoc, std::move(v));
    } else {
      p.addPositional(std::move(v));
    }
  }
  (target_.*(info->method))(p);
  p.finish();  // a target that forgot to call it still cannot ignore a typo
  if (onCommand_) onCommand_(*info);
}

void Evaluator::runFor(const Statement& s) {
  std::vector<Value> values;
  if (s.isRange) {
    Value from = evalTop(s.items[0]);
    Value to = evalTop(s.items[1]);
    double a = ParamDict::asNumber(from, "the start of a range");
    double b = ParamDict::asNumber(to, "the end of a range");
    double step = b >= a ? 1 : -1;
    if (s.items.size() > 2) {
      Value st = evalTop(s.items[2]);
      step = ParamDict::asNumber(st, "'step'");
      if (step == 0) throw ScriptError(st.loc, "'step' must not be 0");
      if ((b - a) * step < 0)
        throw ScriptError(st.loc, "'step' " + formatNumber(step) + " goes away from the end of the range " +
                                      formatNumber(a) + ".." + formatNumber(b));
    }
    // Inclusive: a, a+step, ... up to b (within rounding).
    double n = std::floor((b - a) / step + 1e-9);
    if (n + 1 > static_cast<double>(opt_.maxIterations))
      throw ScriptError(s.items[0].span, "the range has " + formatNumber(n + 1) + " values, more than the limit of " +
                                             std::to_string(opt_.maxIterations));
    for (long i = 0; i <= static_cast<long>(n); ++i) {
      double x = a + static_cast<double>(i) * step;
      values.push_back(Value::makeNumber(x, s.items[0].span));
    }
  } else {
    for (const Expr& e : s.items) values.push_back(evalTop(e));
  }
  const bool hadVar = vars_.count(s.name) > 0;
  const Value saved = hadVar ? vars_[s.name] : Value();
  for (const Value& v : values) {
    if (shouldStop()) break;
    vars_[s.name] = v;
    loopValues_.push_back(v);
    context_.push_back({s.loc, "in the loop with " + s.name + " = " + v.toString()});
    runBlock(s.body);
    context_.pop_back();
    loopValues_.pop_back();
  }
  if (hadVar) {
    vars_[s.name] = saved;
  } else {
    vars_.erase(s.name);
  }
}

void Evaluator::runInclude(const Statement& s) {
  Value v = evalTop(s.args.at(0).value);
  if (!opt_.includes) throw ScriptError(v.loc, "include is not allowed here");
  std::string name = ParamDict::asText(v, "'include'");
  fs::path p(name);
  if (p.is_relative() && s.loc.file) p = fs::path(s.loc.file->dir) / p;
  std::error_code ec;
  std::string canon = fs::weakly_canonical(p, ec).string();
  if (ec) canon = p.lexically_normal().string();
  for (std::size_t i = 0; i < includeStack_.size(); ++i) {
    if (includeStack_[i] != canon) continue;
    std::string chain;
    for (std::size_t j = i; j < includeStack_.size(); ++j) chain += fs::path(includeStack_[j]).filename().string() + " -> ";
    chain += fs::path(canon).filename().string();
    throw ScriptError(v.loc, "include cycle: " + chain);
  }
  if (includeStack_.size() >= 64) throw ScriptError(v.loc, "includes nested more than 64 deep");
  auto loaded = loadSourceFile(p.string());
  if (!loaded)
    throw ScriptError(v.loc, "cannot include: " + loaded.error().message,
                      loaded.error().userSide() ? DiagnosticKind::Script : DiagnosticKind::Runtime);
  SourcePtr src = *loaded;
  includeStack_.push_back(canon);
  context_.push_back({s.loc, "included from here"});
  runScript(src, s.loc);
  context_.pop_back();
  includeStack_.pop_back();
}

// ---- expressions ----

namespace {

std::string escapePercent(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

}  // namespace

Value Evaluator::lookupVariable(const std::string& name, const SourceLoc& loc) const {
  auto it = vars_.find(name);
  if (it == vars_.end()) {
    std::vector<std::string> names;
    for (const auto& kv : vars_) names.push_back(kv.first);
    throw ScriptError(loc, "undefined variable $" + name + didYouMean(name, names));
  }
  Value v = it->second;
  v.loc = loc;
  v.literal = false;
  return v;
}

Value Evaluator::evalTop(const Expr& e) {
  Value v = eval(e);
  v.loc = e.span;
  if (v.isTemplate) {
    v.text = formatTemplate(v.text, loopValues_, e.span);
    v.isTemplate = false;
  }
  return v;
}

Value Evaluator::evalKeepingTemplate(const Expr& e) {
  Value v = eval(e);
  v.loc = e.span;
  if (v.isTemplate) {
    // The animation fills the one %d with the frame number; a literal %% stays %%.
    v.isTemplate = false;
  }
  return v;
}

Value Evaluator::eval(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Number: return Value::makeNumber(e.tok.number, e.span);
    case Expr::Kind::Word: {
      Value w = Value::makeWord(e.tok.text, e.span);
      w.literal = true;
      return w;
    }
    case Expr::Kind::String: return evalString(e);
    case Expr::Kind::Variable: return lookupVariable(e.tok.text, e.span);
    case Expr::Kind::Unary: {
      Value v = eval(e.args[0]);
      double d = ParamDict::asNumber(v, "'" + e.tok.text + "'");
      return Value::makeNumber(e.tok.text == "-" ? -d : d, e.span);
    }
    case Expr::Kind::Binary: return evalBinary(e);
    case Expr::Kind::Call: return evalCall(e);
  }
  throw ScriptError(e.span, "bad expression");
}

Value Evaluator::evalString(const Expr& e) {
  const Token& t = e.tok;
  Value out = Value::makeString("", e.span);
  if (t.raw) {
    out.text = t.text;
    out.literal = true;
    return out;
  }
  bool tmpl = false;
  for (const StringPart& part : t.parts)
    if (!part.isVariable && part.text.find('%') != std::string::npos) tmpl = true;
  std::vector<Value> inserted;
  for (const StringPart& part : t.parts) {
    if (!part.isVariable) continue;
    inserted.push_back(lookupVariable(part.text, part.loc));
    if (inserted.back().isTemplate) tmpl = true;
  }
  std::size_t k = 0;
  for (const StringPart& part : t.parts) {
    if (!part.isVariable) {
      out.text += part.text;
      continue;
    }
    const Value& v = inserted[k++];
    out.text += tmpl && !v.isTemplate ? escapePercent(v.toString()) : v.toString();
  }
  out.isTemplate = tmpl;
  // Offsets in the text map to columns only for a plain literal.
  out.literal = inserted.empty() && t.loc.length == t.text.size() + 2;
  return out;
}

Value Evaluator::evalBinary(const Expr& e) {
  Value a = eval(e.args[0]);
  Value b = eval(e.args[1]);
  const std::string& op = e.tok.text;
  if (op == "%" && a.isText()) {
    // "frames/%04d.png" % $i: explicit formatting.
    if (!a.isTemplate) throw ScriptError(e.args[0].span, "the left of '%' is not a template (no %d, %s, ... in it)");
    Value out = Value::makeString(formatTemplate(a.text, {b}, e.span), e.span);
    return out;
  }
  if (op == "+" && (a.isText() || b.isText())) {
    bool tmpl = a.isTemplate || b.isTemplate;
    auto piece = [&](const Value& v) { return tmpl && !v.isTemplate ? escapePercent(v.toString()) : v.toString(); };
    std::string joined = piece(a);
    const std::string right = piece(b);
    if (joined.size() + right.size() > kMaxStringBytes)
      throw ScriptError(e.span, "the string would be longer than the limit of " + std::to_string(kMaxStringBytes >> 20) +
                                    " MiB");
    joined += right;
    Value out = Value::makeString(std::move(joined), e.span);
    out.isTemplate = tmpl;
    return out;
  }
  double x = ParamDict::asNumber(a, "the left of '" + op + "'");
  double y = ParamDict::asNumber(b, "the right of '" + op + "'");
  double r = 0;
  if (op == "+") {
    r = x + y;
  } else if (op == "-") {
    r = x - y;
  } else if (op == "*") {
    r = x * y;
  } else if (op == "/" || op == "%") {
    if (y == 0) throw ScriptError(e.args[1].span, op == "/" ? "division by zero" : "remainder by zero");
    r = op == "/" ? x / y : std::fmod(x, y);
  }
  return Value::makeNumber(r, e.span);
}

namespace {

struct MathFunction {
  const char* name;
  int arity;
  double (*f1)(double);
  double (*f2)(double, double);
};

double degToRad(double d) { return d * M_PI / 180.0; }
double radToDeg(double r) { return r * 180.0 / M_PI; }
double fmin2(double a, double b) { return std::fmin(a, b); }
double fmax2(double a, double b) { return std::fmax(a, b); }
double truncate(double a) { return std::trunc(a); }

const MathFunction kFunctions[] = {
    {"sin", 1, [](double x) { return std::sin(x); }, nullptr},
    {"cos", 1, [](double x) { return std::cos(x); }, nullptr},
    {"tan", 1, [](double x) { return std::tan(x); }, nullptr},
    {"asin", 1, [](double x) { return std::asin(x); }, nullptr},
    {"acos", 1, [](double x) { return std::acos(x); }, nullptr},
    {"atan", 1, [](double x) { return std::atan(x); }, nullptr},
    {"sqrt", 1, [](double x) { return std::sqrt(x); }, nullptr},
    {"abs", 1, [](double x) { return std::fabs(x); }, nullptr},
    {"floor", 1, [](double x) { return std::floor(x); }, nullptr},
    {"ceil", 1, [](double x) { return std::ceil(x); }, nullptr},
    {"round", 1, [](double x) { return std::round(x); }, nullptr},
    {"int", 1, truncate, nullptr},
    {"rad", 1, degToRad, nullptr},
    {"deg", 1, radToDeg, nullptr},
    {"min", 2, nullptr, fmin2},
    {"max", 2, nullptr, fmax2},
    {"pow", 2, nullptr, [](double x, double y) { return std::pow(x, y); }},
    {"atan2", 2, nullptr, [](double y, double x) { return std::atan2(y, x); }},
};

}  // namespace

Value Evaluator::evalCall(const Expr& e) {
  const std::string& name = e.tok.text;
  const MathFunction* fn = nullptr;
  std::vector<std::string> names;
  for (const MathFunction& f : kFunctions) {
    names.push_back(f.name);
    if (name == f.name) fn = &f;
  }
  if (!fn) throw ScriptError(e.tok.loc, "unknown function '" + name + "()'" + didYouMean(name, names));
  if (static_cast<int>(e.args.size()) != fn->arity)
    throw ScriptError(e.span, name + "() takes " + std::to_string(fn->arity) + " argument" +
                                  (fn->arity == 1 ? "" : "s") + ", not " + std::to_string(e.args.size()));
  std::vector<double> x;
  for (const Expr& a : e.args) {
    Value v = eval(a);
    x.push_back(ParamDict::asNumber(v, "the argument of " + name + "()"));
  }
  double r = fn->arity == 1 ? fn->f1(x[0]) : fn->f2(x[0], x[1]);
  if (!std::isfinite(r)) throw ScriptError(e.span, name + "() is not defined here");
  return Value::makeNumber(r, e.span);
}

std::string Evaluator::formatTemplate(const std::string& tmpl, const std::vector<Value>& values,
                                      const SourceLoc& loc) {
  // First pass: find the conversions, so that they take the innermost values.
  struct Conv {
    std::size_t begin, end;
    char type;
  };
  std::vector<Conv> convs;
  std::vector<std::pair<std::size_t, std::size_t>> percents;  // "%%"
  for (std::size_t i = 0; i < tmpl.size(); ++i) {
    if (tmpl[i] != '%') continue;
    if (i + 1 < tmpl.size() && tmpl[i + 1] == '%') {
      percents.push_back({i, i + 2});
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < tmpl.size() && std::string("-+#0").find(tmpl[j]) != std::string::npos) ++j;
    while (j < tmpl.size() && std::isdigit(static_cast<unsigned char>(tmpl[j]))) ++j;
    if (j < tmpl.size() && tmpl[j] == '.') {
      ++j;
      while (j < tmpl.size() && std::isdigit(static_cast<unsigned char>(tmpl[j]))) ++j;
    }
    if (j < tmpl.size() && std::string("diuxXofFeEgGs").find(tmpl[j]) != std::string::npos) {
      if (j - i > 12) throw ScriptError(loc, "template conversion '" + shown(tmpl.substr(i, j - i + 1)) + "' is too long");
      // Width and precision: at most kMaxField each, so a conversion stays a short text.
      std::size_t k = i + 1;
      while (std::string("-+#0").find(tmpl[k]) != std::string::npos) ++k;
      long width = 0, precision = 0;
      while (std::isdigit(static_cast<unsigned char>(tmpl[k]))) width = std::min(10000L, width * 10 + (tmpl[k++] - '0'));
      if (tmpl[k] == '.') {
        ++k;
        while (std::isdigit(static_cast<unsigned char>(tmpl[k])))
          precision = std::min(10000L, precision * 10 + (tmpl[k++] - '0'));
      }
      if (width > kMaxField || precision > kMaxField)
        throw ScriptError(loc, "the template conversion '" + shown(tmpl.substr(i, j - i + 1)) +
                                   "' asks for more than " + std::to_string(kMaxField) + " characters");
      convs.push_back({i, j + 1, tmpl[j]});
      i = j;
    }
    // Any other '%' is literal text.
  }
  if (convs.size() > values.size()) {
    if (values.empty())
      throw ScriptError(loc, "the template \"" + tmpl +
                                 "\" has a conversion but no loop variable to fill it: use it inside a "
                                 "for loop, format it explicitly (\"…\" % $i), or write %% for a literal %");
    throw ScriptError(loc, "the template \"" + tmpl + "\" has " + std::to_string(convs.size()) +
                               " conversions but only " + std::to_string(values.size()) + " enclosing loop variables");
  }
  const std::size_t first = values.size() - convs.size();
  std::string out;
  std::size_t pos = 0, ci = 0, pi = 0;
  while (pos < tmpl.size()) {
    if (ci < convs.size() && convs[ci].begin == pos) {
      const Conv& c = convs[ci];
      const Value& v = values[first + ci];
      std::string spec = tmpl.substr(c.begin, c.end - c.begin);
      // Formats with a buffer as long as the text needs (widths and precisions are
      // bounded above, strings by kMaxStringBytes).
      auto format = [&](auto arg) {
        const int n = std::snprintf(nullptr, 0, spec.c_str(), arg);
        if (n < 0) throw ScriptError(loc, "the template conversion '" + spec + "' cannot format its value");
        std::string text(static_cast<std::size_t>(n) + 1, '\0');
        std::snprintf(text.data(), text.size(), spec.c_str(), arg);
        text.resize(static_cast<std::size_t>(n));
        return text;
      };
      if (c.type == 's') {
        const std::string s = v.toString();
        out += format(s.c_str());
      } else if (std::string("diuxXo").find(c.type) != std::string::npos) {
        double d = ParamDict::asNumber(v, "the template conversion '" + spec + "'");
        if (std::fabs(d - std::round(d)) > 1e-9)
          throw ScriptError(loc, "the template conversion '" + spec + "' needs a whole number, not " + formatNumber(d));
        // Whole numbers a double holds exactly: |n| <= 2^53.
        if (std::fabs(d) > 9007199254740992.0)
          throw ScriptError(loc, "the template conversion '" + spec + "' needs a whole number within ±2^53, not " +
                                     formatNumber(d));
        spec.insert(spec.size() - 1, "ll");
        const long long n = std::llround(d);
        if (c.type == 'd' || c.type == 'i') out += format(n);
        else out += format(static_cast<unsigned long long>(n));
      } else {
        const double d = ParamDict::asNumber(v, "the template conversion '" + spec + "'");
        out += format(d);
      }
      if (out.size() > kMaxStringBytes)
        throw ScriptError(loc, "the string would be longer than the limit of " + std::to_string(kMaxStringBytes >> 20) + " MiB");
      pos = c.end;
      ++ci;
      continue;
    }
    if (pi < percents.size() && percents[pi].first == pos) {
      out += '%';
      pos = percents[pi].second;
      ++pi;
      continue;
    }
    out += tmpl[pos++];
  }
  return out;
}

}  // namespace knot::app
