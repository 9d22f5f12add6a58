// SPDX-License-Identifier: BSD-3-Clause
// string.find, string.match, string.gmatch and string.gsub with Lua 5.4's semantics, their
// pattern matching counted in steps and charged to a budget (Activities: the instruction
// budget of the step). The string metatable's __index is the string table, so s:find(...)
// gets them too.
#pragma once

#include <cstdint>

struct lua_State;

namespace marco::activity
{
/** Where the pattern functions' steps go. Must outlive the states it is installed in. */
struct PatternBudget
{
    /** The steps a match may take now (0 when none are left). */
    std::int64_t (*left)(lua_State* L);
    /** Takes the steps used; raises (a Lua error, or the activity's stop) when they were more
     *  than left() gave. */
    void (*charge)(lua_State* L, std::uint64_t steps);
};

/** Replaces find, match, gmatch and gsub in L's string table (opened already). One step: a
 *  pattern item tried at one position (a set's or a %b's characters, one each), or 64 bytes
 *  of a plain search's scan. */
void openPatterns(lua_State* L, const PatternBudget& budget);
}  // namespace marco::activity
