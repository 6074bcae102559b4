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
    std::string message;
};

/// Either a value or an Error. Check `ok()` (or `operator bool`) before calling `value()`.
template <class T>
class Result {
public:
    Result(T value) : value_(std::move(value)) {}
    Result(Error error) : error_(std::move(error)) {}

    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return *value_; }
    const T& value() const& { assert(ok()); return *value_; }
    T&& value() && { assert(ok()); return std::move(*value_); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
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
    Status(Error error) : failed_(true), error_(std::move(error)) {}
    static Status success() { return {}; }

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const Error& error() const { assert(failed_); return error_; }

private:
    bool failed_ = false;
    Error error_;
};

} // namespace quintess
