#pragma once
// Errors are values: a call that can be refused returns a Result, holding either its value or
// the refusal's message (written for the animator: "no model m7", "softness is between 0 and
// 1"). A refused call changes nothing. Programmer errors are asserts, never Results.
//
//   Result<std::string> addPart(...);      // the new part's id, or why not
//   Result<> setFps(int fps);              // only done or not
//   if (auto r = studio.addPart(m, "head"); !r) status(r.error());
#include <cassert>
#include <string>
#include <type_traits>
#include <utility>

namespace ink {

/// The value of a call that returns nothing but can be refused.
struct Done {
  bool operator==(const Done&) const = default;
};

/// Why a call was refused; converts to a refused Result of any value type.
struct Refusal {
  std::string message;
};

inline Refusal refuse(std::string message) { return Refusal{std::move(message)}; }

template <class T = Done>
class [[nodiscard]] Result {
 public:
  Result() requires std::is_same_v<T, Done> : ok_(true) {}
  Result(T value) : value_(std::move(value)), ok_(true) {}
  Result(Refusal refusal) : error_(std::move(refusal.message)) {}

  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  /// The refusal's message ("" when ok).
  const std::string& error() const noexcept { return error_; }

  const T& value() const& {
    assert(ok_);
    return value_;
  }
  T& value() & {
    assert(ok_);
    return value_;
  }
  T&& value() && {
    assert(ok_);
    return std::move(value_);
  }
  T valueOr(T fallback) const { return ok_ ? value_ : std::move(fallback); }

  /// The same refusal for a call of another value type.
  Refusal refusal() const { return Refusal{error_}; }
  /// Done or refused as this one, without the value (a command that made something, for a
  /// caller that only says whether it was done).
  Result<Done> withoutValue() const {
    if (!ok_) return refusal();
    return {};
  }

 private:
  T value_{};
  std::string error_;
  bool ok_ = false;
};

}  // namespace ink
