// SPDX-License-Identifier: BSD-3-Clause
// Written from the Lua 5.4 reference manual (6.4.1) and checked against the real library by
// PatternMatch_unittest. Where the manual is silent the library's observable behaviour is
// kept, errors included: a pattern is checked only as far as matching reaches (as Lua does),
// and a pattern past kMaxDepth nested matches is "pattern too complex". A pattern's end reads
// as '\0', like the terminator Lua's C code sees.
#include "PatternMatcher.h"

#include <cctype>
#include <cstring>

namespace marco::activity
{
using Size = std::size_t;

bool inClass(unsigned char c, unsigned char cl)
{
    bool in = false;
    switch (std::tolower(cl))
    {
        case 'a':
            in = std::isalpha(c) != 0;
            break;
        case 'c':
            in = std::iscntrl(c) != 0;
            break;
        case 'd':
            in = std::isdigit(c) != 0;
            break;
        case 'g':
            in = std::isgraph(c) != 0;
            break;
        case 'l':
            in = std::islower(c) != 0;
            break;
        case 'p':
            in = std::ispunct(c) != 0;
            break;
        case 's':
            in = std::isspace(c) != 0;
            break;
        case 'u':
            in = std::isupper(c) != 0;
            break;
        case 'w':
            in = std::isalnum(c) != 0;
            break;
        case 'x':
            in = std::isxdigit(c) != 0;
            break;
        case 'z':  // (not in the 5.4 manual, still in its library: the zero byte)
            in = c == 0;
            break;
        default:
            return cl == c;  // an escaped character stands for itself (%%, %., %])
    }
    return std::isupper(cl) != 0 ? !in : in;
}

PatternMatcher::PatternMatcher(const char* subject, Size length, const char* pattern,
                               Size patternLength, Size from)
    : m_subject(subject),
      m_length(length),
      m_pattern(pattern),
      m_patternLength(patternLength),
      m_from(from)
{
}

PatternMatcher::Found PatternMatcher::search(Size from, bool anchored, Size lastEnd)
{
    for (Size s = from; s <= m_length; ++s)
    {
        m_level = 0;
        m_depth = 0;
        const Size e = matchFrom(s, m_from);
        if (e != kNone && e != lastEnd)
        {
            return {s, e};
        }
        if (anchored)
        {
            break;
        }
    }
    return {};
}

PatternMatcher::Found PatternMatcher::searchPlain(Size from)
{
    m_level = 0;
    const Size n = m_patternLength;
    if (n == 0)
    {
        return {from, from};
    }
    if (n > m_length - from)
    {
        return {};
    }
    const Size last = m_length - n;  // the last start that fits
    for (Size at = from; at <= last;)
    {
        const void* hit = std::memchr(m_subject + at, m_pattern[0], last - at + 1);
        const Size h =
            hit ? static_cast<Size>(static_cast<const char*>(hit) - m_subject) : last + 1;
        tick(static_cast<std::int64_t>((h - at) / 64 + 1));  // memchr's scan, 64 bytes a step
        if (!hit)
        {
            break;
        }
        Size k = 1;
        while (k < n && m_subject[h + k] == m_pattern[k])
        {
            ++k;
        }
        tick(static_cast<std::int64_t>(k));
        if (k == n)
        {
            return {h, h + n};
        }
        at = h + 1;
    }
    return {};
}

/** One nested match: counted against kMaxDepth. */
Size PatternMatcher::matchFrom(Size s, Size p)
{
    if (m_depth >= kMaxDepth)
    {
        throw PatternFailure{"pattern too complex", 0};
    }
    ++m_depth;
    const Size e = matchItems(s, p);
    --m_depth;
    return e;
}

/** Matches the pattern from p at s: the end of the match, or kNone. Single items and the
 *  items that cannot backtrack loop here; what can backtrack recurses. */
Size PatternMatcher::matchItems(Size s, Size p)
{
    for (;;)
    {
        tick();
        if (p >= m_patternLength)
        {
            return s;
        }
        const char c = m_pattern[p];
        if (c == '(')
        {
            return pat(p + 1) == ')' ? openCapture(s, p + 2, kPosition)
                                     : openCapture(s, p + 1, kUnfinished);
        }
        if (c == ')')
        {
            return closeCapture(s, p + 1);
        }
        if (c == '$' && p + 1 == m_patternLength)
        {
            return s == m_length ? s : kNone;
        }
        if (c == '%')
        {
            const char k = pat(p + 1);
            if (k == 'b')
            {
                s = balanced(s, p + 2);
                if (s == kNone)
                {
                    return kNone;
                }
                p += 4;
                continue;
            }
            if (k == 'f')
            {
                p += 2;
                if (pat(p) != '[')
                {
                    throw PatternFailure{"missing '[' after '%%f' in pattern", 0};
                }
                const Size ep = itemEnd(p);
                const unsigned char before = s == 0 ? 0 : sub(s - 1);
                if (inSet(before, p, ep - 1) || !inSet(sub(s), p, ep - 1))
                {
                    return kNone;
                }
                p = ep;
                continue;
            }
            if (std::isdigit(static_cast<unsigned char>(k)) != 0)
            {
                s = backReference(s, k);
                if (s == kNone)
                {
                    return kNone;
                }
                p += 2;
                continue;
            }
        }
        // a single-character item, maybe quantified
        const Size ep = itemEnd(p);
        const char q = pat(ep);
        if (!matchesItem(s, p, ep))
        {
            if (q == '*' || q == '?' || q == '-')  // zero of it is fine
            {
                p = ep + 1;
                continue;
            }
            return kNone;
        }
        switch (q)
        {
            case '?':
            {
                const Size e = matchFrom(s + 1, ep + 1);
                if (e != kNone)
                {
                    return e;
                }
                p = ep + 1;
                continue;
            }
            case '+':
                return longest(s + 1, p, ep);
            case '*':
                return longest(s, p, ep);
            case '-':
                return shortest(s, p, ep);
            default:
                ++s;
                p = ep;
                continue;
        }
    }
}

/** Just past the single-character item at p (a character, %x, or a set). */
Size PatternMatcher::itemEnd(Size p)
{
    const char c = m_pattern[p++];
    if (c == '%')
    {
        if (p >= m_patternLength)
        {
            throw PatternFailure{"malformed pattern (ends with '%%')", 0};
        }
        return p + 1;
    }
    if (c != '[')
    {
        return p;
    }
    if (pat(p) == '^')
    {
        ++p;
    }
    do  // (the first character is the set's even when it is ']')
    {
        if (p >= m_patternLength)
        {
            throw PatternFailure{"malformed pattern (missing ']')", 0};
        }
        tick();
        if (m_pattern[p++] == '%' && p < m_patternLength)
        {
            ++p;
        }
    } while (pat(p) != ']');
    return p + 1;
}

bool PatternMatcher::matchesItem(Size s, Size p, Size ep)
{
    tick();
    if (s >= m_length)
    {
        return false;
    }
    const unsigned char c = sub(s);
    switch (m_pattern[p])
    {
        case '.':
            return true;
        case '%':
            return inClass(c, static_cast<unsigned char>(m_pattern[p + 1]));
        case '[':
            return inSet(c, p, ep - 1);
        default:
            return static_cast<unsigned char>(m_pattern[p]) == c;
    }
}

/** Whether the set from '[' at p to its ']' at close takes c. */
bool PatternMatcher::inSet(unsigned char c, Size p, Size close)
{
    bool takes = true;
    if (m_pattern[p + 1] == '^')
    {
        takes = false;
        ++p;
    }
    while (++p < close)
    {
        tick();
        const auto here = static_cast<unsigned char>(m_pattern[p]);
        if (here == '%')
        {
            ++p;
            if (inClass(c, static_cast<unsigned char>(m_pattern[p])))
            {
                return takes;
            }
        }
        else if (m_pattern[p + 1] == '-' && p + 2 < close)
        {
            p += 2;
            if (here <= c && c <= static_cast<unsigned char>(m_pattern[p]))
            {
                return takes;
            }
        }
        else if (here == c)
        {
            return takes;
        }
    }
    return !takes;
}

/** item* (or item+ from one past its first): as many as match, then fewer. */
Size PatternMatcher::longest(Size s, Size p, Size ep)
{
    Size n = 0;
    while (matchesItem(s + n, p, ep))
    {
        ++n;
    }
    for (;;)
    {
        const Size e = matchFrom(s + n, ep + 1);
        if (e != kNone || n == 0)
        {
            return e;
        }
        --n;
    }
}

/** item-: as few as let the rest match. */
Size PatternMatcher::shortest(Size s, Size p, Size ep)
{
    for (;;)
    {
        const Size e = matchFrom(s, ep + 1);
        if (e != kNone)
        {
            return e;
        }
        if (!matchesItem(s, p, ep))
        {
            return kNone;
        }
        ++s;
    }
}

Size PatternMatcher::openCapture(Size s, Size p, std::ptrdiff_t kind)
{
    if (m_level >= kMaxCaptures)
    {
        throw PatternFailure{"too many captures", 0};
    }
    m_captures[m_level] = {s, kind};
    ++m_level;
    const Size e = matchFrom(s, p);
    if (e == kNone)
    {
        --m_level;
    }
    return e;
}

Size PatternMatcher::closeCapture(Size s, Size p)
{
    int open = m_level - 1;
    while (open >= 0 && m_captures[open].length != kUnfinished)
    {
        --open;
    }
    if (open < 0)
    {
        throw PatternFailure{"invalid pattern capture", 0};
    }
    m_captures[open].length = static_cast<std::ptrdiff_t>(s - m_captures[open].start);
    const Size e = matchFrom(s, p);
    if (e == kNone)
    {
        m_captures[open].length = kUnfinished;
    }
    return e;
}

/** %1-%9: the text of that (closed) capture again. */
Size PatternMatcher::backReference(Size s, char digit)
{
    const int i = digit - '1';
    if (i < 0 || i >= m_level || m_captures[i].length == kUnfinished)
    {
        throw PatternFailure{"invalid capture index %%%d", i + 1};
    }
    if (m_captures[i].length == kPosition)
    {
        return kNone;  // (a position capture has no text: never matches, as in Lua)
    }
    const auto n = static_cast<Size>(m_captures[i].length);
    tick(static_cast<std::int64_t>(n / 64 + 1));
    if (m_length - s >= n && std::memcmp(m_subject + m_captures[i].start, m_subject + s, n) == 0)
    {
        return s + n;
    }
    return kNone;
}

/** %bxy at s (p: at x): up to the y that balances the x. */
Size PatternMatcher::balanced(Size s, Size p)
{
    if (p + 1 >= m_patternLength)
    {
        throw PatternFailure{"malformed pattern (missing arguments to '%%b')", 0};
    }
    if (s >= m_length || m_subject[s] != m_pattern[p])
    {
        return kNone;
    }
    const char open = m_pattern[p], close = m_pattern[p + 1];
    std::int64_t depth = 1;
    for (Size i = s + 1; i < m_length; ++i)
    {
        tick();
        if (m_subject[i] == close)
        {
            if (--depth == 0)
            {
                return i + 1;
            }
        }
        else if (m_subject[i] == open)
        {
            ++depth;
        }
    }
    return kNone;
}
}  // namespace marco::activity
