#pragma once
/// Result-or-error type for everything a user can cause (style habit 6: no exception escapes the core).
#include <cassert>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace automode {

/// A user-facing error: one line naming the place (file, line, token) and what was expected.
struct Error {
  std::string message;
};

/// Either a value or an Error.
template <class T>
class Expected {
 public:
  Expected(T value) : data_(std::move(value)) {}
  Expected(Error error) : data_(std::move(error)) {}

  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { assert(ok()); return std::get<0>(data_); }
  const T& value() const { assert(ok()); return std::get<0>(data_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { assert(!ok()); return std::get<1>(data_); }

 private:
  std::variant<T, Error> data_;
};

/// Success without a value, or an Error.
struct Status {
  std::vector<std::string> warnings;
};

}  // namespace automode
