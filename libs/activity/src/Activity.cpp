// SPDX-License-Identifier: BSD-3-Clause
// Lua's errors are longjmps here (the system's liblua is C): a function that raises one keeps
// no C++ object alive at that point; messages are built in helpers that return first.
#include <marco/activity/Activity.h>
#include <marco/activity/Patterns.h>
#include <marco/core/Diagnostic.h>
#include <marco/core/Params.h>
#include <marco/core/TextParse.h>
#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <lua.hpp>

namespace marco::activity
{
std::string stateName(ActivityState s)
{
    switch (s)
    {
        case ActivityState::Running:
            return "running";
        case ActivityState::Waiting:
            return "waiting";
        case ActivityState::Paused:
            return "paused";
        case ActivityState::Finished:
            return "finished";
        case ActivityState::Failed:
            return "failed";
    }
    return "unknown";
}

void ActivityParams::validate() const
{
    core::requireParam(
        instruction_limit >= kMinInstructions && instruction_limit <= kMaxInstructions,
        "instruction_limit",
        std::to_string(instruction_limit) + " is outside " + std::to_string(kMinInstructions) +
            " to " + std::to_string(kMaxInstructions));
    core::requireParam(
        memory_limit_mb >= kMinMemoryMb && memory_limit_mb <= kMaxMemoryMb, "memory_limit_mb",
        core::formatNumber(memory_limit_mb) + " MB is outside " + core::formatNumber(kMinMemoryMb) +
            " to " + core::formatNumber(kMaxMemoryMb) + " MB");
}

/** One activity: its Lua state and the limits every thread of that state shares (each
 *  thread's extra space points here). */
struct Script
{
    Activities::Impl* owner{nullptr};
    std::string name, path;
    lua_State* L{nullptr};   //!< its own state
    lua_State* co{nullptr};  //!< the script's coroutine
    ActivityState state{ActivityState::Running};
    bool paused{false};
    double wakeAt{0};
    std::string error;

    int hookEvery{1000};      //!< instructions between two calls of the count hook
    std::int64_t budget{0};   //!< instructions left in this step
    std::size_t bytes{0};     //!< what the state holds
    std::size_t maxBytes{0};  //!< the memory limit
    bool stopped{false};      //!< a limit was hit: every thread raises from now on
    bool needsWhere{false};   //!< stopReason still lacks its file:line (the allocator has none)
    std::string stopReason;   //!< file:line: which limit
    struct Refusal
    {
        const void* ptr{nullptr};
        std::size_t osize{0}, nsize{0};
        bool pending{false};
    } refused;  //!< the last allocation refused (Lua asks once more after an emergency collection)

    ~Script()
    {
        if (L)
        {
            lua_close(L);
        }
    }
};

struct Activities::Impl
{
    robot::Robot& robot;
    std::function<void(const std::string&)> log;
    ActivityParams params;
    double now{0};
    bool quiet{false};  //!< closing in the destructor: lines are dropped
    std::vector<std::unique_ptr<Script>> scripts;
    struct Added
    {
        std::string table, name, full;  //!< full: "table.name", for messages
        ScriptFunction fn;
    };
    std::vector<Added> functions;

    void say(const std::string& line) const
    {
        if (!quiet && log)
        {
            log(line);
        }
    }
};

namespace
{
const char* const kFinalizers =
    "marco.finalizers";                          //!< registry: object -> its sentinel (weak keys)
const char* const kSentinel = "marco.sentinel";  //!< registry: the sentinels' metatable

Script& scriptOf(lua_State* L)
{
    return **static_cast<Script**>(lua_getextraspace(L));
}

/** "file:line: " of the innermost Lua function on T's stack (a coroutine an error ended keeps
 *  its stack), or "" when there is none. */
std::string where(lua_State* T)
{
    lua_Debug ar;
    for (int level = 0; lua_getstack(T, level, &ar) != 0; ++level)
    {
        if (lua_getinfo(T, "Sl", &ar) != 0 && ar.currentline > 0)
        {
            const std::string source = ar.source[0] == '@' ? ar.source + 1 : ar.short_src;
            return source + ":" + std::to_string(ar.currentline) + ": ";
        }
    }
    return "";
}

std::string instructionMessage(const Script& s)
{
    return "instruction limit of " + std::to_string(s.owner->params.instruction_limit) +
           " per step exceeded (wait() gives the control loop its turn)";
}

std::string memoryMessage(const Script& s)
{
    return "memory limit of " + core::formatNumber(s.owner->params.memory_limit_mb) +
           " MB exceeded";
}

/** Marks the activity stopped; the first reason is the one reported. at: where it happened,
 *  when known. */
void stopActivity(Script& s, lua_State* at, const std::string& what)
{
    if (s.stopped)
    {
        return;
    }
    s.stopped = true;
    s.stopReason = (at ? where(at) : std::string()) + what;
    s.needsWhere = at == nullptr;
}

void placeStop(Script& s, lua_State* T)
{
    if (s.needsWhere)
    {
        s.stopReason = where(T) + s.stopReason;
        s.needsWhere = false;
    }
}

void countHook(lua_State* L, lua_Debug* ar);

/** Raises the stop from a C function (not from the hook) and re-arms this thread's hook for
 *  every instruction: a pcall may catch the error, the next instruction after it stops again. */
int raiseStop(lua_State* L)
{
    Script& s = scriptOf(L);
    placeStop(s, L);
    lua_sethook(L, countHook, LUA_MASKCOUNT, 1);
    lua_pushstring(L, s.stopReason.c_str());
    return lua_error(L);
}

/** Every hookEvery instructions of any thread of the state: charged to the step's budget.
 *  Once stopped, it fires at every instruction of the thread and yields it, out of any pcall
 *  (a yield is not an error), up to the step's resume or the coroutine's resumer, which is
 *  stopped in turn. Where a yield is impossible (inside a C function) it raises an error; Lua
 *  then runs the rest of that thread with hooks off until a pcall catches it, so xpcall's
 *  handlers and a dead coroutine's __close are not run once stopped (see the wrappers). */
void countHook(lua_State* L, lua_Debug*)
{
    Script& s = scriptOf(L);
    if (!s.stopped)
    {
        s.budget -= s.hookEvery;
        if (s.budget >= 0)
        {
            return;
        }
        stopActivity(s, L, instructionMessage(s));
    }
    placeStop(s, L);
    lua_sethook(L, countHook, LUA_MASKCOUNT, 1);
    if (lua_isyieldable(L))
    {
        lua_yield(L, 0);
        return;
    }
    lua_pushstring(L, s.stopReason.c_str());
    lua_error(L);
}

/** Charges n instructions for work done in C; raises the stop when the budget is spent. */
void charge(lua_State* L, lua_Unsigned n)
{
    Script& s = scriptOf(L);
    if (!s.stopped)
    {
        if (s.budget >= 0 && n <= static_cast<lua_Unsigned>(s.budget))
        {
            s.budget -= static_cast<std::int64_t>(n);
            return;
        }
        s.budget = -1;
        stopActivity(s, L, instructionMessage(s));
    }
    raiseStop(L);
}

/** Pattern matching (string.find, ...) runs in C++ steps, charged as instructions. */
std::int64_t patternStepsLeft(lua_State* L)
{
    const Script& s = scriptOf(L);
    return s.stopped ? 0 : std::max<std::int64_t>(s.budget, 0);
}
void chargePatternSteps(lua_State* L, std::uint64_t steps)
{
    charge(L, steps);
}
const PatternBudget kPatternBudget{patternStepsLeft, chargePatternSteps};

/** Bytes allocated charged as one instruction: work done in C or by the `..` operator that
 *  makes new data (s:upper() of a long string, table.concat, s .. "x") runs few or no
 *  instructions, and a loop of it ran for hours. At 1 KB an instruction, filling the whole
 *  memory limit costs a few percent of the instruction limit, so the memory limit still
 *  fires first for a script that holds what it makes. */
constexpr std::size_t kBytesPerInstruction = 1024;

/** The state's allocator (lua_Alloc): counts the bytes Lua asks for and refuses what would
 *  pass the limit. A shrink never fails (the manual's rule). A refusal stops the activity once
 *  it is final: Lua's core collects garbage and asks again, the auxiliary library's buffers do
 *  not, so a refusal not followed by the same request (or refused again) is final. */
void* allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize)
{
    Script& s = *static_cast<Script*>(ud);
    const std::size_t old = ptr ? osize : 0;  // (with no block, osize is the kind of object)
    if (nsize == 0)
    {
        std::free(ptr);
        s.bytes -= old;
        return nullptr;
    }
    if (nsize <= old)
    {
        void* p = std::realloc(ptr, nsize);
        s.bytes -= old - nsize;
        return p ? p : ptr;  // (the old block is big enough)
    }
    const bool again = s.refused.pending && s.refused.ptr == ptr && s.refused.osize == osize &&
                       s.refused.nsize == nsize;
    if (s.refused.pending && !again)
    {
        stopActivity(s, nullptr, memoryMessage(s));
    }
    void* p = nsize - old <= s.maxBytes - std::min(s.bytes, s.maxBytes) ? std::realloc(ptr, nsize)
                                                                        : nullptr;
    if (p)
    {
        s.bytes += nsize - old;
        s.refused.pending = false;
        // the bytes made are charged; a spent budget arms the hook at once on the script's
        // coroutine (lua_sethook may be called at any time), within hookEvery instructions on
        // any other
        s.budget -= static_cast<std::int64_t>((nsize - old) / kBytesPerInstruction);
        if (s.budget < 0 && !s.stopped && s.co)
        {
            lua_sethook(s.co, countHook, LUA_MASKCOUNT, 1);
        }
        return p;
    }
    if (again)
    {
        stopActivity(s, nullptr, memoryMessage(s));
    }
    s.refused = {ptr, osize, nsize, true};
    return nullptr;
}

/** After a step: a refusal still pending was final. */
void settleMemory(Script& s)
{
    if (s.refused.pending)
    {
        s.refused.pending = false;
        stopActivity(s, nullptr, memoryMessage(s));
    }
}

/** Raises a Lua error with the script's position: only once no C++ object is alive (Lua's
 *  errors jump over C++ frames). */
int raise(lua_State* L, const char* message)
{
    luaL_where(L, 1);
    lua_pushstring(L, message);
    lua_concat(L, 2);
    return lua_error(L);
}

/** Argument i as a finite number; else a script error naming the function. */
double finiteArg(lua_State* L, int i, const char* function)
{
    const double v = luaL_checknumber(L, i);
    if (!std::isfinite(v))
    {
        luaL_error(L, "%s: argument %d is %s, not a finite number", function, i,
                   std::isnan(v) ? "nan"
                   : v > 0       ? "inf"
                                 : "-inf");
    }
    return v;
}

void pushOutside(lua_State* L, const char* function, double v, const char* unit)
{
    const std::string max = core::formatNumber(kMaxCommand);
    const std::string text = std::string(function) + ": " + core::formatNumber(v) + " " + unit +
                             " is outside -" + max + " to " + max + " " + unit;
    lua_pushstring(L, text.c_str());
}

/** A robot command's argument: finite and at most kMaxCommand in size. */
double commandArg(lua_State* L, const char* function, const char* unit)
{
    const double v = finiteArg(L, 1, function);
    if (std::abs(v) > kMaxCommand)
    {
        luaL_where(L, 1);
        pushOutside(L, function, v, unit);
        lua_concat(L, 2);
        lua_error(L);
    }
    return v;
}

int luaWait(lua_State* L)
{
    Script& s = scriptOf(L);
    const double seconds = finiteArg(L, 1, "wait");
    s.wakeAt = s.owner->now + std::max(0.0, seconds);
    s.state = ActivityState::Waiting;
    return lua_yield(L, 0);
}

int luaPrint(lua_State* L)
{
    const int n = lua_gettop(L);
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 1; i <= n; ++i)
    {
        luaL_tolstring(L, i, nullptr);
        luaL_addvalue(&b);
        if (i < n)
        {
            luaL_addchar(&b, '\t');
        }
    }
    luaL_pushresult(&b);
    Script& s = scriptOf(L);
    s.owner->say(s.name + ": " + lua_tostring(L, -1));
    return 0;
}

robot::Robot& robotOf(lua_State* L)
{
    return scriptOf(L).owner->robot;
}

int luaVelocity(lua_State* L)
{
    robotOf(L).setVelocity(commandArg(L, "robot.velocity", "mm/s") / 1000.0);
    return 0;
}
int luaTurn(lua_State* L)
{
    robotOf(L).setRotationalVelocity(mrpt::DEG2RAD(commandArg(L, "robot.turn", "deg/s")));
    return 0;
}
int luaHeading(lua_State* L)
{
    robotOf(L).setHeading(mrpt::DEG2RAD(commandArg(L, "robot.heading", "deg")));
    return 0;
}
int luaDeltaHeading(lua_State* L)
{
    robotOf(L).setDeltaHeading(mrpt::DEG2RAD(commandArg(L, "robot.delta_heading", "deg")));
    return 0;
}
int luaMove(lua_State* L)
{
    robotOf(L).move(commandArg(L, "robot.move", "mm") / 1000.0);
    return 0;
}
int luaStop(lua_State* L)
{
    robotOf(L).stop();
    return 0;
}
int luaPose(lua_State* L)
{
    const auto p = robotOf(L).state().odometry;
    lua_pushnumber(L, p.x * 1000);
    lua_pushnumber(L, p.y * 1000);
    lua_pushnumber(L, mrpt::RAD2DEG(p.phi));
    return 3;
}
int luaEstimate(lua_State* L)
{
    const auto s = robotOf(L).state();
    if (!s.wheel_odometry)  // (no localiser: no estimate)
    {
        lua_pushnil(L);
        return 1;
    }
    lua_pushnumber(L, s.odometry.x * 1000);
    lua_pushnumber(L, s.odometry.y * 1000);
    lua_pushnumber(L, mrpt::RAD2DEG(s.odometry.phi));
    lua_pushboolean(L, s.estimate_converged.value_or(false) ? 1 : 0);
    return 4;
}
int luaTime(lua_State* L)
{
    lua_pushnumber(L, robotOf(L).state().time);
    return 1;
}
int luaSonar(lua_State* L)
{
    const lua_Integer i = luaL_checkinteger(L, 1);
    bool exists = false, echo = false;
    double range = 0;
    {
        const auto state = robotOf(L).state();
        exists = i >= 0 && i < static_cast<lua_Integer>(state.sonars.size());
        if (exists)
        {
            echo = state.sonars[static_cast<std::size_t>(i)].echo;
            range = state.sonars[static_cast<std::size_t>(i)].range;
        }
    }
    if (!exists)
    {
        return raise(L, "robot.sonar: no such sonar");
    }
    echo ? lua_pushnumber(L, range * 1000) : lua_pushnil(L);
    return 1;
}
/** robot.bumped() -> any, front, rear: whether a bumper is pressed, and which. */
int luaBumped(lua_State* L)
{
    const robot::Bumpers b = robotOf(L).state().bumpers;
    lua_pushboolean(L, b.any() ? 1 : 0);
    lua_pushboolean(L, b.front != 0 ? 1 : 0);
    lua_pushboolean(L, b.rear != 0 ? 1 : 0);
    return 3;
}

/** A function added with addFunction: upvalue 1 is its index. */
int luaAdded(lua_State* L)
{
    const auto index = static_cast<std::size_t>(lua_tointeger(L, lua_upvalueindex(1)));
    const int n = lua_gettop(L);
    const char* full = scriptOf(L).owner->functions.at(index).full.c_str();
    for (int i = 1; i <= n; ++i)
    {
        finiteArg(L, i, full);  // (before any C++ object exists: a bad argument jumps)
    }
    bool failed = false;
    {
        std::vector<double> args, results;
        for (int i = 1; i <= n; ++i)
        {
            args.push_back(lua_tonumber(L, i));
        }
        try
        {
            results = scriptOf(L).owner->functions.at(index).fn(args);
        }
        catch (const std::exception& e)
        {
            lua_pushstring(L, e.what());  // the message waits on the stack
            failed = true;
        }
        // (Lua's stack holds LUA_MINSTACK values unless asked for more)
        constexpr std::size_t kMaxResults = 100000;
        if (!failed &&
            (results.size() > kMaxResults || !lua_checkstack(L, static_cast<int>(results.size()))))
        {
            lua_pushfstring(L, "%s: too many results (%d)", full, static_cast<int>(results.size()));
            failed = true;
        }
        if (!failed)
        {
            for (const double r : results)
            {
                lua_pushnumber(L, r);
            }
            return static_cast<int>(results.size());
        }
    }
    // (the C++ objects are gone: now the error may jump)
    luaL_where(L, 1);
    lua_insert(L, -2);
    lua_concat(L, 2);
    return lua_error(L);
}

int finishWrapped(lua_State* L, int, lua_KContext)
{
    return lua_gettop(L);
}

/** Calls upvalue 1 (the library's function this one wraps) with the arguments; a yield
 *  inside passes through. */
int callWrapped(lua_State* L)
{
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_callk(L, lua_gettop(L) - 1, LUA_MULTRET, 0, finishWrapped);
    return finishWrapped(L, LUA_OK, 0);
}

/** Once stopped, L's next instruction stops it (after a coroutine or finalizer L resumed was
 *  stopped). */
void stopNext(lua_State* L)
{
    if (scriptOf(L).stopped)
    {
        lua_sethook(L, countHook, LUA_MASKCOUNT, 1);
    }
}

int finishResume(lua_State* L, int, lua_KContext)
{
    stopNext(L);
    return lua_gettop(L);
}

/** coroutine.resume, its caller stopped at once when the coroutine was. */
int luaResume(lua_State* L)
{
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_callk(L, lua_gettop(L) - 1, LUA_MULTRET, 0, finishResume);
    return finishResume(L, LUA_OK, 0);
}

/** coroutine.create, charged a count hook's worth: the instructions a coroutine runs after the
 *  hook last saw it are never counted (a loop of short ones). */
int luaNewCoroutine(lua_State* L)
{
    charge(L, static_cast<lua_Unsigned>(scriptOf(L).hookEvery));
    return callWrapped(L);
}

/** The function coroutine.wrap returns (upvalue 1: the coroutine): resumes it, passing its
 *  results or its error on, as the library's does; a coroutine that died of an error has its
 *  pending to-be-closed variables closed, unless the activity is stopped (they would run with
 *  hooks off). */
int luaWrapped(lua_State* L)
{
    lua_State* co = lua_tothread(L, lua_upvalueindex(1));
    const int n = lua_gettop(L);
    if (!lua_checkstack(co, n + 1))
    {
        return luaL_error(L, "too many arguments to resume");
    }
    lua_xmove(L, co, n);
    int results = 0;
    int status = lua_resume(co, L, n, &results);
    stopNext(L);
    if (status == LUA_OK || status == LUA_YIELD)
    {
        if (!lua_checkstack(L, results + 1))
        {
            lua_pop(co, results);
            return luaL_error(L, "too many results to resume");
        }
        lua_xmove(co, L, results);
        return results;
    }
    if (scriptOf(L).stopped)
    {
        return raiseStop(L);
    }
    if (lua_status(co) != LUA_OK && lua_status(co) != LUA_YIELD)  // (not a running one)
    {
        status = lua_resetthread(co);  // its __close variables; their error replaces the first
    }
    lua_xmove(co, L, 1);
    if (status != LUA_ERRMEM && lua_type(L, -1) == LUA_TSTRING)
    {
        luaL_where(L, 1);
        lua_insert(L, -2);
        lua_concat(L, 2);
    }
    return lua_error(L);
}

/** coroutine.wrap, charged as coroutine.create. */
int luaWrap(lua_State* L)
{
    luaL_checktype(L, 1, LUA_TFUNCTION);
    charge(L, static_cast<lua_Unsigned>(scriptOf(L).hookEvery));
    lua_State* co = lua_newthread(L);
    lua_pushvalue(L, 1);
    lua_xmove(L, co, 1);
    lua_pushcclosure(L, luaWrapped, 1);
    return 1;
}

/** coroutine.close: once stopped, a coroutine is not closed (its __close would run with hooks
 *  off); the stop goes on instead. */
int luaCoroutineClose(lua_State* L)
{
    if (scriptOf(L).stopped)
    {
        return raiseStop(L);
    }
    return callWrapped(L);
}

/** xpcall's message handler (upvalue 1: the script's): not run once the activity is stopped,
 *  when Lua would run it with hooks off. */
int messageHandler(lua_State* L)
{
    if (scriptOf(L).stopped)
    {
        return 1;  // the error as it is
    }
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, 1);
    return 1;
}

int luaXpcall(lua_State* L)
{
    luaL_checktype(L, 2, LUA_TFUNCTION);
    lua_pushvalue(L, 2);
    lua_pushcclosure(L, messageHandler, 1);
    lua_replace(L, 2);
    return callWrapped(L);
}

/** string.rep without its one loop that holds no memory: the empty string repeated. */
int luaStringRep(lua_State* L)
{
    std::size_t l = 0, lsep = 0;
    luaL_checklstring(L, 1, &l);
    const lua_Integer n = luaL_checkinteger(L, 2);
    luaL_optlstring(L, 3, "", &lsep);
    if (l + lsep == 0 && n > 0)
    {
        lua_settop(L, 0);
        lua_pushliteral(L, "");
        return 1;
    }
    return callWrapped(L);
}

/** table.move with the elements it moves charged (a range of 2^62 moves nils for ever). */
int luaTableMove(lua_State* L)
{
    const lua_Integer f = luaL_checkinteger(L, 2), e = luaL_checkinteger(L, 3);
    if (e >= f)
    {
        const lua_Unsigned span = static_cast<lua_Unsigned>(e) - static_cast<lua_Unsigned>(f);
        charge(L, span == ~lua_Unsigned{0} ? span : span + 1);
    }
    return callWrapped(L);
}

/** table.sort, charged n log2 n for the comparisons it makes in C. */
int luaTableSort(lua_State* L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    const double n = static_cast<double>(std::max<lua_Integer>(luaL_len(L, 1), 1));
    charge(L, static_cast<lua_Unsigned>(std::min(n * std::ceil(std::log2(n) + 1), 1e18)));
    return callWrapped(L);
}

/** Argument 1 of table.insert and table.remove: a table, or anything with a metatable. */
void checkList(lua_State* L)
{
    if (lua_type(L, 1) != LUA_TTABLE)
    {
        if (lua_getmetatable(L, 1) == 0)
        {
            luaL_typeerror(L, 1, "table");
        }
        lua_pop(L, 1);
    }
}

lua_Integer plusOne(lua_Integer v)
{
    return static_cast<lua_Integer>(static_cast<lua_Unsigned>(v) + 1u);  // (wraps, as Lua's does)
}

/** table.insert(list, [pos,] value) as the manual has it, with the elements it shifts
 *  charged: #list can be huge for a table of few elements (a __len, or a border found by
 *  bisection), and the library's loop would shift nils for ever. */
int luaTableInsert(lua_State* L)
{
    checkList(L);
    const lua_Integer end = plusOne(luaL_len(L, 1));  // the first empty place
    lua_Integer pos = end;
    if (lua_gettop(L) == 3)
    {
        pos = luaL_checkinteger(L, 2);
        luaL_argcheck(L, static_cast<lua_Unsigned>(pos) - 1u < static_cast<lua_Unsigned>(end), 2,
                      "position out of bounds");
        charge(L, static_cast<lua_Unsigned>(end) - static_cast<lua_Unsigned>(pos));
        for (lua_Integer i = end; i > pos; --i)
        {
            lua_geti(L, 1, i - 1);
            lua_seti(L, 1, i);
        }
    }
    else if (lua_gettop(L) != 2)
    {
        return luaL_error(L, "wrong number of arguments to 'insert'");
    }
    lua_seti(L, 1, pos);
    return 0;
}

/** table.remove(list [, pos]) as the manual has it, the elements it shifts charged. */
int luaTableRemove(lua_State* L)
{
    checkList(L);
    const lua_Integer size = luaL_len(L, 1);
    lua_Integer pos = luaL_optinteger(L, 2, size);
    if (pos != size)
    {
        luaL_argcheck(L, static_cast<lua_Unsigned>(pos) - 1u <= static_cast<lua_Unsigned>(size), 2,
                      "position out of bounds");
    }
    lua_geti(L, 1, pos);  // the result
    if (pos < size)
    {
        charge(L, static_cast<lua_Unsigned>(size) - static_cast<lua_Unsigned>(pos));
    }
    for (; pos < size; ++pos)
    {
        lua_geti(L, 1, pos + 1);
        lua_seti(L, 1, pos);
    }
    lua_pushnil(L);
    lua_seti(L, 1, pos);
    return 1;
}

// Finalizers. Lua runs a __gc metamethod with hooks off, so a looping one would hang the step
// or lua_close. Instead of the table, setmetatable makes a sentinel userdata, collected with
// it (an ephemeron entry), whose C finalizer runs the table's current __gc in a new coroutine,
// where the count hook works. Same semantics: a __gc present at setmetatable makes the object
// finalizable, the __gc it has when collected is the one run, once.

/** setmetatable(t, mt) as the manual has it, a __gc field making a sentinel for t. */
int luaSetMetatable(lua_State* L)
{
    const int type = lua_type(L, 2);
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_argexpected(L, type == LUA_TNIL || type == LUA_TTABLE, 2, "nil or table");
    if (luaL_getmetafield(L, 1, "__metatable") != LUA_TNIL)
    {
        return luaL_error(L, "cannot change a protected metatable");
    }
    lua_settop(L, 2);
    lua_pushliteral(L, "__gc");  // 3
    bool finalizer = false;
    if (type == LUA_TTABLE)
    {
        lua_pushvalue(L, 3);
        finalizer = lua_rawget(L, 2) != LUA_TNIL;  // 4
    }
    if (!finalizer)
    {
        lua_settop(L, 2);
        lua_setmetatable(L, 1);
        return 1;
    }
    lua_getfield(L, LUA_REGISTRYINDEX, kFinalizers);  // 5
    lua_pushvalue(L, 1);
    if (lua_rawget(L, 5) == LUA_TNIL)
    {
        lua_pop(L, 1);
        lua_newuserdatauv(L, 0, 1);
        lua_pushvalue(L, 1);
        lua_setiuservalue(L, -2, 1);
        luaL_setmetatable(L, kSentinel);
        lua_pushvalue(L, 1);
        lua_insert(L, -2);
        lua_rawset(L, 5);
    }
    // set without __gc, so that Lua does not mark t itself (nothing here allocates: the key is
    // there, and no collection step runs in between)
    lua_pushvalue(L, 3);
    lua_pushnil(L);
    lua_rawset(L, 2);
    lua_pushvalue(L, 2);
    lua_setmetatable(L, 1);
    lua_pushvalue(L, 3);
    lua_pushvalue(L, 4);
    lua_rawset(L, 2);
    lua_settop(L, 1);
    return 1;
}

/** A sentinel's finalizer: runs its object's __gc in a coroutine of its own, under the hook. */
int sentinelGc(lua_State* L)
{
    Script& s = scriptOf(L);
    lua_getiuservalue(L, 1, 1);                       // 2: the object
    lua_getfield(L, LUA_REGISTRYINDEX, kFinalizers);  // 3
    lua_pushvalue(L, 2);
    lua_pushnil(L);
    lua_rawset(L, 3);  // (finalized once; setmetatable again makes a new sentinel)
    if (s.stopped || lua_getmetatable(L, 2) == 0)  // 4
    {
        return 0;
    }
    lua_pushliteral(L, "__gc");
    const int type = lua_rawget(L, 4);  // 5
    if (type != LUA_TFUNCTION && type != LUA_TTABLE)
    {
        return 0;
    }
    s.budget -= s.hookEvery;  // (as for any coroutine; the hook stops it when spent)
    lua_State* T = lua_newthread(L);
    lua_sethook(T, countHook, LUA_MASKCOUNT, s.budget < 0 ? 1 : s.hookEvery);
    lua_pushvalue(L, 5);
    lua_pushvalue(L, 2);
    lua_xmove(L, T, 2);
    int results = 0;
    const int status = lua_resume(T, L, 1, &results);
    stopNext(L);
    if (status != LUA_OK && status != LUA_YIELD && !s.stopped && lua_type(T, -1) == LUA_TSTRING)
    {
        s.owner->say(s.name + ": error in __gc: " + lua_tostring(T, -1));
    }
    return 0;
}

void openLibraries(lua_State* L, const ActivityParams& p)
{
    const std::pair<const char*, lua_CFunction> libs[] = {{"_G", luaopen_base},
                                                          {LUA_COLIBNAME, luaopen_coroutine},
                                                          {LUA_TABLIBNAME, luaopen_table},
                                                          {LUA_STRLIBNAME, luaopen_string},
                                                          {LUA_MATHLIBNAME, luaopen_math},
                                                          {LUA_UTF8LIBNAME, luaopen_utf8}};
    for (const auto& [name, open] : libs)
    {
        luaL_requiref(L, name, open, 1);
        lua_pop(L, 1);
    }
    if (p.allow_io)
    {
        luaL_requiref(L, LUA_IOLIBNAME, luaopen_io, 1);
        lua_pop(L, 1);
        // files' metatable out of reach: a __gc of the script's on it would run with hooks off
        luaL_getmetatable(L, LUA_FILEHANDLE);
        lua_pushliteral(L, "file");
        lua_setfield(L, -2, "__metatable");
        lua_pop(L, 1);
    }
    if (p.allow_os)
    {
        luaL_requiref(L, LUA_OSLIBNAME, luaopen_os, 1);
        lua_pop(L, 1);
    }
    // no loading of other code (nor of bytecode, which could break out of the sandbox)
    for (const char* f : {"dofile", "loadfile", "load", "require"})
    {
        lua_pushnil(L);
        lua_setglobal(L, f);
    }
    // the library functions that could escape the limits, wrapped
    const struct
    {
        const char* table;
        const char* name;
        lua_CFunction fn;
    } wrapped[] = {{LUA_COLIBNAME, "create", luaNewCoroutine},
                   {LUA_COLIBNAME, "close", luaCoroutineClose},
                   {LUA_COLIBNAME, "resume", luaResume},
                   {LUA_STRLIBNAME, "rep", luaStringRep},
                   {LUA_TABLIBNAME, "move", luaTableMove},
                   {LUA_TABLIBNAME, "sort", luaTableSort},
                   {LUA_GNAME, "xpcall", luaXpcall}};
    for (const auto& w : wrapped)
    {
        lua_getglobal(L, w.table);
        lua_getfield(L, -1, w.name);
        lua_pushcclosure(L, w.fn, 1);
        lua_setfield(L, -2, w.name);
        lua_pop(L, 1);
    }
    openPatterns(L, kPatternBudget);
    lua_getglobal(L, LUA_COLIBNAME);
    lua_pushcfunction(L, luaWrap);
    lua_setfield(L, -2, "wrap");
    lua_pop(L, 1);
    lua_getglobal(L, LUA_TABLIBNAME);
    lua_pushcfunction(L, luaTableInsert);
    lua_setfield(L, -2, "insert");
    lua_pushcfunction(L, luaTableRemove);
    lua_setfield(L, -2, "remove");
    lua_pop(L, 1);
    lua_register(L, "setmetatable", luaSetMetatable);
    lua_newtable(L);  // object -> sentinel, the objects weak
    lua_newtable(L);
    lua_pushliteral(L, "k");
    lua_setfield(L, -2, "__mode");
    lua_setmetatable(L, -2);
    lua_setfield(L, LUA_REGISTRYINDEX, kFinalizers);
    luaL_newmetatable(L, kSentinel);
    lua_pushcfunction(L, sentinelGc);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
}

/** Everything a script sees, in protected mode (argument 1: the Activities::Impl); ends with
 *  the script's coroutine made and kept in the registry. */
int setUp(lua_State* L)
{
    const auto& m = *static_cast<const Activities::Impl*>(lua_touserdata(L, 1));
    Script& s = scriptOf(L);
    openLibraries(L, m.params);
    lua_register(L, "wait", luaWait);
    lua_register(L, "print", luaPrint);
    const luaL_Reg robotFns[] = {{"velocity", luaVelocity}, {"turn", luaTurn},
                                 {"heading", luaHeading},   {"delta_heading", luaDeltaHeading},
                                 {"move", luaMove},         {"stop", luaStop},
                                 {"pose", luaPose},         {"time", luaTime},
                                 {"sonar", luaSonar},       {"bumped", luaBumped},
                                 {"estimate", luaEstimate}, {nullptr, nullptr}};
    luaL_newlib(L, robotFns);
    lua_setglobal(L, "robot");
    for (std::size_t k = 0; k < m.functions.size(); ++k)
    {
        const auto& f = m.functions[k];
        if (lua_getglobal(L, f.table.c_str()) != LUA_TTABLE)
        {
            lua_pop(L, 1);
            lua_newtable(L);
            lua_pushvalue(L, -1);
            lua_setglobal(L, f.table.c_str());
        }
        lua_pushinteger(L, static_cast<lua_Integer>(k));
        lua_pushcclosure(L, luaAdded, 1);
        lua_setfield(L, -2, f.name.c_str());
        lua_pop(L, 1);
    }
    s.co = lua_newthread(L);  // (inherits the hook)
    luaL_ref(L, LUA_REGISTRYINDEX);
    return 0;
}

/** Closes the state: its finalizers run with one more step's budget (none once stopped). */
void closeState(Script& s)
{
    if (!s.L)
    {
        return;
    }
    const bool wasStopped = s.stopped;
    s.budget = s.owner->params.instruction_limit;
    s.co = nullptr;  // (the allocator arms no hook on a thread being closed)
    lua_close(s.L);
    s.L = nullptr;
    if (s.stopped && !wasStopped)
    {
        s.error = s.stopReason;
        s.state = ActivityState::Failed;
        s.owner->say(s.name + ": stopped while closing: " + s.error);
    }
}

/** The error a failed resume left on co, as file:line: message. */
std::string errorOf(Script& s, int status)
{
    if (s.stopped)
    {
        placeStop(s, s.co);
        return s.stopReason;
    }
    if (lua_type(s.co, -1) == LUA_TSTRING)
    {
        return lua_tostring(s.co, -1);  // Lua's and ours carry their position
    }
    if (status == LUA_ERRMEM)
    {
        return where(s.co) + "not enough memory";
    }
    return where(s.co) + "an error whose value is a " + luaL_typename(s.co, -1) + ", not a message";
}
}  // namespace

Activities::Activities(robot::Robot& robot, std::function<void(const std::string&)> log,
                       const ActivityParams& params)
    : m(std::make_unique<Impl>(Impl{robot, std::move(log), params, 0, false, {}, {}}))
{
    params.validate();
}

Activities::~Activities()
{
    m->quiet = true;
    for (auto& s : m->scripts)
    {
        closeState(*s);
    }
}

void Activities::addFunction(const std::string& table, const std::string& name, ScriptFunction fn)
{
    m->functions.push_back({table, name, table + "." + name, std::move(fn)});
}

std::string Activities::load(const std::string& path)
{
    if (!std::filesystem::is_regular_file(path))
    {
        throw core::InputError(path, 0, "file not found");
    }
    auto s = std::make_unique<Script>();
    s->owner = m.get();
    s->path = path;
    s->hookEvery = std::clamp(m->params.instruction_limit / 1000, 1, 1000);
    s->maxBytes = static_cast<std::size_t>(m->params.memory_limit_mb * 1024 * 1024);
    s->budget = m->params.instruction_limit;
    s->L = lua_newstate(allocate, s.get());
    if (!s->L)
    {
        throw core::InputError(path, 0, memoryMessage(*s) + " before it started");
    }
    *static_cast<Script**>(lua_getextraspace(s->L)) = s.get();
    lua_sethook(s->L, countHook, LUA_MASKCOUNT, s->hookEvery);  // every thread inherits it
    lua_pushcfunction(s->L, setUp);
    lua_pushlightuserdata(s->L, m.get());
    if (lua_pcall(s->L, 1, 0, 0) != LUA_OK)
    {
        throw core::InputError(path, 0, memoryMessage(*s) + " before it started");
    }
    // the script, as text only
    const int status = luaL_loadfilex(s->L, path.c_str(), "t");
    if (status == LUA_ERRMEM)
    {
        throw core::InputError(path, 0, memoryMessage(*s) + " while loading it");
    }
    if (status != LUA_OK)
    {
        const std::string message = lua_tostring(s->L, -1);  // "path:line: text"
        int line = 0;
        std::string text = message;
        const auto at = message.find(path + ":");
        if (at == 0)
        {
            const std::string rest = message.substr(path.size() + 1);
            const auto colon = rest.find(':');
            if (const auto n = core::parseInt(rest.substr(0, colon));
                n && colon != std::string::npos)
            {
                line = static_cast<int>(*n);
                text = rest.substr(colon + 1);
                if (!text.empty() && text[0] == ' ')
                {
                    text.erase(0, 1);
                }
            }
        }
        throw core::InputError(path, line, text);
    }
    lua_xmove(s->L, s->co, 1);  // the chunk onto the coroutine
    // a unique name: the file's stem
    std::string name = std::filesystem::path(path).stem().string();
    const auto taken = [&](const std::string& n)
    {
        for (const auto& o : m->scripts)
        {
            if (o->name == n)
            {
                return true;
            }
        }
        return false;
    };
    for (int k = 2; taken(name); ++k)
    {
        name = std::filesystem::path(path).stem().string() + "#" + std::to_string(k);
    }
    s->name = name;
    m->scripts.push_back(std::move(s));
    return name;
}

void Activities::step(double now)
{
    m->now = now;
    for (auto& s : m->scripts)
    {
        if (!s->L || s->paused || s->state == ActivityState::Finished ||
            s->state == ActivityState::Failed)
        {
            continue;
        }
        if (s->state == ActivityState::Waiting)
        {
            if (now + 1e-12 < s->wakeAt)
            {
                continue;
            }
            s->state = ActivityState::Running;
        }
        s->budget = m->params.instruction_limit;
        lua_sethook(s->co, countHook, LUA_MASKCOUNT,
                    s->hookEvery);  // (the allocator may have armed it)
        int results = 0;
        const int status = lua_resume(s->co, s->L, 0, &results);
        settleMemory(*s);
        if (status == LUA_YIELD && !s->stopped)
        {
            lua_pop(s->co, results);
            if (s->state != ActivityState::Waiting)
            {
                s->state = ActivityState::Running;  // a bare coroutine.yield(): next cycle
            }
        }
        else if (status == LUA_OK && !s->stopped)
        {
            s->state = ActivityState::Finished;
            m->say(s->name + ": finished");
        }
        else
        {
            s->error = errorOf(*s, status);
            s->state = ActivityState::Failed;
            m->say(s->name + ": stopped: " + s->error);
            closeState(*s);
        }
    }
}

bool Activities::pause(const std::string& name)
{
    for (auto& s : m->scripts)
    {
        if (s->name == name)
        {
            s->paused = true;
            return true;
        }
    }
    return false;
}

bool Activities::resume(const std::string& name)
{
    for (auto& s : m->scripts)
    {
        if (s->name == name)
        {
            s->paused = false;
            return true;
        }
    }
    return false;
}

bool Activities::remove(const std::string& name)
{
    for (auto it = m->scripts.begin(); it != m->scripts.end(); ++it)
    {
        if ((*it)->name == name)
        {
            closeState(**it);
            m->scripts.erase(it);
            return true;
        }
    }
    return false;
}

void Activities::closeAll()
{
    for (auto& s : m->scripts)
    {
        if (s->state == ActivityState::Running || s->state == ActivityState::Waiting)
        {
            s->state = ActivityState::Finished;
        }
        closeState(*s);
    }
}

std::vector<Activities::Info> Activities::list() const
{
    std::vector<Info> out;
    for (const auto& s : m->scripts)
    {
        out.push_back(
            {s->name, s->path, s->paused ? ActivityState::Paused : s->state, s->error, s->bytes});
    }
    return out;
}

}  // namespace marco::activity
