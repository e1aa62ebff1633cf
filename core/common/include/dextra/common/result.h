// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <optional>
#include <utility>
#include <variant>

namespace dextra {

/// An expected failure: bad input, an infeasible design, an I/O problem.
/// `message` is for people: it names the field, the value and the limit.
struct Error
{
    QString message;
};

/**
 * Either a value or an Error. Small on purpose: g++ 12 in C++20 mode has no std::expected,
 * and this is all the core needs. Accessing value() of an error is a programming error.
 */
template<typename T>
class Result
{
public:
    Result(T value) : m_data(std::move(value)) {}
    Result(Error error) : m_data(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_data); }
    explicit operator bool() const { return ok(); }

    const T &value() const & { return std::get<T>(m_data); }
    T &value() & { return std::get<T>(m_data); }
    T &&value() && { return std::get<T>(std::move(m_data)); }
    // std::move(*result) moves the value out, never copies it: a recording's columns are
    // hundreds of MiB.
    const T &operator*() const & { return value(); }
    T &operator*() & { return value(); }
    T &&operator*() && { return std::move(*this).value(); }
    const T *operator->() const { return &value(); }
    T *operator->() { return &value(); }

    const Error &error() const { return std::get<Error>(m_data); }
    QString errorString() const { return ok() ? QString() : error().message; }

private:
    std::variant<T, Error> m_data;
};

/// Result of an operation that returns nothing on success.
struct Ok
{
};
using Status = Result<Ok>;

} // namespace dextra
