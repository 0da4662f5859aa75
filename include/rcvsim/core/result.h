// Result<T> for everything that can fail on bad input (files, flags, recordings).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "rcvsim/core/assert.h"

namespace rcvsim {

/// One problem found in an input, located as precisely as the input allows.
struct Error {
  std::string file;     ///< file the problem is in (empty for a command-line flag)
  int line = 0;         ///< 1-based line, 0 when unknown
  int column = 0;       ///< 1-based column, 0 when unknown
  std::string field;    ///< path of the offending field, e.g. "wheels.radius"
  std::string message;  ///< what was wrong and what was expected

  /// "file:line:column: field: message", leaving out the parts that are unknown.
  std::string describe() const;
};

/// A value or the list of every problem that prevented it.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}                      // NOLINT: implicit by design
  Result(Error error) : errors_{std::move(error)} {}                 // NOLINT
  Result(std::vector<Error> errors) : errors_(std::move(errors)) {}  // NOLINT

  /// Whether it holds a value.
  bool ok() const { return value_.has_value(); }
  /// ok().
  explicit operator bool() const { return ok(); }
  /// The value; reading it from a failed result is a programmer error (asserted).
  const T& value() const& { return checked(); }
  T& value() & { return checked(); }
  T&& value() && { return std::move(checked()); }
  const T* operator->() const { return &checked(); }
  T* operator->() { return &checked(); }
  /// Every problem; empty when ok().
  const std::vector<Error>& errors() const { return errors_; }
  /// Every error on its own line.
  std::string describeErrors() const {
    std::string out;
    for (const Error& e : errors_) out += e.describe() + "\n";
    return out;
  }

 private:
  T& checked() {
    RCVSIM_ASSERT(value_.has_value(), "Result::value() read from a failed result");
    return *value_;
  }
  const T& checked() const {
    RCVSIM_ASSERT(value_.has_value(), "Result::value() read from a failed result");
    return *value_;
  }

  std::optional<T> value_;
  std::vector<Error> errors_;
};

/// Result of an operation that yields nothing but can fail.
struct Ok {};
using Status = Result<Ok>;

}  // namespace rcvsim
