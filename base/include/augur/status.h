// Status and Result<T>: the one error vocabulary of Augur.
//
// Every fallible operation returns a Status (success or an error with a code and a
// message that says what and where) or a Result<T> (a value or such an error). Both
// are [[nodiscard]]: an ignored error is a compile-time warning. Exceptions are not
// used for errors; only `main` catches what the standard library may throw.
//
// Thread safety: plain values; distinct objects may be used from distinct threads.
#pragma once

#include <cassert>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace augur {

enum class ErrorCode {
  kInvalidArgument,     // the caller passed something malformed or out of range
  kNotFound,            // a named thing (model, file, parameter) does not exist
  kFailedPrecondition,  // the request is valid but the state does not allow it
  kDataLoss,            // stored data is corrupt or unreadable
  kInternal,            // a computation failed (diverged, did not converge)
};

class [[nodiscard]] Status {
 public:
  static Status Ok() { return Status(); }
  static Status InvalidArgument(std::string message) { return Status(ErrorCode::kInvalidArgument, std::move(message)); }
  static Status NotFound(std::string message) { return Status(ErrorCode::kNotFound, std::move(message)); }
  static Status FailedPrecondition(std::string message) {
    return Status(ErrorCode::kFailedPrecondition, std::move(message));
  }
  static Status DataLoss(std::string message) { return Status(ErrorCode::kDataLoss, std::move(message)); }
  static Status Internal(std::string message) { return Status(ErrorCode::kInternal, std::move(message)); }

  bool ok() const { return !error_; }
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // The same error with "context: " in front, for callers that know where it happened.
  Status WithContext(std::string_view context) const {
    if (ok()) return *this;
    return Status(code_, std::string(context) + ": " + message_);
  }

 private:
  Status() = default;
  Status(ErrorCode code, std::string message) : error_(true), code_(code), message_(std::move(message)) {}

  bool error_ = false;
  ErrorCode code_ = ErrorCode::kInternal;
  std::string message_;
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Status error) : v_(std::move(error)) {  // NOLINT: implicit by design
    assert(!std::get<Status>(v_).ok() && "a Result holds a value or an error");
  }

  bool ok() const { return std::holds_alternative<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T& value() & { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  Status status() const { return ok() ? Status::Ok() : std::get<Status>(v_); }

  // The same error with "context: " in front; a value passes unchanged.
  Result WithContext(std::string_view context) && {
    if (ok()) return std::move(*this);
    return std::get<Status>(v_).WithContext(context);
  }

 private:
  std::variant<T, Status> v_;
};

}  // namespace augur

// Returns the error of `expr` (a Status) from the enclosing function. The variable is
// named per use so that the macro nests (a lambda inside its argument may use it too).
#define AUGUR_STATUS_CONCAT_INNER(a, b) a##b
#define AUGUR_STATUS_CONCAT(a, b) AUGUR_STATUS_CONCAT_INNER(a, b)
#define AUGUR_RETURN_IF_ERROR(expr) AUGUR_RETURN_IF_ERROR_IMPL(AUGUR_STATUS_CONCAT(augur_status_, __COUNTER__), expr)
#define AUGUR_RETURN_IF_ERROR_IMPL(name, expr) \
  do { \
    /* NOLINTNEXTLINE(bugprone-macro-parentheses): name is declared */ \
    if (::augur::Status name = (expr); !name.ok()) return name; \
  } while (false)

// Declares `lhs` (e.g. `auto model`) as the value of `expr` (a Result<T>), or returns its
// error from the enclosing function. The Result is named per use so that the macro nests.
#define AUGUR_ASSIGN_OR_RETURN(lhs, ...) \
  AUGUR_ASSIGN_OR_RETURN_IMPL(AUGUR_STATUS_CONCAT(augur_result_, __COUNTER__), lhs, __VA_ARGS__)
#define AUGUR_ASSIGN_OR_RETURN_IMPL(result, lhs, ...) \
  auto result = (__VA_ARGS__); \
  if (!result.ok()) return result.status(); \
  lhs = std::move(result).value()  // NOLINT(bugprone-macro-parentheses): lhs may be a declaration
