// SPDX-License-Identifier: BSD-3-Clause
#include <marco/core/Diagnostic.h>

namespace marco::core
{
std::string Diagnostic::str() const
{
    std::string s;
    if (!file.empty())
    {
        s += file;
        if (line > 0)
        {
            s += ':';
            s += std::to_string(line);
        }
        s += ": ";
    }
    if (severity == Severity::Warning)
    {
        s += "warning: ";
    }
    s += message;
    return s;
}

Diagnostic makeError(std::string file, int line, std::string message)
{
    return Diagnostic{Diagnostic::Severity::Error, std::move(file), line, std::move(message)};
}

Diagnostic makeWarning(std::string file, int line, std::string message)
{
    return Diagnostic{Diagnostic::Severity::Warning, std::move(file), line, std::move(message)};
}

InputError::InputError(Diagnostic d) : std::runtime_error(d.str()), m_diagnostic(std::move(d)) {}

InputError::InputError(std::string file, int line, std::string message)
    : InputError(makeError(std::move(file), line, std::move(message)))
{
}

}  // namespace marco::core
