#pragma once
// Diagnostics shared by every stage: one type, one format
// (`file:line:col: error: /json/pointer: message`), so the CLI prints what a
// stage reports without knowing which stage it was.
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace phongc {

struct SourceLocation {
  int line = 0;    // 1-based; 0 when the position is unknown.
  int column = 0;  // 1-based, in bytes.
};

struct Diagnostic {
  std::string file;          // Empty for diagnostics not tied to an input file.
  SourceLocation location;
  // RFC 6901 JSON pointer of the value at fault ("" is the whole document,
  // printed as "(root)"); absent when the error is not about one value.
  std::optional<std::string> pointer;
  std::string message;
};

// `file:line:col: error: pointer: message`, omitting the parts that are unknown.
std::string format(const Diagnostic& diagnostic);
std::string format(const std::vector<Diagnostic>& diagnostics);

// A value or the diagnostics that explain why there is none (Amber's Result,
// carrying a payload). Never both, never neither.
template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT: implicit on purpose.
  Result(Diagnostic error) : state_(std::vector<Diagnostic>{std::move(error)}) {}  // NOLINT
  Result(std::vector<Diagnostic> errors) : state_(std::move(errors)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const std::vector<Diagnostic>& errors() const { return std::get<std::vector<Diagnostic>>(state_); }

 private:
  std::variant<T, std::vector<Diagnostic>> state_;
};

// A diagnostic for an internal failure (a generated shader that does not
// compile, a Vulkan call that fails): no file, no pointer.
inline Diagnostic internal_error(std::string message) { return Diagnostic{{}, {}, {}, std::move(message)}; }

}  // namespace phongc
