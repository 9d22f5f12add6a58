// SPDX-License-Identifier: BSD-3-Clause
// The activities' own pattern functions (openPatterns) against the real string library: a
// state with Lua's library and one with ours run the same calls, and every result and error
// message must be the same — thousands of seeded random (subject, pattern) pairs, and cases by
// hand for each feature of the manual's 6.4.1.
#include <gtest/gtest.h>
#include <marco/activity/Patterns.h>

#include <cstdint>
#include <limits>
#include <lua.hpp>
#include <random>
#include <string>
#include <vector>

using marco::activity::PatternBudget;

namespace
{
/** Serializes results the same in both states: strings quoted, numbers with their subtype. */
const char* const kHarness = R"(
local function ser(...)
  local t = {}
  for i = 1, select('#', ...) do
    local v = select(i, ...)
    local kind = math.type(v) or type(v)
    t[i] = kind == 'string' and string.format('%q', v) or kind .. ':' .. tostring(v)
  end
  return table.concat(t, ' ')
end
function run(f, ...) return ser(pcall(f, ...)) end
function find(s, p, init, plain) return run(string.find, s, p, init, plain) end
function match(s, p, init) return run(string.match, s, p, init) end
function collect(s, p, init)
  local ok, it = pcall(string.gmatch, s, p, init)
  if not ok then return 'error ' .. it end
  local out = {}
  for k = 1, 64 do
    local r = table.pack(pcall(it))
    out[#out + 1] = ser(table.unpack(r, 1, r.n))
    if not r[1] or r[2] == nil then break end
  end
  return table.concat(out, '; ')
end
local replacements = {
  func = function(...)
    local a = ...
    if a == 'a' then return false end
    if a == 'b' then return nil end
    if a == 'x' then return 42 end
    return '<' .. table.concat({...}, ',') .. '>'
  end,
  badfunc = function() return {} end,
  table = {a = 'A', b = false, ab = 1.5, ['1'] = 'one', [1] = 'first', x = {}},
  number = 7,
  boolean = true,
}
function gsub(s, p, kind, n, template)
  local r = replacements[kind]
  if kind == 'string' then r = template end
  return run(string.gsub, s, p, r, n)
end
)";

std::int64_t unlimited(lua_State*)
{
    return std::numeric_limits<std::int64_t>::max() / 2;
}
void noCharge(lua_State*, std::uint64_t) {}
const PatternBudget kUnlimited{unlimited, noCharge};

/** A state with the standard libraries, ours instead of the pattern functions if asked. */
struct State
{
    explicit State(bool ours) : L(luaL_newstate())
    {
        luaL_openlibs(L);
        if (ours)
        {
            marco::activity::openPatterns(L, kUnlimited);
        }
        if (luaL_dostring(L, kHarness) != LUA_OK)
        {
            ADD_FAILURE() << lua_tostring(L, -1);
        }
    }
    ~State() { lua_close(L); }
    State(const State&) = delete;
    State& operator=(const State&) = delete;

    /** An argument: a string, an integer, or nil (std::nullopt-like: kNil). */
    struct Arg
    {
        enum Kind
        {
            Nil,
            Int,
            Bool,
            Str
        } kind{Nil};
        lua_Integer i{0};
        std::string s;
    };

    /** global function(args...) -> its string result. */
    std::string call(const char* function, const std::vector<Arg>& args)
    {
        lua_getglobal(L, function);
        for (const auto& a : args)
        {
            switch (a.kind)
            {
                case Arg::Nil:
                    lua_pushnil(L);
                    break;
                case Arg::Int:
                    lua_pushinteger(L, a.i);
                    break;
                case Arg::Bool:
                    lua_pushboolean(L, a.i != 0);
                    break;
                case Arg::Str:
                    lua_pushlstring(L, a.s.data(), a.s.size());
                    break;
            }
        }
        if (lua_pcall(L, static_cast<int>(args.size()), 1, 0) != LUA_OK)
        {
            return std::string("harness error: ") + lua_tostring(L, -1);
        }
        std::size_t n = 0;
        const char* r = lua_tolstring(L, -1, &n);
        std::string out(r ? r : "(not a string)", r ? n : 14);
        lua_pop(L, 1);
        return out;
    }

    /** Runs a chunk that returns one value; that value as the harness serializes it. */
    std::string eval(const std::string& chunk)
    {
        const std::string code = "return run(function() " + chunk + " end)";
        if (luaL_dostring(L, code.c_str()) != LUA_OK)
        {
            return std::string("chunk error: ") + lua_tostring(L, -1);
        }
        std::string out = lua_tostring(L, -1);
        lua_pop(L, 1);
        // an error's position (the chunk's line 1) left out
        const auto at = out.find("\"[string ");
        const auto end = out.find("]:1: ", at);
        if (at != std::string::npos && end != std::string::npos)
        {
            out.erase(at + 1, end + 5 - at - 1);
        }
        return out;
    }

    lua_State* L;
};

using Arg = State::Arg;
Arg str(const std::string& s)
{
    return {Arg::Str, 0, s};
}
Arg num(lua_Integer i)
{
    return {Arg::Int, i, {}};
}
Arg nil()
{
    return {};
}
Arg boolean(bool b)
{
    return {Arg::Bool, b ? 1 : 0, {}};
}

std::string printable(const std::string& s)
{
    std::string out;
    for (const char c : s)
    {
        out += c == '\0' ? std::string("\\0") : std::string(1, c);
    }
    return out;
}

/** Random patterns from the manual's features, some malformed on purpose. */
struct Generator
{
    std::mt19937 rng;
    explicit Generator(unsigned seed) : rng(seed) {}

    std::size_t pick(std::size_t n)
    {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    }
    template <std::size_t N>
    std::string one(const char* const (&options)[N])
    {
        return options[pick(N)];
    }

    std::string subject()
    {
        static const char kAlphabet[] = "aaabbx()1A .%-]_";
        std::string s;
        const std::size_t n = pick(13);
        for (std::size_t k = 0; k < n; ++k)
        {
            s += pick(40) == 0 ? '\0' : kAlphabet[pick(sizeof kAlphabet - 1)];
        }
        return s;
    }

    std::string pattern()
    {
        static const char* const kItems[] = {
            "a",     "b",     "x",     ".",     "%a",  "%d",    "%l",   "%s",   "%u",
            "%w",    "%x",    "%p",    "%c",    "%g",  "%A",    "%D",   "%S",   "%W",
            "%L",    "%U",    "%P",    "%%",    "%.",  "%]",    "%-",   "%(",   "[ab]",
            "[^a]",  "[a-c]", "[%d_]", "[%a-]", "[]]", "[^]a]", "[a-]", "[-a]", "[%]x]",
            "[^%s]", "%Q",    "%z",    "-",     "1",   " ",     "]"};
        static const char* const kQuantifiers[] = {"", "", "", "*", "+", "-", "?"};
        static const char* const kSpecials[] = {
            "(",      ")",      "()",    "%1",     "%2", "%0", "%bab", "%b()", "%b)(",   "%baa",
            "%f[%w]", "%f[^a]", "%f[a]", "%f[%z]", "$",  "^",  "(a)",  "(.-)", "((a)b)", "(%w+)"};
        static const char* const kBadEnds[] = {"%",  "[a",  "[",  "[^",  "[%",
                                               "%b", "%ba", "%f", "%fa", "%f[a"};
        std::string p = pick(5) == 0 ? "^" : "";
        const std::size_t n = pick(7);
        for (std::size_t k = 0; k < n; ++k)
        {
            if (pick(3) == 0)
            {
                p += one(kSpecials);
            }
            else
            {
                p += one(kItems) + one(kQuantifiers);
            }
        }
        if (pick(6) == 0)
        {
            p += "$";
        }
        if (pick(12) == 0)
        {
            p += one(kBadEnds);
        }
        if (pick(30) == 0)
        {
            p.insert(pick(p.size() + 1), 1, '\0');
        }
        return p;
    }

    std::string replacement()
    {
        static const char* const kPieces[] = {"%0", "%1", "%2", "%3", "%9",
                                              "%%", "y",  "-",  "%x", "%"};
        std::string r;
        const std::size_t n = pick(4);
        for (std::size_t k = 0; k < n; ++k)
        {
            r += one(kPieces);
        }
        return r;
    }

    Arg init(std::size_t length)
    {
        const auto n = static_cast<lua_Integer>(length);
        constexpr lua_Integer kMin = std::numeric_limits<lua_Integer>::min();
        constexpr lua_Integer kMax = std::numeric_limits<lua_Integer>::max();
        const lua_Integer options[] = {1, 2, 0, -1, -3, n, n + 1, n + 2, -n, -n - 5, kMin, kMax};
        return pick(4) == 0 ? nil() : num(options[pick(std::size(options))]);
    }
};
}  // namespace

TEST(PatternMatch, RandomPatternsGiveWhatLuasLibraryGives)
{
    State real(false), ours(true);
    Generator g(20261215);
    int mismatches = 0, errors = 0, matched = 0;
    for (int k = 0; k < 4000 && mismatches < 20; ++k)
    {
        const std::string s = g.subject(), p = g.pattern();
        const Arg init = g.init(s.size());
        static const char* const kKinds[] = {"string", "func",    "table",
                                             "number", "badfunc", "boolean"};
        const lua_Integer limits[] = {1, 2, 0, -1};
        const Arg n = g.pick(3) == 0 ? num(limits[g.pick(4)]) : nil();
        const std::vector<std::pair<const char*, std::vector<Arg>>> calls = {
            {"find", {str(s), str(p), init, nil()}},
            {"find", {str(s), str(p), init, boolean(true)}},
            {"match", {str(s), str(p), init}},
            {"collect", {str(s), str(p), init}},
            {"gsub", {str(s), str(p), str(kKinds[g.pick(6)]), n, str(g.replacement())}},
        };
        for (std::size_t c = 0; c < calls.size(); ++c)
        {
            const std::string expected = real.call(calls[c].first, calls[c].second);
            const std::string got = ours.call(calls[c].first, calls[c].second);
            errors += expected.rfind("boolean:false", 0) == 0 ? 1 : 0;
            matched += expected.rfind("boolean:true \"", 0) == 0 ? 1 : 0;  // (a capture or gsub's)
            if (expected != got)
            {
                ++mismatches;
                ADD_FAILURE() << calls[c].first << " subject \"" << printable(s) << "\" pattern \""
                              << printable(p) << "\"\n  lua:  " << printable(expected)
                              << "\n  ours: " << printable(got);
            }
        }
    }
    // the generator reaches errors and matches both (not a comparison of nils)
    EXPECT_GT(errors, 1000);
    EXPECT_GT(matched, 2000);
}

TEST(PatternMatch, EachFeatureOfTheManualAsLuaHasIt)
{
    State real(false), ours(true);
    for (const char* f : {"find", "match", "gmatch", "gsub"})
    {
        for (State* st : {&real, &ours})
        {
            lua_getglobal(st->L, "string");
            lua_getfield(st->L, -1, f);
        }
        EXPECT_NE(lua_tocfunction(real.L, -1), lua_tocfunction(ours.L, -1)) << f << " is ours";
        lua_pop(real.L, 2);
        lua_pop(ours.L, 2);
    }
    const struct
    {
        const char* chunk;
        const char* expected;
    } cases[] = {
        // find: plain, init, captures
        {"return ('hello world'):find('o w')", "boolean:true integer:5 integer:7"},
        {"return ('a.b'):find('.', 2, true)", "boolean:true integer:2 integer:2"},
        {"return ('hello'):find('', 6)", "boolean:true integer:6 integer:5"},
        {"return ('hello'):find('', 7)", "boolean:true nil:nil"},
        {"return ('abcabc'):find('b', -2)", "boolean:true integer:5 integer:5"},
        {"return ('abcabc'):find('b', -100)", "boolean:true integer:2 integer:2"},
        {"return string.find(12345, 34)", "boolean:true integer:3 integer:4"},
        {"return ('THE (quick) fox'):find('%((%a+)%)')",
         "boolean:true integer:5 integer:11 \"quick\""},
        // classes, complements, sets
        {"return ('ab12 cd'):match('%D+')", "boolean:true \"ab\""},
        {"return ('x-9]'):match('[%d%]%-]+')", "boolean:true \"-9]\""},
        {"return ('Ab_9!'):match('^[%u][a-c]_[^%a]%p$')", "boolean:true \"Ab_9!\""},
        {"return ('tab\\there'):match('%s(%l+)')", "boolean:true \"here\""},
        {"return ('0x1F;'):match('0x(%x+)')", "boolean:true \"1F\""},
        {"return ('a\\1b'):find('%c')", "boolean:true integer:2 integer:2"},
        {"return ('  x '):match('%g')", "boolean:true \"x\""},
        {"return ('a]b'):match('[]]')", "boolean:true \"]\""},
        // quantifiers and anchors
        {"return ('hello'):find('l+')", "boolean:true integer:3 integer:4"},
        {"return ('aaab'):match('a-b')", "boolean:true \"aaab\""},
        {"return ('aaab'):match('^a-')", "boolean:true \"\""},
        {"return ('<a><b>'):match('<(.-)>')", "boolean:true \"a\""},
        {"return ('<a><b>'):match('<(.*)>')", "boolean:true \"a><b\""},
        {"return ('color colour'):gsub('colou?r', 'c')", "boolean:true \"c c\" integer:2"},
        {"return ('a$b'):match('a$b')", "boolean:true \"a$b\""},
        {"return ('ab'):match('^b')", "boolean:true nil:nil"},
        {"return ('key = 42'):match('^(%w+)%s*=%s*(%d+)$')", "boolean:true \"key\" \"42\""},
        // captures, position captures, back-references, %b, %f
        {"return ('  x'):match('()x()')", "boolean:true integer:3 integer:4"},
        {"return ('x = \"a\" .. \"b\"'):match('([\"\\'])(.-)%1')", "boolean:true \"\\\"\" \"a\""},
        {"return ('aa'):find('()a%1')", "boolean:true nil:nil"},
        {"return ('f(a(b)c)d'):match('%b()')", "boolean:true \"(a(b)c)\""},
        {"return ('THE (quick) fox'):gsub('%f[%a]%a+', string.lower)",
         "boolean:true \"the (quick) fox\" integer:3"},
        {"return ('word'):find('%f[%W]')", "boolean:true integer:5 integer:4"},
        // gmatch, its init, '^' no anchor there
        {"local t = {} for k, v in ('a=1, b=2'):gmatch('(%w+)=(%w+)') do t[#t + 1] = k .. v end "
         "return table.concat(t, ' ')",
         "boolean:true \"a1 b2\""},
        {"local t = {} for w in ('one two three'):gmatch('%a+', 5) do t[#t + 1] = w end "
         "return table.concat(t, ',')",
         "boolean:true \"two,three\""},
        {"local n = 0 for w in ('a^b'):gmatch('^b') do n = n + 1 end return n",
         "boolean:true integer:1"},
        {"local t = {} for a in ('abc'):gmatch('') do t[#t + 1] = a end return #t",
         "boolean:true integer:4"},
        // gsub: string, table, function, number; %0-%9 and %%; the limit
        {"return ('hello world'):gsub('(%w+) (%w+)', '%2 %1 %%')",
         "boolean:true \"world hello %\" integer:1"},
        {"return ('abc'):gsub('%w', '%0%0', 2)", "boolean:true \"aabbc\" integer:2"},
        {"return ('abc'):gsub('', '-')", "boolean:true \"-a-b-c-\" integer:4"},
        {"return ('aaa'):gsub('^a', 'x')", "boolean:true \"xaa\" integer:1"},
        {"return ('abc'):gsub('()b', '%1')", "boolean:true \"a2c\" integer:1"},
        {"return ('abc'):gsub('b', 'x', 0)", "boolean:true \"abc\" integer:0"},
        {"return ('abc'):gsub('b', 5)", "boolean:true \"a5c\" integer:1"},
        {"return ('hello world'):gsub('o', {o = '0'})", "boolean:true \"hell0 w0rld\" integer:2"},
        {"return ('abc'):gsub('%w', function(c) if c == 'b' then return false end "
         "return c:upper() end)",
         "boolean:true \"AbC\" integer:3"},
        // errors, as Lua words them
        {"return ('a'):find('%')", "boolean:false \"malformed pattern (ends with '%')\""},
        {"return ('a'):find('[a')", "boolean:false \"malformed pattern (missing ']')\""},
        {"return ('a'):find('%b')",
         "boolean:false \"malformed pattern (missing arguments to '%b')\""},
        {"return ('a'):find('%fa')", "boolean:false \"missing '[' after '%f' in pattern\""},
        {"return ('a'):match('a)')", "boolean:false \"invalid pattern capture\""},
        {"return ('a'):find('(a')", "boolean:false \"unfinished capture\""},
        {"return ('aa'):find('(a)%2')", "boolean:false \"invalid capture index %2\""},
        {"return ('b'):find('a%2')", "boolean:true nil:nil"},  // (checked only when reached)
        {"return ('a'):gsub('a', '%2')", "boolean:false \"invalid capture index %2\""},
        {"return ('a'):gsub('a', '%x')",
         "boolean:false \"invalid use of '%' in replacement string\""},
        {"return ('a'):gsub('a', {a = {}})",
         "boolean:false \"invalid replacement value (a table)\""},
        {"return string.gsub('a', 'a', true)",
         "boolean:false \"bad argument #3 to 'gsub' (string/function/table expected, got "
         "boolean)\""},
        {"return ('a'):find(string.rep('()', 33))", "boolean:false \"too many captures\""},
        {"return string.rep('a', 300):find(string.rep('a?', 300))",
         "boolean:false \"pattern too complex\""},
        {"return string.rep('a', 150):find(string.rep('a?', 150))",
         "boolean:true integer:1 integer:150"},
    };
    for (const auto& c : cases)
    {
        EXPECT_EQ(ours.eval(c.chunk), c.expected) << c.chunk;
        EXPECT_EQ(real.eval(c.chunk), c.expected) << "(Lua's own) " << c.chunk;
    }
}

namespace
{
std::uint64_t g_charged = 0;  //!< steps charged so far
std::int64_t g_left = 0;      //!< steps the counting budget still has
std::int64_t countedLeft(lua_State*)
{
    return g_left;
}
void countedCharge(lua_State* L, std::uint64_t steps)
{
    g_charged += steps;
    if (steps > static_cast<std::uint64_t>(g_left))
    {
        luaL_error(L, "out of steps");
    }
    g_left -= static_cast<std::int64_t>(steps);
}
const PatternBudget kCounted{countedLeft, countedCharge};
}  // namespace

TEST(PatternMatch, EveryStepIsChargedAndTheBudgetEndsAMatch)
{
    lua_State* L = luaL_newstate();
    luaL_openlibs(L);
    marco::activity::openPatterns(L, kCounted);
    const auto run = [&](const char* chunk)
    {
        const bool ok = luaL_dostring(L, chunk) == LUA_OK;
        std::string out = ok ? "ok" : lua_tostring(L, -1);
        lua_settop(L, 0);
        return out;
    };
    g_left = 1000000;
    g_charged = 0;
    EXPECT_EQ(run("assert(('key = 42'):match('^(%w+)%s*=%s*(%d+)$') == 'key')"), "ok");
    EXPECT_GT(g_charged, 10u) << "a match costs its steps";
    EXPECT_LT(g_charged, 200u) << "and not more";
    // (.-){4}b on n 'a's tries about n^4 / 24 ways: the budget ends it, in the middle
    g_left = 1000000;
    g_charged = 0;
    EXPECT_NE(run("string.find(string.rep('a', 3000), '.-.-.-.-b')").find("out of steps"),
              std::string::npos);
    EXPECT_EQ(g_charged, 1000001u) << "the step past the budget is the last";
    g_left = 1000000;
    g_charged = 0;
    EXPECT_EQ(run("assert(not string.rep('a', 100):find('.-.-b'))"), "ok");
    EXPECT_GT(g_charged, 100u * 100 / 2) << "backtracking is counted";
    g_left = 1000;
    EXPECT_NE(run("string.gsub(string.rep('x', 5000), 'x', 'y')").find("out of steps"),
              std::string::npos)
        << "gsub's searches share one budget";
    lua_close(L);
}
