// SPDX-License-Identifier: BSD-3-Clause
// One field list per parameter struct drives INI load, INI save and the generated config files.
//
// A Params struct describes its fields once:
//
//   struct RasterParams {
//       double resolution{0.010};  //!< m (Default=10 mm) cell size
//       int nodes{50};
//       template <class Self, class Visitor>
//       static void forEachField(Self& self, Visitor& v)
//       {
//           using namespace core::file_unit;
//           v("resolution_mm", self.resolution, "Cell size of the occupancy grid, mm", mm);
//           v("nodes", self.nodes, "Number of nodes");
//       }
//       void validate() const;   // throws ParamError naming the field
//   };
//
// and loadParams / saveParams / paramsToIni do the rest. Field types: double, float, int,
// unsigned, std::uint64_t, bool, std::string and enums registered with MRPT_ENUM_TYPE_BEGIN.
//
// Structs hold SI (metres, radians, seconds); files keep the thesis' millimetres and degrees.
// A field whose file unit differs names it (a FileUnit, the fourth argument), and is converted
// once, at load and at save; the code that reads the struct never converts.
#pragma once

#include <marco/core/Diagnostic.h>
#include <marco/core/IniFile.h>
#include <marco/core/TextParse.h>
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/typemeta/TEnumType.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace marco::core
{
/** Thrown by a Params struct's validate() for a bad value or combination. */
class ParamError : public std::invalid_argument
{
public:
    ParamError(std::string key, const std::string& message)
        : std::invalid_argument(key + ": " + message), m_key(std::move(key)), m_message(message)
    {
    }
    const std::string& key() const noexcept { return m_key; }
    const std::string& message() const noexcept { return m_message; }

private:
    std::string m_key;
    std::string m_message;
};

/** Throws ParamError(key, message) unless ok. For validate() implementations. */
inline void requireParam(bool ok, const char* key, const std::string& message)
{
    if (!ok)
    {
        throw ParamError(key, message);
    }
}

/** 1-based line of "key" inside "[section]" of an INI file (of the "[section]" line itself
 *  when key is empty), or 0 when not found. */
int findIniLine(const std::string& ini_path, const std::string& section, const std::string& key);

/** How a parameter file writes a quantity that the struct holds in SI: one file unit is
 *  si_num / si_den SI units. Converting multiplies by the numerator before dividing by the
 *  denominator, as mrpt::DEG2RAD does, so 300 mm is exactly 0.3 m and 90 deg is DEG2RAD(90). */
struct FileUnit
{
    double si_num{1.0}, si_den{1.0};
    constexpr double toSI(double file) const { return file * si_num / si_den; }
    constexpr double toFile(double si) const { return si * si_den / si_num; }
    constexpr bool isSI() const { return si_num == si_den; }
};
namespace file_unit
{
inline constexpr FileUnit si{1.0, 1.0};
inline constexpr FileUnit mm{1.0, 1e3};  //!< m in the struct; also mm/s, mm/s²
inline constexpr FileUnit deg{3.14159265358979323846, 180.0};  //!< rad; also deg/s
inline constexpr FileUnit ms{1.0, 1e3};                        //!< s in the struct
inline constexpr FileUnit percent{1.0, 100.0};                 //!< a fraction in the struct
}  // namespace file_unit

namespace detail
{
/** v converted by one of FileUnit's directions (&FileUnit::toFile, &FileUnit::toSI); only
 *  real numbers carry a unit, the other types pass as they are. */
template <class T>
T converted(const T& v, FileUnit unit, double (FileUnit::*direction)(double) const)
{
    if constexpr (std::is_floating_point_v<std::remove_cv_t<T>>)
    {
        return unit.isSI() ? v : static_cast<T>((unit.*direction)(static_cast<double>(v)));
    }
    else
    {
        (void)unit;
        (void)direction;
        return v;
    }
}

template <class E>
std::map<std::string, E> enumNames()
{
    mrpt::typemeta::internal::bimap<E, std::string> m;
    mrpt::typemeta::TEnumTypeFiller<E>::fill(m);
    std::map<std::string, E> out;
    for (const auto& kv : m)
    {
        out.emplace(kv.second, kv.first);
    }
    return out;
}

template <class T>
std::string valueToText(const T& v)
{
    using U = std::remove_cv_t<T>;
    if constexpr (std::is_same_v<U, bool>)
    {
        return v ? "true" : "false";
    }
    else if constexpr (std::is_same_v<U, std::string>)
    {
        return v;
    }
    else if constexpr (std::is_enum_v<U>)
    {
        return mrpt::typemeta::TEnumType<U>::value2name(v);
    }
    else if constexpr (std::is_floating_point_v<U>)
    {
        return formatNumber(static_cast<double>(v), 9);
    }
    else
    {
        static_assert(std::is_integral_v<U>, "unsupported parameter type");
        return std::to_string(v);
    }
}

/** Parses text into v; on failure returns a message like "'abc' is not a number". */
template <class T>
std::string textToValue(std::string_view text, T& v)
{
    using U = std::remove_cv_t<T>;
    text = trim(text);
    if constexpr (std::is_same_v<U, bool>)
    {
        if (text == "true" || text == "1" || text == "yes" || text == "on")
        {
            v = true;
        }
        else if (text == "false" || text == "0" || text == "no" || text == "off")
        {
            v = false;
        }
        else
        {
            return quoteForMessage(text) + " is not true or false";
        }
    }
    else if constexpr (std::is_same_v<U, std::string>)
    {
        v = std::string(text);
    }
    else if constexpr (std::is_enum_v<U>)
    {
        const auto names = enumNames<U>();
        const auto it = names.find(std::string(text));
        if (it == names.end())
        {
            std::string allowed;
            for (const auto& kv : names)
            {
                allowed += (allowed.empty() ? "" : ", ") + kv.first;
            }
            return quoteForMessage(text) + " is not one of: " + allowed;
        }
        v = it->second;
    }
    else if constexpr (std::is_floating_point_v<U>)
    {
        const auto d = parseDouble(text);
        if (!d)
        {
            return quoteForMessage(text) + " is not a number";  // "nan", "inf", "1e999" too
        }
        if (std::fabs(*d) > static_cast<double>(std::numeric_limits<U>::max()))
        {
            return quoteForMessage(text) + " is out of range";  // a float's 3.4e38
        }
        v = static_cast<U>(*d);
    }
    else
    {
        static_assert(std::is_integral_v<U>, "unsupported parameter type");
        const auto i = parseInt(text);
        if (!i)
        {
            return quoteForMessage(text) + " is not a whole number";
        }
        if (*i < static_cast<std::int64_t>(std::numeric_limits<U>::min()) ||
            (*i > 0 && static_cast<std::uint64_t>(*i) > std::numeric_limits<U>::max()))
        {
            return quoteForMessage(text) + " is out of range";
        }
        v = static_cast<U>(*i);
    }
    return {};
}

class LoadVisitor
{
public:
    LoadVisitor(const mrpt::config::CConfigFileBase& cfg, std::string section, std::string source)
        : m_cfg(cfg), m_section(std::move(section)), m_source(std::move(source))
    {
    }

    template <class T>
    void operator()(const char* key, T& value, const char* /*doc*/, FileUnit unit = {})
    {
        m_keys.emplace_back(key);
        if (!m_cfg.keyExists(m_section, key))
        {
            return;
        }
        const std::string text = m_cfg.read_string(m_section, key, "");
        T parsed = converted(value, unit, &FileUnit::toFile);
        const std::string problem = textToValue(text, parsed);
        if (!problem.empty())
        {
            fail(key, problem);
        }
        value = converted(parsed, unit, &FileUnit::toSI);
    }

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const
    {
        const int line = m_source.empty() ? 0 : findIniLine(m_source, m_section, key);
        throw InputError(m_source, line, "[" + m_section + "] " + key + ": " + problem);
    }

    /** Throws InputError for a key of the section that no field has, suggesting the nearest. */
    void requireKnownKeys() const { core::requireKnownKeys(m_cfg, m_section, m_keys, m_source); }

private:
    const mrpt::config::CConfigFileBase& m_cfg;
    std::string m_section;
    std::string m_source;
    std::vector<std::string> m_keys;  //!< the fields', in declaration order
};

struct TextVisitor
{
    std::ostringstream out;
    template <class T>
    void operator()(const char* key, const T& value, const char* doc, FileUnit unit = {})
    {
        out << "# " << doc << "\n"
            << key << " = " << valueToText(converted(value, unit, &FileUnit::toFile)) << "\n";
    }
};

struct SaveVisitor
{
    mrpt::config::CConfigFileBase& cfg;
    const std::string& section;
    template <class T>
    void operator()(const char* key, const T& value, const char* doc, FileUnit unit = {})
    {
        cfg.write(section, key, valueToText(converted(value, unit, &FileUnit::toFile)), -1, -1,
                  doc);
    }
};

struct KeyListVisitor
{
    std::vector<std::string> keys;
    template <class T>
    void operator()(const char* key, const T& /*value*/, const char* /*doc*/,
                    FileUnit /*unit*/ = {})
    {
        keys.emplace_back(key);
    }
};
}  // namespace detail

/** Loads every field of p present in [section]; absent keys keep their current value.
 *  Then p.validate() runs. Bad values, and keys the struct does not have (most often a typo:
 *  the message suggests the nearest field), throw InputError naming source (the INI file, when
 *  known), its line, the section and the key. Returns warnings (none at present; kept for the
 *  callers that print them). Duplicate keys are IniFile's to refuse: cfg holds one of each. */
template <class P>
Diagnostics loadParams(P& p, const mrpt::config::CConfigFileBase& cfg, const std::string& section,
                       const std::string& source = {})
{
    P candidate = p;
    detail::LoadVisitor v(cfg, section, source);
    P::forEachField(candidate, v);
    v.requireKnownKeys();
    try
    {
        candidate.validate();
    }
    catch (const ParamError& e)
    {
        v.fail(e.key(), e.message());
    }
    p = candidate;
    return {};
}

/** Writes every field of p into [section], each with its documentation as a comment. */
template <class P>
void saveParams(const P& p, mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
    detail::SaveVisitor v{cfg, section};
    P::forEachField(p, v);
}

/** The INI text of one section: "[section]", then "# doc" and "key = value" per field. */
template <class P>
std::string paramsToIni(const P& p, const std::string& section)
{
    detail::TextVisitor v;
    v.out << "[" << section << "]\n";
    P::forEachField(p, v);
    return v.out.str();
}

/** The keys of a Params struct, in declaration order. */
template <class P>
std::vector<std::string> paramKeys()
{
    detail::KeyListVisitor v;
    const P p{};
    P::forEachField(p, v);
    return v.keys;
}

}  // namespace marco::core
