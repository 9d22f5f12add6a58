// SPDX-License-Identifier: BSD-3-Clause
// Lua 5.4's patterns (reference manual 6.4.1), matched in C++ with every step counted, so that
// the activities' string functions charge their work to the instruction budget (the library's
// own matcher runs in C, where no count hook fires, and backtracks for hours on '.-.-.-.-b').
// Pure C++: it never calls Lua; a malformed pattern or the steps running out are thrown as
// PatternFailure / OutOfSteps, which the Lua binding catches and turns into Lua errors once no
// C++ frame is left to unwind.
#pragma once

#include <cstddef>
#include <cstdint>

namespace marco::activity
{
/** A pattern Lua would reject: a luaL_error format with at most one %d (arg). */
struct PatternFailure
{
    const char* format;
    int arg;
};

/** The steps allowed ran out. */
struct OutOfSteps
{
};

/** One match of one pattern against one subject (indices are 0-based). Trivially destructible
 *  and holds no memory, so a Lua error may jump over it. */
class PatternMatcher
{
public:
    static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    static constexpr int kMaxCaptures = 32;  //!< Lua's LUA_MAXCAPTURES
    static constexpr int kMaxDepth = 200;    //!< nested matches, as Lua's MAXCCALLS
    static constexpr std::ptrdiff_t kUnfinished = -1;
    static constexpr std::ptrdiff_t kPosition = -2;

    struct Capture
    {
        std::size_t start{0};
        std::ptrdiff_t length{0};  //!< or kUnfinished, kPosition
    };
    struct Found
    {
        std::size_t start{kNone}, end{kNone};
        explicit operator bool() const { return start != kNone; }
    };

    /** pattern + from: where matching starts in the pattern (1 past an anchoring '^'). */
    PatternMatcher(const char* subject, std::size_t length, const char* pattern,
                   std::size_t patternLength, std::size_t from);

    /** The steps the next calls may take in all; used() counts them. */
    void allow(std::int64_t steps)
    {
        m_allowed = steps;
        m_used = 0;
    }
    std::int64_t used() const { return m_used; }

    /** The first start at or after `from` (just `from` when anchored) where the pattern
     *  matches with an end other than lastEnd (gmatch's and gsub's rule against an empty match
     *  right after the previous one). Captures are those of that match. */
    Found search(std::size_t from, bool anchored, std::size_t lastEnd = kNone);

    /** The pattern as a plain string: its first occurrence at or after `from`. */
    Found searchPlain(std::size_t from);

    int captureCount() const { return m_level; }
    const Capture& capture(int i) const { return m_captures[i]; }

private:
    char pat(std::size_t p) const { return p < m_patternLength ? m_pattern[p] : '\0'; }
    unsigned char sub(std::size_t s) const
    {
        return s < m_length ? static_cast<unsigned char>(m_subject[s]) : 0;
    }
    void tick(std::int64_t n = 1)
    {
        m_used += n;
        if (m_used > m_allowed)
        {
            throw OutOfSteps{};
        }
    }

    std::size_t matchFrom(std::size_t s, std::size_t p);
    std::size_t matchItems(std::size_t s, std::size_t p);
    std::size_t itemEnd(std::size_t p);
    bool matchesItem(std::size_t s, std::size_t p, std::size_t ep);
    bool inSet(unsigned char c, std::size_t p, std::size_t close);
    std::size_t longest(std::size_t s, std::size_t p, std::size_t ep);
    std::size_t shortest(std::size_t s, std::size_t p, std::size_t ep);
    std::size_t openCapture(std::size_t s, std::size_t p, std::ptrdiff_t kind);
    std::size_t closeCapture(std::size_t s, std::size_t p);
    std::size_t backReference(std::size_t s, char digit);
    std::size_t balanced(std::size_t s, std::size_t p);

    const char* m_subject;
    std::size_t m_length;
    const char* m_pattern;
    std::size_t m_patternLength;
    std::size_t m_from;
    std::int64_t m_allowed{0}, m_used{0};
    int m_depth{0};
    int m_level{0};
    Capture m_captures[kMaxCaptures];
};

/** Whether the character class letter cl (as in %cl) takes c: the C locale's classes, an
 *  upper-case letter the complement; any other character stands for itself. */
bool inClass(unsigned char c, unsigned char cl);
}  // namespace marco::activity
