#pragma once
/// @file result.h
/// Result<T> and Status: how navbake's loaders and bakers report failure without exceptions.

#include <string>
#include <utility>
#include <variant>

namespace nav {

/// Why an operation failed, in a category a caller can branch on.
enum class ErrorKind {
  InvalidInput,  ///< the caller's data or file is malformed (tools map this to exit code 2)
  Io,            ///< the operating system refused a read, write or rename (exit code 1)
  Limit,         ///< the input is valid but exceeds a documented limit (exit code 2)
  Internal,      ///< a bug or an unexpected state (exit code 1)
};

/// An error: a category and a one-line message a user can act on.
struct Error {
  ErrorKind kind = ErrorKind::Internal;  ///< category of the failure
  std::string message;                   ///< one line, no trailing newline
};

/// Builds an Error; `message` should name the file or field and say what is wrong.
inline Error makeError(ErrorKind kind, std::string message) { return Error{kind, std::move(message)}; }

/// Either a value or an Error. Never throws; check ok() before value().
template <class T>
class [[nodiscard]] Result {
 public:
  /// A successful result holding `value`.
  Result(T value) : storage_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  /// A failed result holding `error`.
  Result(Error error) : storage_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  /// True when a value is held.
  bool ok() const { return std::holds_alternative<T>(storage_); }
  /// The held value; only valid when ok().
  T& value() & { return std::get<T>(storage_); }
  /// The held value; only valid when ok().
  const T& value() const& { return std::get<T>(storage_); }
  /// Moves the held value out; only valid when ok().
  T&& value() && { return std::get<T>(std::move(storage_)); }
  /// The held error; only valid when !ok().
  const Error& error() const { return std::get<Error>(storage_); }

 private:
  std::variant<T, Error> storage_;
};

/// Success or an Error, for operations with no value.
class [[nodiscard]] Status {
 public:
  /// A success.
  Status() = default;
  /// A failure holding `error`.
  Status(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)
  /// True on success.
  bool ok() const { return ok_; }
  /// The error; only valid when !ok().
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace nav
