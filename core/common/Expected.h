#pragma once
// Expected<T>: a value or an Error a user can act on. Core code never prints or
// exits; it returns one of these and lets the app decide how to show it.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace osteon {

enum class ErrorKind {
  BadInput,       // the user's file, folder or parameter is wrong: exit code 2
  Internal,       // a bug or an environment failure (disk full, library error): exit code 1
  CheckFailed,    // what was asked of the result does not hold (a scene's check): exit code 3
  PartlyWritten,  // the output is written but lacks some of what was asked (a bone whose seeds failed): exit code 4
};

struct Error {
  ErrorKind kind = ErrorKind::Internal;
  std::string message;  // one line, names the file or key and the problem
};

inline Error badInput(std::string message) { return Error{ErrorKind::BadInput, std::move(message)}; }
inline Error internalError(std::string message) { return Error{ErrorKind::Internal, std::move(message)}; }
inline Error checkFailed(std::string message) { return Error{ErrorKind::CheckFailed, std::move(message)}; }
inline Error partlyWritten(std::string message) { return Error{ErrorKind::PartlyWritten, std::move(message)}; }

template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}
  Expected(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<T>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<T>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Error error) : error_(std::move(error)), ok_(false) {}

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    assert(!ok_);
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

using Status = Expected<void>;

}  // namespace osteon
