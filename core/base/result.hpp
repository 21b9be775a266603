#pragma once
// Result<T>: a value or an Error, for expected failures such as bad input. Result<void>
// is a success or an Error.

#include <cassert>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace knot::core {

// What kind of failure an Error reports; the CLI maps kinds to exit codes (docs/cli.md).
enum class ErrorKind {
  Input,     // the user's input is wrong (exit 2)
  Refused,   // a method declines this input, e.g. the paper's construction fails for the
             // code; another method may not (exit 2)
  Internal,  // a certificate or invariant failed: a bug (exit 3)
  Runtime,   // the environment failed: files, GL, encoders (exit 3)
};

// Which input an error is about, where a caller must tell them apart to point at it (a
// script points a cut error at `cut=`, a code error into the code). Never parsed from
// the message.
enum class ErrorSubject {
  Unspecified,
  Code,          // the knot's code or name (offset/length point into its text)
  UnknownToken,  // the code: a token that no notation knows (offset/length point at it)
  Cut,           // the cut point
  Table,         // a knot table
  Layout,        // the layout (or ALIGN) chosen
  Lift,          // the lift chosen
};

// An error value: what is wrong and, for text input, where.
struct Error {
  ErrorKind kind = ErrorKind::Input;
  std::string message;
  // Byte offset and length of the offending token in the input, if any.
  std::optional<std::size_t> offset;
  std::size_t length = 0;
  ErrorSubject subject = ErrorSubject::Unspecified;

  static Error input(std::string msg) { return {ErrorKind::Input, std::move(msg), std::nullopt, 0}; }
  static Error at(std::size_t off, std::size_t len, std::string msg) {
    return {ErrorKind::Input, std::move(msg), off, len, ErrorSubject::Code};
  }
  static Error refused(std::string msg) { return {ErrorKind::Refused, std::move(msg), std::nullopt, 0}; }
  static Error internal(std::string msg) { return {ErrorKind::Internal, std::move(msg), std::nullopt, 0}; }
  static Error runtime(std::string msg) { return {ErrorKind::Runtime, std::move(msg), std::nullopt, 0}; }

  // The same error about `s`.
  Error about(ErrorSubject s) const {
    Error e = *this;
    e.subject = s;
    return e;
  }
  // The same error with `prefix` before its message.
  Error prefixed(const std::string& prefix) const {
    Error e = *this;
    e.message = prefix + e.message;
    return e;
  }
  // True for errors of the user's side (exit 2): bad input or a refusal.
  bool userSide() const { return kind == ErrorKind::Input || kind == ErrorKind::Refused; }
};

// Formats an error with its position: "column 7: message", plus the input and a caret
// when `input` is given (a long input is shown around the position only).
std::string describe(const Error& e, const std::string& input = {});

// Two lines, each indented by two blanks: `line` (one line of input) around byte `offset`,
// at most 40 bytes before it and 60 from it ("…" where it is cut), and a caret under the
// `length` bytes there.
std::string caretExcerpt(std::string_view line, std::size_t offset, std::size_t length);

// `text` as a message may quote it: control bytes as \xNN, at most `max` bytes of it (the
// rest replaced by "…").
std::string shown(std::string_view text, std::size_t max = 80);

// A message made safe to print: control bytes other than newlines and tabs as \xNN.
std::string printable(std::string_view message);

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
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const Error& error() const { assert(!ok()); return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// The success of a Result<void>: `return success();`.
struct Success {};
inline Success success() { return {}; }

// A success or an error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result(Success) {}
  Result(Error error) : error_(std::move(error)) {}

  bool ok() const { return !error_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { assert(!ok()); return *error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace knot::core
