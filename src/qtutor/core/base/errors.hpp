#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace qtutor {

// Base of every error qtutor reports to its user: one line of text, no stack trace.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A value left the range that exact arithmetic holds (Integer's digit limit,
// far beyond any homework), or an approximate value left the range where its
// decimals can be trusted.
class OverflowError : public Error {
public:
    OverflowError() : Error("number too large for exact arithmetic") {}
    explicit OverflowError(const std::string& what) : Error(what) {}
};

// A mathematically impossible request: the inverse of the zero quaternion,
// a zero rotation axis, an angle between quaternions of length zero.
class MathError : public Error {
public:
    using Error::Error;
};

// Text the user typed that cannot be read. Carries the whole input and the
// position of the offending character, so a caret can be printed under it.
class InputError : public Error {
public:
    InputError(const std::string& message, std::string input, std::size_t position)
        : Error(message), m_input(std::move(input)), m_position(position) {}

    const std::string& input() const { return m_input; }
    std::size_t position() const { return m_position; }

private:
    std::string m_input;
    std::size_t m_position;
};

} // namespace qtutor
