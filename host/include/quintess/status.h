// quintess — error reporting for bad input data.
//
// Bad data (a malformed file, a non-manifold edge, a weight <= 0) is reported as a value that
// carries a message naming what is wrong and where; library code never calls exit() and never
// throws for bad data. Broken programmer preconditions may assert.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace quintess {

/// A human-readable description of what went wrong and where (file, line, face, vertex, patch).
struct Error {
    /// The message, e.g. "mesh.obj:12: face 7 references vertex 40 of 38".
    std::string message;
};

/// Either a value or an Error. Check `ok()` (or `operator bool`) before calling `value()`.
template <class T>
class Result {
public:
    /// A successful result holding `value`.
    Result(T value) : value_(std::move(value)) {}
    /// A failed result holding `error`.
    Result(Error error) : error_(std::move(error)) {}

    /// True when a value is held.
    bool ok() const { return value_.has_value(); }
    /// Same as ok().
    explicit operator bool() const { return ok(); }

    /// The value. Precondition: ok().
    T& value() & { assert(ok()); return *value_; }
    /// The value. Precondition: ok().
    const T& value() const& { assert(ok()); return *value_; }
    /// Moves the value out. Precondition: ok().
    T&& value() && { assert(ok()); return std::move(*value_); }
    /// Member access to the value. Precondition: ok().
    T* operator->() { return &value(); }
    /// Member access to the value. Precondition: ok().
    const T* operator->() const { return &value(); }
    /// The value. Precondition: ok().
    T& operator*() & { return value(); }
    /// The value. Precondition: ok().
    const T& operator*() const& { return value(); }

    /// The error; only meaningful when !ok().
    const Error& error() const { assert(!ok()); return error_; }

private:
    std::optional<T> value_;
    Error error_;
};

/// Result of an operation that produces no value.
class Status {
public:
    Status() = default;
    /// A failed status holding `error` (the default constructor is success).
    Status(Error error) : failed_(true), error_(std::move(error)) {}
    /// A successful status.
    static Status success() { return {}; }

    /// True unless an error is held.
    bool ok() const { return !failed_; }
    /// Same as ok().
    explicit operator bool() const { return ok(); }
    /// The error. Precondition: !ok().
    const Error& error() const { assert(failed_); return error_; }

private:
    bool failed_ = false;
    Error error_;
};

} // namespace quintess
