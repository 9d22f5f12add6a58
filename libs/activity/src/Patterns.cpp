// SPDX-License-Identifier: BSD-3-Clause
// The string library's pattern functions on PatternMatcher, with Lua 5.4's arguments, results
// and messages (PatternMatch_unittest compares them with the real library's). Lua's errors
// are longjmps: the only C++ objects alive when one is raised are trivially destructible (the
// matcher, string views); what the matcher throws is caught before any Lua call.
#include "PatternMatcher.h"

#include <marco/activity/Patterns.h>

#include <lua.hpp>
#include <string_view>

namespace marco::activity
{
namespace
{
using Size = std::size_t;
using Found = PatternMatcher::Found;

const PatternBudget& budgetOf(lua_State* L)
{
    return *static_cast<const PatternBudget*>(lua_touserdata(L, lua_upvalueindex(1)));
}

/** 0-based start from a 1-based init that may count from the end (Lua's rule; past the end it
 *  stays past). */
Size startOf(lua_Integer init, Size length)
{
    if (init > 0)
    {
        return static_cast<Size>(init) - 1;
    }
    if (init == 0 || static_cast<lua_Unsigned>(-(init + 1)) >= length)  // (no overflow at min)
    {
        return 0;
    }
    return length - static_cast<Size>(-init);
}

Found attempt(PatternMatcher& m, Size from, bool anchored, Size lastEnd, bool plain,
              PatternFailure& failure) noexcept
{
    try
    {
        return plain ? m.searchPlain(from) : m.search(from, anchored, lastEnd);
    }
    catch (const OutOfSteps&)
    {
        // (used() is past what was allowed: the charge stops the activity)
    }
    catch (const PatternFailure& f)
    {
        failure = f;
    }
    return {};
}

/** A search with its steps charged; a malformed pattern raised as Lua's error. */
Found search(lua_State* L, PatternMatcher& m, Size from, bool anchored,
             Size lastEnd = PatternMatcher::kNone, bool plain = false)
{
    const PatternBudget& budget = budgetOf(L);
    m.allow(budget.left(L));
    PatternFailure failure{nullptr, 0};
    const Found found = attempt(m, from, anchored, lastEnd, plain, failure);
    budget.charge(L, static_cast<std::uint64_t>(m.used()));
    if (failure.format)
    {
        luaL_error(L, failure.format, failure.arg);
    }
    return found;
}

/** Capture i of the last match (i 0 with none: the whole match [s, e)). */
void pushCapture(lua_State* L, const PatternMatcher& m, const char* subject, int i, Size s, Size e)
{
    if (i >= m.captureCount())
    {
        if (i != 0)
        {
            luaL_error(L, "invalid capture index %%%d", i + 1);
        }
        lua_pushlstring(L, subject + s, e - s);
        return;
    }
    const auto& c = m.capture(i);
    if (c.length == PatternMatcher::kUnfinished)
    {
        luaL_error(L, "unfinished capture");
    }
    if (c.length == PatternMatcher::kPosition)
    {
        lua_pushinteger(L, static_cast<lua_Integer>(c.start) + 1);
        return;
    }
    lua_pushlstring(L, subject + c.start, static_cast<Size>(c.length));
}

/** The captures (the whole match when there are none and whole is true); how many. */
int pushCaptures(lua_State* L, const PatternMatcher& m, const char* subject, Found f, bool whole)
{
    const int n = m.captureCount() == 0 && whole ? 1 : m.captureCount();
    luaL_checkstack(L, n, "too many captures");
    for (int i = 0; i < n; ++i)
    {
        pushCapture(L, m, subject, i, f.start, f.end);
    }
    return n;
}

bool anchoredPattern(const char* p, Size lp)
{
    return lp > 0 && p[0] == '^';
}

/** string.find (find) and string.match. */
int findOrMatch(lua_State* L, bool find)
{
    Size ls = 0, lp = 0;
    const char* s = luaL_checklstring(L, 1, &ls);
    const char* p = luaL_checklstring(L, 2, &lp);
    const Size init = startOf(luaL_optinteger(L, 3, 1), ls);
    if (init > ls)
    {
        luaL_pushfail(L);
        return 1;
    }
    const bool plain =
        find && (lua_toboolean(L, 4) != 0 ||
                 std::string_view(p, lp).find_first_of("^$*+?.([%-") == std::string_view::npos);
    const bool anchored = !plain && anchoredPattern(p, lp);
    PatternMatcher m(s, ls, p, lp, anchored ? 1 : 0);
    const Found f = search(L, m, init, anchored, PatternMatcher::kNone, plain);
    if (!f)
    {
        luaL_pushfail(L);
        return 1;
    }
    if (!find)
    {
        return pushCaptures(L, m, s, f, true);
    }
    lua_pushinteger(L, static_cast<lua_Integer>(f.start) + 1);
    lua_pushinteger(L, static_cast<lua_Integer>(f.end));
    return 2 + (plain ? 0 : pushCaptures(L, m, s, f, false));
}

int luaFind(lua_State* L)
{
    return findOrMatch(L, true);
}
int luaMatch(lua_State* L)
{
    return findOrMatch(L, false);
}

/** gmatch's iterator. Upvalues: 1 the budget, 2 the subject, 3 the pattern, 4 where the next
 *  search starts, 5 the end of the last match (-1: none). */
int gmatchNext(lua_State* L)
{
    Size ls = 0, lp = 0;
    const char* s = lua_tolstring(L, lua_upvalueindex(2), &ls);
    const char* p = lua_tolstring(L, lua_upvalueindex(3), &lp);
    const auto from = static_cast<Size>(lua_tointeger(L, lua_upvalueindex(4)));
    const lua_Integer last = lua_tointeger(L, lua_upvalueindex(5));
    if (from > ls)
    {
        return 0;
    }
    PatternMatcher m(s, ls, p, lp, 0);  // ('^' is no anchor here: it would end the iteration)
    const Found f =
        search(L, m, from, false, last < 0 ? PatternMatcher::kNone : static_cast<Size>(last));
    if (!f)
    {
        lua_pushinteger(L, static_cast<lua_Integer>(ls) + 1);
        lua_replace(L, lua_upvalueindex(4));
        return 0;
    }
    lua_pushinteger(L, static_cast<lua_Integer>(f.end));
    lua_pushvalue(L, -1);
    lua_replace(L, lua_upvalueindex(4));
    lua_replace(L, lua_upvalueindex(5));
    return pushCaptures(L, m, s, f, true);
}

int luaGmatch(lua_State* L)
{
    Size ls = 0;
    luaL_checklstring(L, 1, &ls);
    luaL_checkstring(L, 2);
    const Size init = startOf(luaL_optinteger(L, 3, 1), ls);
    lua_settop(L, 2);
    lua_pushlightuserdata(L, lua_touserdata(L, lua_upvalueindex(1)));
    lua_insert(L, 1);
    lua_pushinteger(L, static_cast<lua_Integer>(init > ls ? ls + 1 : init));
    lua_pushinteger(L, -1);
    lua_pushcclosure(L, gmatchNext, 5);
    return 1;
}

/** gsub's replacement string (argument 3) for the match [s, e): %0-%9 and %%. */
void addTemplate(lua_State* L, luaL_Buffer& b, const PatternMatcher& m, const char* subject,
                 Found f)
{
    Size l = 0;
    const char* r = lua_tolstring(L, 3, &l);
    const std::string_view text(r, l);
    Size at = 0;
    for (Size pc = text.find('%'); pc != std::string_view::npos; pc = text.find('%', at))
    {
        luaL_addlstring(&b, r + at, pc - at);
        const char k = pc + 1 < l ? r[pc + 1] : '\0';
        if (k == '%')
        {
            luaL_addchar(&b, '%');
        }
        else if (k == '0')
        {
            luaL_addlstring(&b, subject + f.start, f.end - f.start);
        }
        else if (k >= '1' && k <= '9')
        {
            pushCapture(L, m, subject, k - '1', f.start, f.end);
            luaL_tolstring(L, -1, nullptr);
            lua_remove(L, -2);
            luaL_addvalue(&b);
        }
        else
        {
            luaL_error(L, "invalid use of '%c' in replacement string", '%');
        }
        at = pc + 2;
    }
    luaL_addlstring(&b, r + at, l - at);
}

/** gsub's replacement for the match [s, e) by a table or a function; false or nil keeps the
 *  match. Returns whether the text changed. */
bool addLookedUp(lua_State* L, luaL_Buffer& b, const PatternMatcher& m, const char* subject,
                 Found f, int type)
{
    if (type == LUA_TFUNCTION)
    {
        lua_pushvalue(L, 3);
        const int n = pushCaptures(L, m, subject, f, true);
        lua_call(L, n, 1);
    }
    else
    {
        pushCapture(L, m, subject, 0, f.start, f.end);
        lua_gettable(L, 3);
    }
    if (lua_toboolean(L, -1) == 0)
    {
        lua_pop(L, 1);
        luaL_addlstring(&b, subject + f.start, f.end - f.start);
        return false;
    }
    if (lua_isstring(L, -1) == 0)
    {
        luaL_error(L, "invalid replacement value (a %s)", luaL_typename(L, -1));
    }
    luaL_addvalue(&b);
    return true;
}

int luaGsub(lua_State* L)
{
    Size ls = 0, lp = 0;
    const char* s = luaL_checklstring(L, 1, &ls);
    const char* p = luaL_checklstring(L, 2, &lp);
    const int type = lua_type(L, 3);
    const lua_Integer most = luaL_optinteger(L, 4, static_cast<lua_Integer>(ls) + 1);
    luaL_argexpected(
        L,
        type == LUA_TNUMBER || type == LUA_TSTRING || type == LUA_TFUNCTION || type == LUA_TTABLE,
        3, "string/function/table");
    const bool anchored = anchoredPattern(p, lp);
    PatternMatcher m(s, ls, p, lp, anchored ? 1 : 0);
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    Size at = 0, last = PatternMatcher::kNone;
    lua_Integer n = 0;
    bool changed = false;
    while (n < most)
    {
        const Found f = search(L, m, at, anchored, last);
        if (!f)
        {
            break;
        }
        luaL_addlstring(&b, s + at, f.start - at);
        ++n;
        if (type == LUA_TFUNCTION || type == LUA_TTABLE)
        {
            changed = addLookedUp(L, b, m, s, f, type) || changed;
        }
        else
        {
            addTemplate(L, b, m, s, f);
            changed = true;
        }
        at = last = f.end;
        if (anchored)
        {
            break;
        }
    }
    if (!changed)
    {
        lua_pushvalue(L, 1);
    }
    else
    {
        luaL_addlstring(&b, s + at, ls - at);
        luaL_pushresult(&b);
    }
    lua_pushinteger(L, n);
    return 2;
}
}  // namespace

void openPatterns(lua_State* L, const PatternBudget& budget)
{
    const luaL_Reg functions[] = {{"find", luaFind},
                                  {"match", luaMatch},
                                  {"gmatch", luaGmatch},
                                  {"gsub", luaGsub},
                                  {nullptr, nullptr}};
    lua_getglobal(L, LUA_STRLIBNAME);
    lua_pushlightuserdata(L, const_cast<PatternBudget*>(&budget));
    luaL_setfuncs(L, functions, 1);
    lua_pop(L, 1);
}
}  // namespace marco::activity
