// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace marco::core
{
/** A message about a user's input: a file (or an INI field) and, when known, a line.
 *  str() gives the classic compiler form "file:line: message", which editors can jump to. */
struct Diagnostic
{
    enum class Severity
    {
        Warning,
        Error
    };

    Severity severity{Severity::Error};
    std::string file;  //!< Path as the user gave it; empty when there is no file.
    int line{0};       //!< 1-based line number; 0 when the message is about the whole file.
    std::string message;

    std::string str() const;
};

using Diagnostics = std::vector<Diagnostic>;

Diagnostic makeError(std::string file, int line, std::string message);
Diagnostic makeWarning(std::string file, int line, std::string message);

/** Thrown by parsers for bad input; caught at the boundary (a loader returning a result value,
 *  a CLI command returning exit code 2, a GUI handler showing a message). */
class InputError : public std::runtime_error
{
public:
    explicit InputError(Diagnostic d);
    InputError(std::string file, int line, std::string message);

    const Diagnostic& diagnostic() const noexcept { return m_diagnostic; }

private:
    Diagnostic m_diagnostic;
};

}  // namespace marco::core
