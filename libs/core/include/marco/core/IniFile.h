// SPDX-License-Identifier: BSD-3-Clause
// The project's own INI files (config/*.ini, missions) read with one set of rules, so that a
// typo is never silently ignored:
// - a key twice in one section is an error naming both lines (MRPT's reader keeps one of them
//   without a word);
// - a key a section does not have is an error naming the key and the nearest known one
//   ("[mission] unknown key 'goal'; did you mean 'goals'?"): loadParams() applies it to every
//   Params struct, requireKnownKeys() to hand-read sections;
// - a section nobody reads is a warning (a shared file may hold other tools' sections, as
//   MRPT's own INI files do), unless its name is a near miss of a known one ("[rastr]"): then
//   it is an error suggesting the right name.
#pragma once

#include <marco/core/Diagnostic.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <string>
#include <string_view>
#include <vector>

namespace marco::core
{
/** Levenshtein distance: insertions, deletions and substitutions of one character. */
std::size_t editDistance(std::string_view a, std::string_view b);

/** The known name that `word` most likely misspells: one that is `word` and a unit
 *  ("speed_mmps" for "speed"), else the nearest by edit distance when it is within
 *  max(2, length / 3) edits, else one that starts with `word` or that `word` starts with.
 *  Empty when none is close. */
std::string nearestName(std::string_view word, const std::vector<std::string>& known);

/** "[section] unknown key 'key'; did you mean 'k'?" (or "; the keys are a, b and c" when no
 *  name is close). */
std::string unknownKeyMessage(const std::string& section, const std::string& key,
                              const std::vector<std::string>& known);

/** Throws InputError (source:line) for the first key of [section] in cfg that is not known. */
void requireKnownKeys(const mrpt::config::CConfigFileBase& cfg, const std::string& section,
                      const std::vector<std::string>& known, const std::string& source);

/** Throws InputError naming both lines when a key appears twice in one section of `text`
 *  (sections that appear twice are one section, as MRPT reads them). */
void requireUniqueKeys(std::string_view text, const std::string& source);

/** An INI file as the project reads its own: end-of-line comments removed (';' or '#' after a
 *  blank), duplicate keys refused. Throws InputError naming the file. */
class IniFile
{
public:
    explicit IniFile(const std::string& path);
    IniFile(const IniFile&) = delete;
    IniFile& operator=(const IniFile&) = delete;

    const mrpt::config::CConfigFileBase& cfg() const { return m_cfg; }
    const std::string& path() const { return m_path; }
    std::vector<std::string> sections() const;

    /** Sections that are not in `known`: a warning each, or an InputError suggesting the known
     *  name when one is a near miss (within 1 edit for names up to 4 letters, 2 beyond). Keys
     *  before the first section are an InputError. */
    Diagnostics checkSections(const std::vector<std::string>& known) const;

private:
    std::string m_path;
    mrpt::config::CConfigFileMemory m_cfg;
};

/** The near-miss rule of IniFile::checkSections for one section name: the known name it
 *  misspells, or empty. */
std::string misspelledSection(const std::string& section, const std::vector<std::string>& known);

}  // namespace marco::core
