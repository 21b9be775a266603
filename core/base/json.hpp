#pragma once
// A small JSON value for building machine-readable output deterministically.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace knot::core {

class Json {
 public:
  enum class Type { Null, Bool, Number, Integer, String, Array, Object };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::Bool), b_(b) {}
  Json(int i) : type_(Type::Integer), i_(i) {}
  Json(long i) : type_(Type::Integer), i_(i) {}
  Json(long long i) : type_(Type::Integer), i_(i) {}
  Json(unsigned i) : type_(Type::Integer), i_(i) {}
  Json(unsigned long i) : type_(Type::Integer), i_(static_cast<long long>(i)) {}
  Json(unsigned long long i) : type_(Type::Integer), i_(static_cast<long long>(i)) {}
  Json(double d) : type_(Type::Number), d_(d) {}
  Json(const char* s) : type_(Type::String), s_(s) {}
  Json(std::string s) : type_(Type::String), s_(std::move(s)) {}

  static Json array() { Json j; j.type_ = Type::Array; return j; }
  static Json object() { Json j; j.type_ = Type::Object; return j; }

  // Appends to an array.
  Json& push(Json v);
  // Sets a key of an object; keys keep insertion order.
  Json& set(const std::string& key, Json v);
  // Object member access (inserting null if absent).
  Json& operator[](const std::string& key);

  Type type() const { return type_; }
  std::size_t size() const { return type_ == Type::Array ? a_.size() : o_.size(); }

  // Serialises; indent < 0 gives one line. A number is written as the shortest text
  // that reads back to the same double, so printed geometry is the computed geometry.
  // Throws std::domain_error for a number that is not finite (a bug of the caller: the
  // CLI reports it as an internal error, exit 3).
  std::string dump(int indent = 2) const;

 private:
  void write(std::string& out, int indent, int depth) const;
  Type type_ = Type::Null;
  bool b_ = false;
  long long i_ = 0;
  double d_ = 0;
  std::string s_;
  std::vector<Json> a_;
  std::vector<std::pair<std::string, Json>> o_;
};

}  // namespace knot::core
