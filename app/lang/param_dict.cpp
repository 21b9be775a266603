#include "app/lang/param_dict.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace knot::app {

Value Value::makeNumber(double d, SourceLoc l) {
  Value v;
  v.type = Type::Number;
  v.number = d;
  v.loc = std::move(l);
  return v;
}

Value Value::makeString(std::string s, SourceLoc l) {
  Value v;
  v.type = Type::String;
  v.text = std::move(s);
  v.loc = std::move(l);
  return v;
}

Value Value::makeWord(std::string s, SourceLoc l) {
  Value v = makeString(std::move(s), std::move(l));
  v.type = Type::Word;
  return v;
}

std::string formatNumber(double d) {
  char buf[64];
  if (std::isfinite(d) && std::fabs(d) < 1e15 && d == std::floor(d)) {
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(d));
  } else {
    std::snprintf(buf, sizeof buf, "%.15g", d);
  }
  return buf;
}

std::string Value::toString() const { return isNumber() ? formatNumber(number) : text; }

std::string Value::describe() const {
  switch (type) {
    case Type::Number: return "number " + formatNumber(number);
    case Type::String: return "string \"" + text + "\"";
    case Type::Word: return "word '" + text + "'";
  }
  return "value";
}

ParamDict::ParamDict(std::string command, SourceLoc commandLoc)
    : command_(std::move(command)), loc_(std::move(commandLoc)) {}

void ParamDict::addPositional(Value v) { positional_.push_back({std::move(v), false}); }

void ParamDict::addNamed(const std::string& name, const SourceLoc& nameLoc, Value v) {
  for (const Named& n : named_)
    if (n.name == name)
      throw ScriptError(nameLoc, "option '" + name + "' given twice to '" + command_ + "' (first at " +
                                     n.nameLoc.str() + ")");
  named_.push_back({name, nameLoc, std::move(v), false});
}

const Value* ParamDict::nextPositional() {
  for (Positional& p : positional_)
    if (!p.used) {
      p.used = true;
      return &p.value;
    }
  return nullptr;
}

const Value& ParamDict::requirePositional(const std::string& what) {
  if (const Value* v = nextPositional()) return *v;
  SourceLoc at = loc_;
  throw ScriptError(at, "'" + command_ + "' needs " + what);
}

bool ParamDict::takeWord(const std::string& word) {
  queriedWords_.push_back(word);
  for (Positional& p : positional_)
    if (!p.used && p.value.type == Value::Type::Word && p.value.text == word) {
      p.used = true;
      return true;
    }
  return false;
}

std::string ParamDict::takeOneOf(const std::vector<std::string>& words) {
  for (const std::string& w : words) queriedWords_.push_back(w);
  for (Positional& p : positional_) {
    if (p.used || p.value.type != Value::Type::Word) continue;
    for (const std::string& w : words)
      if (p.value.text == w) {
        p.used = true;
        return w;
      }
  }
  return {};
}

std::vector<Value> ParamDict::takeAllPositionals() {
  std::vector<Value> out;
  for (Positional& p : positional_)
    if (!p.used) {
      p.used = true;
      out.push_back(p.value);
    }
  return out;
}

bool ParamDict::has(const std::string& name) const {
  for (const Named& n : named_)
    if (n.name == name) return true;
  return false;
}

std::vector<std::string> ParamDict::optionNames() const {
  std::vector<std::string> out;
  for (const Named& n : named_) out.push_back(n.name);
  return out;
}

ParamDict::Named* ParamDict::lookup(const std::string& name) {
  queriedNames_.push_back(name);
  for (Named& n : named_)
    if (n.name == name) {
      n.used = true;
      return &n;
    }
  return nullptr;
}

std::string ParamDict::optionLabel(const std::string& name) const { return "option '" + name + "' of '" + command_ + "'"; }

const Value* ParamDict::find(const std::string& name) {
  Named* n = lookup(name);
  return n ? &n->value : nullptr;
}

double ParamDict::asNumber(const Value& v, const std::string& what) {
  if (!v.isNumber()) throw ScriptError(v.loc, what + " takes a number, not " + v.describe());
  if (!std::isfinite(v.number)) throw ScriptError(v.loc, what + " must be finite");
  return v.number;
}

long ParamDict::asInt(const Value& v, const std::string& what, long lo, long hi) {
  double d = asNumber(v, what);
  if (d != std::floor(d)) throw ScriptError(v.loc, what + " takes a whole number, not " + formatNumber(d));
  if (d < lo || d > hi)
    throw ScriptError(v.loc, what + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not " +
                                 formatNumber(d));
  return static_cast<long>(d);
}

std::string ParamDict::asText(const Value& v, const std::string& what) {
  if (v.isNumber()) throw ScriptError(v.loc, what + " takes text, not " + v.describe());
  return v.text;
}

std::string ParamDict::asEnum(const Value& v, const std::string& what, const std::vector<std::string>& choices) {
  std::string t = v.toString();
  for (const std::string& c : choices)
    if (c == t) return c;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw ScriptError(v.loc, what + " must be one of " + list + ", not '" + t + "'" + didYouMean(t, choices));
}

bool ParamDict::asBool(const Value& v, const std::string& what) {
  std::string t = v.toString();
  if (t == "on" || t == "true" || t == "yes" || t == "1") return true;
  if (t == "off" || t == "false" || t == "no" || t == "0") return false;
  throw ScriptError(v.loc, what + " takes on or off, not " + v.describe());
}

render::Color ParamDict::asColour(const Value& v, const std::string& what) {
  if (!v.isNumber())
    if (auto c = parseColour(v.text)) return *c;
  throw ScriptError(v.loc, what + " takes a colour (#rrggbb, #rgb, #rrggbbaa or a name such as red), not " +
                               v.describe() + (v.isNumber() ? std::string() : didYouMean(v.text, colourNames())));
}

double ParamDict::getNumber(const std::string& name, double def) { return findNumber(name).value_or(def); }

std::optional<double> ParamDict::findNumber(const std::string& name) {
  if (const Value* v = find(name)) return asNumber(*v, optionLabel(name));
  return std::nullopt;
}

long ParamDict::getInt(const std::string& name, long def, long lo, long hi) {
  return findInt(name, lo, hi).value_or(def);
}

std::optional<long> ParamDict::findInt(const std::string& name, long lo, long hi) {
  if (const Value* v = find(name)) return asInt(*v, optionLabel(name), lo, hi);
  return std::nullopt;
}

std::string ParamDict::getString(const std::string& name, const std::string& def) {
  return findString(name).value_or(def);
}

std::optional<std::string> ParamDict::findString(const std::string& name) {
  if (const Value* v = find(name)) return asText(*v, optionLabel(name));
  return std::nullopt;
}

bool ParamDict::getBool(const std::string& name, bool def) { return findBool(name).value_or(def); }

std::optional<bool> ParamDict::findBool(const std::string& name) {
  if (const Value* v = find(name)) return asBool(*v, optionLabel(name));
  return std::nullopt;
}

std::string ParamDict::getEnum(const std::string& name, const std::vector<std::string>& choices,
                               const std::string& def) {
  return findEnum(name, choices).value_or(def);
}

std::optional<std::string> ParamDict::findEnum(const std::string& name, const std::vector<std::string>& choices) {
  if (const Value* v = find(name)) return asEnum(*v, optionLabel(name), choices);
  return std::nullopt;
}

std::optional<render::Color> ParamDict::findColour(const std::string& name) {
  if (const Value* v = find(name)) return asColour(*v, optionLabel(name));
  return std::nullopt;
}

void ParamDict::finish() {
  if (finished_) return;
  finished_ = true;
  for (const Named& n : named_) {
    if (n.used) continue;
    std::string msg = "unknown option '" + n.name + "' for '" + command_ + "'" + didYouMean(n.name, queriedNames_);
    if (queriedNames_.empty()) msg = "'" + command_ + "' takes no options, but got '" + n.name + "'";
    SourceLoc at = n.nameLoc;
    throw ScriptError(at, msg);
  }
  for (const Positional& p : positional_) {
    if (p.used) continue;
    std::string hint = p.value.type == Value::Type::Word ? didYouMean(p.value.text, queriedWords_) : std::string();
    throw ScriptError(p.value.loc, "unexpected argument " + p.value.describe() + " for '" + command_ + "'" + hint);
  }
}

}  // namespace knot::app
