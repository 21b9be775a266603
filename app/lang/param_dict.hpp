#pragma once
// Values of the command language and the typed parameter dictionary that commands
// read their arguments through. Anything left unread is an error (pbrt-v4's model):
// a misspelled option is never silently ignored.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/exec/values.hpp"
#include "app/lang/source.hpp"

namespace knot::app {

// A value of the language: a number, a quoted string or a bare word.
struct Value {
  enum class Type { Number, String, Word };
  Type type = Type::Word;
  double number = 0;
  std::string text;  // String/Word: the text
  SourceLoc loc;     // where the expression that produced it was written
  bool literal = false;     // written as is in the script: a bare word, or a string with no variables
                            // or escapes (then offsets in it map to columns); false from a variable
  bool isTemplate = false;  // String: has printf conversions (%04d) still to fill (docs/language.md)

  static Value makeNumber(double d, SourceLoc l = {});
  static Value makeString(std::string s, SourceLoc l = {});
  static Value makeWord(std::string s, SourceLoc l = {});

  bool isNumber() const { return type == Type::Number; }
  bool isText() const { return type != Type::Number; }
  // The value as text: numbers print as integers when integral, else with up to 15
  // significant digits.
  std::string toString() const;
  // "number 3", "word 'rope'", "string \"x\"" (for messages).
  std::string describe() const;
};

// Formats a number as toString() does.
std::string formatNumber(double d);


// The arguments of one command: positional values and name=value options, each
// remembering whether a command has read it.
class ParamDict {
 public:
  ParamDict(std::string command, SourceLoc commandLoc);

  const std::string& command() const { return command_; }
  const SourceLoc& loc() const { return loc_; }

  // Building (the evaluator). A repeated option is an error at its second use.
  void addPositional(Value v);
  void addNamed(const std::string& name, const SourceLoc& nameLoc, Value v);

  // Positional arguments.
  std::size_t positionalCount() const { return positional_.size(); }
  // The next positional argument not yet read, or nullptr.
  const Value* nextPositional();
  // The next positional argument, or an error saying `what` is missing.
  const Value& requirePositional(const std::string& what);
  // True (and read) if a bare word equal to `word` is among the unread positionals.
  bool takeWord(const std::string& word);
  // The first unread positional word that is one of `words`, read; else "".
  std::string takeOneOf(const std::vector<std::string>& words);
  // Every unread positional, read.
  std::vector<Value> takeAllPositionals();

  // Named options. Each lookup records the name, for "did you mean".
  bool has(const std::string& name) const;
  // The option names given, in order (for targets that take any option, like a recorder).
  std::vector<std::string> optionNames() const;
  const Value* find(const std::string& name);
  double getNumber(const std::string& name, double def);
  std::optional<double> findNumber(const std::string& name);
  // An integer in [lo, hi].
  long getInt(const std::string& name, long def, long lo, long hi);
  std::optional<long> findInt(const std::string& name, long lo, long hi);
  std::string getString(const std::string& name, const std::string& def);
  std::optional<std::string> findString(const std::string& name);
  // on/off, true/false, yes/no, 1/0.
  bool getBool(const std::string& name, bool def);
  std::optional<bool> findBool(const std::string& name);
  // One of `choices`; anything else is an error listing them.
  std::string getEnum(const std::string& name, const std::vector<std::string>& choices, const std::string& def);
  std::optional<std::string> findEnum(const std::string& name, const std::vector<std::string>& choices);
  std::optional<render::Color> findColour(const std::string& name);

  // Checks of a value already taken (errors point at the value).
  static double asNumber(const Value& v, const std::string& what);
  static long asInt(const Value& v, const std::string& what, long lo, long hi);
  static std::string asText(const Value& v, const std::string& what);
  static std::string asEnum(const Value& v, const std::string& what, const std::vector<std::string>& choices);
  static bool asBool(const Value& v, const std::string& what);
  static render::Color asColour(const Value& v, const std::string& what);

  // Throws for the first option or positional argument nobody read. Commands call it
  // after reading and before acting, so that nothing happens on a typo.
  void finish();

 private:
  struct Named {
    std::string name;
    SourceLoc nameLoc;
    Value value;
    bool used = false;
  };
  struct Positional {
    Value value;
    bool used = false;
  };
  Named* lookup(const std::string& name);
  std::string optionLabel(const std::string& name) const;

  std::string command_;
  SourceLoc loc_;
  std::vector<Positional> positional_;
  std::vector<Named> named_;
  std::vector<std::string> queriedNames_;
  std::vector<std::string> queriedWords_;
  bool finished_ = false;
};

}  // namespace knot::app
