#pragma once
// Result<T>: a value or an Error, for expected failures such as bad input.

#include <cassert>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace knot::core {

// What kind of failure an Error reports; the CLI maps kinds to exit codes.
enum class ErrorKind {
  Input,     // the user's input is wrong (exit 2)
  Internal,  // a certificate or invariant failed: a bug (exit 3)
  Runtime,   // the environment failed: files, GL, encoders (exit 3)
};

// An error value: what is wrong and, for text input, where.
struct Error {
  ErrorKind kind = ErrorKind::Input;
  std::string message;
  // Byte offset and length of the offending token in the input, if any.
  std::optional<std::size_t> offset;
  std::size_t length = 0;

  static Error input(std::string msg) { return {ErrorKind::Input, std::move(msg), std::nullopt, 0}; }
  static Error at(std::size_t off, std::size_t len, std::string msg) {
    return {ErrorKind::Input, std::move(msg), off, len};
  }
  static Error internal(std::string msg) { return {ErrorKind::Internal, std::move(msg), std::nullopt, 0}; }
  static Error runtime(std::string msg) { return {ErrorKind::Runtime, std::move(msg), std::nullopt, 0}; }
};

// Formats an error with its position: "column 7: message", plus the input and a caret
// when `input` is given.
std::string describe(const Error& e, const std::string& input = {});

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  const T& value() const& { assert(ok()); return std::get<0>(v_); }
  T& value() & { assert(ok()); return std::get<0>(v_); }
  T&& value() && { assert(ok()); return std::get<0>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { assert(!ok()); return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

}  // namespace knot::core
