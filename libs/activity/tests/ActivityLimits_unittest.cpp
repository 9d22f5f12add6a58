// SPDX-License-Identifier: BSD-3-Clause
// Hostile activities: each is stopped by its instruction or memory limit with a message naming
// file and line, whatever pcall, coroutine or finalizer it hides in; the activity next to it
// runs on. All counted in instructions and bytes, never in time.
#include <gtest/gtest.h>
#include <marco/activity/Activity.h>
#include <marco/core/Params.h>
#include <marco/robot/RecordingRobot.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

using namespace marco;
using marco::activity::Activities;
using marco::activity::ActivityParams;
using marco::activity::ActivityState;

namespace
{
constexpr int kLimit = 100000;  //!< instructions per step in these tests
constexpr double kMemoryMb = 8;
const std::string kInstructions = "instruction limit of 100000 per step exceeded";
const std::string kMemory = "memory limit of 8 MB exceeded";

ActivityParams limits()
{
    ActivityParams p;
    p.instruction_limit = kLimit;
    p.memory_limit_mb = kMemoryMb;
    return p;
}

/** Writes a script into the tests' folder; returns its path. */
std::string script(const std::string& name, const std::string& text)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "marco_activity_limits";
    std::filesystem::create_directories(dir);
    const auto path = dir / (name + ".lua");
    std::ofstream(path) << text;
    return path.string();
}

struct Rig
{
    explicit Rig(const ActivityParams& p = limits()) : activities(robot, sink(), p) {}
    std::function<void(const std::string&)> sink()
    {
        return [this](const std::string& line) { log.push_back(line); };
    }
    robot::RecordingRobot robot;
    std::vector<std::string> log;
    Activities activities;

    Activities::Info info(const std::string& name) const
    {
        for (const auto& i : activities.list())
        {
            if (i.name == name)
            {
                return i;
            }
        }
        ADD_FAILURE() << "no activity " << name;
        return {};
    }
    bool logged(const std::string& text) const
    {
        for (const auto& line : log)
        {
            if (line.find(text) != std::string::npos)
            {
                return true;
            }
        }
        return false;
    }
    /** Loads a hostile script next to a well-behaved one and steps both `steps` times:
     *  the hostile one must end Failed with "file:line: `message`", the other tick on. */
    void expectStopped(const std::string& name, const std::string& text, int line,
                       const std::string& message, int steps = 1)
    {
        log.clear();
        const std::string path = script(name, text);
        activities.load(path);
        // a ticker file of each test's own: ctest runs this binary's tests side by side
        const std::string ticker = activities.load(script(
            "ticker_" + std::to_string(
                            std::hash<std::string>{}(
                                ::testing::UnitTest::GetInstance()->current_test_info()->name()) %
                            100000),
            "local n = 0\nwhile true do n = n + 1 print('tick', n) wait(1) end\n"));
        for (int k = 0; k < steps; ++k)
        {
            activities.step(k);
        }
        const auto i = info(name);
        EXPECT_EQ(i.state, ActivityState::Failed) << name;
        // (line 0: any line)
        const std::string at = path + ":" + (line > 0 ? std::to_string(line) + ": " : "");
        EXPECT_EQ(i.error.rfind(at, 0), 0u) << name << ": " << i.error;
        EXPECT_NE(i.error.find(message), std::string::npos) << name << ": " << i.error;
        EXPECT_TRUE(logged(name + ": stopped: ")) << name;
        EXPECT_EQ(i.memory_bytes, 0u) << name << ": its state is closed, its memory given back";
        EXPECT_NE(info(ticker).state, ActivityState::Failed) << "next to " << name;
        activities.step(steps);
        EXPECT_TRUE(logged(ticker + ": tick\t" + std::to_string(steps + 1)))
            << "the well-behaved activity next to " << name << " runs on";
        activities.remove(ticker);
    }
};
}  // namespace

TEST(ActivityLimits, PcallCannotSwallowTheInstructionLimit)
{
    Rig r;
    r.expectStopped("pcall_loop", "while true do pcall(function() while true do end end) end\n", 1,
                    kInstructions);
    r.expectStopped("nested_pcall",
                    "local function deep(n)\n"
                    "  if n == 0 then while true do end end\n"
                    "  pcall(deep, n - 1)\n"
                    "end\n"
                    "while true do pcall(deep, 50) end\n",
                    2, kInstructions);
    r.expectStopped(
        "xpcall_handler",
        "while true do\n"
        "  xpcall(function() while true do end end, function(e) while true do end end)\n"
        "end\n",
        2, kInstructions);
    r.expectStopped("error_rethrown",
                    "while true do\n"
                    "  local ok, e = pcall(function() while true do end end)\n"
                    "  pcall(error, e)\n"
                    "end\n",
                    2, kInstructions);
    r.expectStopped(
        "close_handler",
        "while true do\n"
        "  pcall(function()\n"
        "    local x <close> = setmetatable({}, {__close = function() while true do end end})\n"
        "    while true do end\n"
        "  end)\n"
        "end\n",
        4, kInstructions);
}

TEST(ActivityLimits, EveryCoroutineOfAnActivityChargesTheSameBudget)
{
    Rig r;
    r.expectStopped("spawning",
                    "while true do\n"
                    "  coroutine.resume(coroutine.create(function() for i = 1, 20 do end end))\n"
                    "end\n",
                    2, kInstructions);
    r.expectStopped("wrapped",
                    "while true do\n"
                    "  coroutine.wrap(function() for i = 1, 20 do end end)()\n"
                    "end\n",
                    2, kInstructions);
    r.expectStopped("generator",
                    "local g = coroutine.wrap(function() while true do coroutine.yield() end end)\n"
                    "while true do g() end\n",
                    2, kInstructions);
    r.expectStopped("hidden_loop",
                    "local co = coroutine.wrap(function()\n"
                    "  while true do pcall(function() while true do end end) end\n"
                    "end)\n"
                    "while true do pcall(co) end\n",
                    2, kInstructions);
    // coroutines each too short for the count hook still pay: the work done stays within the
    // limit (4 instructions an iteration at least)
    double done = 0;
    r.activities.addFunction("probe", "done",
                             [&](const std::vector<double>& a)
                             {
                                 done = a.at(0);
                                 return std::vector<double>{};
                             });
    r.expectStopped("short_lived",
                    "local n = 0\n"
                    "while true do\n"
                    "  coroutine.wrap(function() for i = 1, 20 do n = n + 1 end end)()\n"
                    "  probe.done(n)\n"
                    "end\n",
                    0, kInstructions);
    EXPECT_GT(done, 0);
    EXPECT_LE(done * 4, kLimit) << "iterations run in one step";
}

TEST(ActivityLimits, FinalizersRunUnderTheLimitDuringAStepAndAtClose)
{
    Rig r;
    r.expectStopped("gc_in_step",
                    "setmetatable({}, {__gc = function() while true do end end})\n"
                    "collectgarbage()\n"
                    "print('went on')\n",
                    1, kInstructions);
    EXPECT_FALSE(r.logged("went on")) << "the activity stopped in its finalizer";
    r.expectStopped(
        "gc_in_pcall",
        "local mt = {__gc = function() while true do end end}\n"
        "while true do pcall(function() setmetatable({}, mt) collectgarbage() end) end\n",
        1, kInstructions);
    // at close: remove(), closeAll() and the destructor each return, the limit logged
    const std::string held =
        "keep = setmetatable({}, {__gc = function() while true do end end})\nwait(1)\n";
    const std::string a = r.activities.load(script("gc_at_remove", held));
    const std::string b = r.activities.load(script("gc_at_close", held));
    r.activities.step(10);
    EXPECT_EQ(r.info(b).state, ActivityState::Waiting);
    EXPECT_GT(r.info(b).memory_bytes, 0u);
    EXPECT_TRUE(r.activities.remove(a));
    EXPECT_TRUE(r.logged("gc_at_remove: stopped while closing: "));
    r.activities.closeAll();
    EXPECT_EQ(r.info(b).state, ActivityState::Failed);
    EXPECT_NE(r.info(b).error.find("gc_at_close.lua:1: " + kInstructions), std::string::npos)
        << r.info(b).error;
    EXPECT_EQ(r.info(b).memory_bytes, 0u);
    {
        Rig destroyed;
        destroyed.activities.load(script("gc_at_destruction", held));
        destroyed.activities.step(0);
    }  // (returns)
    // a finalizer making finalizable objects ends too
    Rig chain;
    chain.activities.load(script("chain",
                                 "local function again() setmetatable({}, {__gc = again}) end\n"
                                 "again()\nwhile true do collectgarbage() wait(1) end\n"));
    for (int k = 0; k < 5; ++k)
    {
        chain.activities.step(k);
    }
    EXPECT_EQ(chain.info("chain").state, ActivityState::Waiting);
    chain.activities.closeAll();
    EXPECT_EQ(chain.info("chain").state, ActivityState::Finished);
}

TEST(ActivityLimits, FinalizersKeepLuasSemantics)
{
    Rig r;
    r.activities.load(script("semantics",
                             "local mt = {__gc = function(o) print('finalized', o.name) end}\n"
                             "setmetatable({name = 'a'}, mt)\n"
                             "local late = setmetatable({name = 'late'}, {})\n"
                             "getmetatable(late).__gc = function() print('never') end\n"
                             "local swapped = {__gc = true}\n"
                             "setmetatable({name = 'c'}, swapped)\n"
                             "swapped.__gc = function(o) print('swapped', o.name) end\n"
                             "setmetatable({}, {__gc = function() error('in gc') end})\n"
                             "late = nil\n"
                             "collectgarbage()\n"
                             "print(getmetatable(setmetatable({}, mt)) == mt, mt.__gc ~= nil)\n"
                             "print(pcall(setmetatable, setmetatable({}, {__metatable = 1}), {}))\n"
                             "keep = setmetatable({name = 'kept'}, mt)\n"));
    r.activities.step(0);
    EXPECT_EQ(r.info("semantics").state, ActivityState::Finished) << r.info("semantics").error;
    EXPECT_TRUE(r.logged("semantics: finalized\ta"));
    EXPECT_TRUE(r.logged("semantics: swapped\tc")) << "the __gc it has when collected runs";
    EXPECT_FALSE(r.logged("never")) << "a __gc added after setmetatable does not (as in Lua)";
    EXPECT_TRUE(r.logged("semantics: error in __gc: ")) << "an error in __gc is told";
    EXPECT_TRUE(r.logged("semantics: true\ttrue"));
    EXPECT_TRUE(r.logged("semantics: false\tcannot change a protected metatable"));
    EXPECT_FALSE(r.logged("finalized\tkept"));
    r.activities.closeAll();
    EXPECT_TRUE(r.logged("semantics: finalized\tkept")) << "what is left is finalized at close";
}

TEST(ActivityLimits, MemoryIsCappedPerActivity)
{
    ActivityParams p = limits();
    p.instruction_limit = 1000000000;  // memory runs out first
    Rig r(p);
    r.expectStopped("huge_string", "local s = string.rep('x', 2^30)\n", 1, kMemory);
    r.expectStopped("huge_string_in_pcall", "while true do\n  pcall(string.rep, 'x', 2^30)\nend\n",
                    2, kMemory);
    r.expectStopped("doubling", "local s = 'x'\nwhile true do s = s .. s end\n", 2, kMemory);
    r.expectStopped("table_growth", "local t, i = {}, 0\nwhile true do i = i + 1 t[i] = i end\n", 2,
                    kMemory);
    r.expectStopped("held_with_gc_stopped",
                    "collectgarbage('stop')\nlocal keep = {}\n"
                    "while true do keep[#keep + 1] = string.rep('x', 1 << 20) wait(0) end\n",
                    3, kMemory, static_cast<int>(kMemoryMb) + 2);
    // garbage with the collector stopped: collected at the limit, the activity runs on
    r.activities.load(script("garbage_with_gc_stopped",
                             "collectgarbage('stop')\n"
                             "while true do\n"
                             "  local t = {} for i = 1, 40000 do t[i] = i end\n"
                             "  wait(0)\n"
                             "end\n"));
    for (int k = 0; k < 40; ++k)
    {
        r.activities.step(k);
        ASSERT_LE(r.info("garbage_with_gc_stopped").memory_bytes, kMemoryMb * 1024 * 1024);
    }
    EXPECT_EQ(r.info("garbage_with_gc_stopped").state, ActivityState::Waiting)
        << r.info("garbage_with_gc_stopped").error;
}

TEST(ActivityLimits, TheDefaultLimitsAreOneMillionInstructionsAnd64MB)
{
    Rig r(ActivityParams{});
    r.expectStopped("default_memory",
                    "local t = {}\nfor i = 1, 100 do t[i] = string.rep('x', 1 << 20) .. i end\n", 2,
                    "memory limit of 64 MB exceeded");
    r.expectStopped("default_instructions", "while true do end\n", 1,
                    "instruction limit of 1000000 per step exceeded");
    EXPECT_THROW(Activities(r.robot, {},
                            []
                            {
                                ActivityParams p;
                                p.memory_limit_mb = std::nan("");
                                return p;
                            }()),
                 core::ParamError);
    EXPECT_THROW(Activities(r.robot, {},
                            []
                            {
                                ActivityParams p;
                                p.instruction_limit = 10;
                                return p;
                            }()),
                 core::ParamError);
}

TEST(ActivityLimits, ErrorObjectsThatAreNotMessagesEndTheActivity)
{
    Rig r;
    r.expectStopped("table_error",
                    "local e = setmetatable({}, {__tostring = function() while true do end end})\n"
                    "error(e)\n",
                    2, "an error whose value is a table, not a message");
    r.expectStopped("printed_error",
                    "local e = setmetatable({}, {__tostring = function() while true do end end})\n"
                    "local ok, err = pcall(error, e)\nprint(err)\n",
                    1, kInstructions);
}

TEST(ActivityLimits, LibraryLoopsThatRunInCAreBoundedToo)
{
    Rig r;
    r.activities.load(script("empty_rep",
                             "print(#string.rep('', math.maxinteger), #('')"
                             ":rep(math.maxinteger, ''), string.rep('ab', 3, ','))\n"));
    r.activities.step(0);
    EXPECT_TRUE(r.logged("empty_rep: 0\t0\tab,ab,ab")) << "at once";
    r.expectStopped("move", "table.move({}, 1, math.maxinteger - 1, 2)\n", 1, kInstructions);
    r.expectStopped(
        "insert_len",
        "local t = setmetatable({}, {__len = function() return math.maxinteger - 1 end})\n"
        "table.insert(t, 1, 'x')\n",
        2, kInstructions);
    r.expectStopped(
        "remove_len",
        "local t = setmetatable({}, {__len = function() return math.maxinteger - 1 end})\n"
        "table.remove(t, 1)\n",
        2, kInstructions);
    r.expectStopped("sort", "local t = {}\nfor i = 1, 20000 do t[i] = -i end\ntable.sort(t)\n", 3,
                    kInstructions);
    // and they still do what the manual says
    r.activities.load(
        script("lists",
               "local t = {1, 2, 3}\n"
               "table.insert(t, 4) table.insert(t, 1, 0) table.insert(t, 3, 1.5)\n"
               "print(table.concat(t, ' '), table.remove(t), table.remove(t, 1), "
               "table.concat(t, ' '))\n"
               "print(pcall(table.insert, t, 9, 1))\nprint(pcall(table.insert, t))\n"
               "print(table.remove({}), #table.move({1, 2, 3}, 1, 3, 2), table.remove({}, 0))\n"
               "local s = {3, 1, 2} table.sort(s) table.sort(s, function(a, b) return a > b end)\n"
               "print(table.concat(s, ' '))\n"));
    r.activities.step(1);
    EXPECT_EQ(r.info("lists").state, ActivityState::Finished) << r.info("lists").error;
    EXPECT_TRUE(r.logged("lists: 0 1 1.5 2 3 4\t4\t0\t1 1.5 2 3"));
    EXPECT_TRUE(r.logged("lists: false\t")) << ::testing::PrintToString(r.log);
    EXPECT_TRUE(r.logged("position out of bounds"));
    EXPECT_TRUE(r.logged("wrong number of arguments to 'insert'"));
    EXPECT_TRUE(r.logged("lists: nil\t4\tnil"));
    EXPECT_TRUE(r.logged("lists: 3 2 1"));
}

TEST(ActivityLimits, PatternMatchingIsChargedToTheBudget)
{
    // Lua's own matcher backtracks for hours on these, in C, where no hook fires
    Rig r;
    r.expectStopped("backtracking", "string.find(string.rep('a', 3000), '.-.-.-.-b')\n", 1,
                    kInstructions);
    r.expectStopped("balanced", "local s = string.rep('(', 100000)\nprint(s:find('%b()'))\n", 2,
                    kInstructions);
    r.expectStopped("gsub_backtracking",
                    "local s = string.rep('a', 3000)\nprint(s:gsub('(.-)(.-)(.-)b', '%3%2%1'))\n",
                    2, kInstructions);
    r.expectStopped("gmatch_backtracking",
                    "for m in string.rep('a', 3000):gmatch('.-.-.-.-b') do end\n", 1,
                    kInstructions);
    r.expectStopped("in_pcall",
                    "local s = string.rep('a', 3000)\n"
                    "while true do pcall(string.match, s, '.-.-.-.-b') end\n",
                    2, kInstructions);
    r.expectStopped("in_coroutine",
                    "local co = coroutine.wrap(function()\n"
                    "  return pcall(string.find, string.rep('a', 3000), '.-.-.-.-b')\n"
                    "end)\n"
                    "print(pcall(co))\n",
                    0, kInstructions);
    r.expectStopped("method", "local s = string.rep('a', 3000)\nlocal i = s:find('.-.-.-.-b')\n", 2,
                    kInstructions);
    // a plain search that compares a million characters at each of a million places
    r.expectStopped("plain",
                    "local s = string.rep('a', 1 << 21)\n"
                    "local p = string.rep('a', 1 << 20) .. 'b'\n"
                    "print(s:find(p, 1, true))\n",
                    3, kInstructions);
    EXPECT_FALSE(r.logged("backtracking: ")) << ::testing::PrintToString(r.log);
}

TEST(ActivityLimits, OrdinaryPatternMatchingFitsInTheDefaultStep)
{
    Rig r(ActivityParams{});
    r.activities.load(script(
        "parsing",
        "local line = {}\n"
        "for i = 1, 200 do line[i] = 'key' .. i .. ' = ' .. i * 3 end\n"
        "local text = table.concat(line, '\\n')\n"
        "local sum, n = 0, 0\n"
        "for k, v in text:gmatch('(%w+)%s*=%s*(%d+)') do sum = sum + tonumber(v) n = n + 1 end\n"
        "local upper, count = text:gsub('%f[%w]%l+', string.upper)\n"
        "print(n, sum, count, upper:sub(1, 10), text:find('key200', 1, true),\n"
        "      ('pose 1.5 -2'):match('^pose%s+(%S+)%s+(%S+)$'))\n"));
    r.activities.step(0);
    EXPECT_EQ(r.info("parsing").state, ActivityState::Finished) << r.info("parsing").error;
    EXPECT_TRUE(r.logged("parsing: 200\t60300\t200\tKEY1 = 3\nK\t"))
        << ::testing::PrintToString(r.log);
    EXPECT_TRUE(r.logged("\t1.5\t-2")) << ::testing::PrintToString(r.log);
}

TEST(ActivityLimits, NonFiniteAndOversizedNumbersAreRefusedAtTheScriptBoundary)
{
    Rig r;
    double got = 0;
    r.activities.addFunction("behaviour", "gain",
                             [&](const std::vector<double>& a)
                             {
                                 got = a.at(0);
                                 return std::vector<double>{};
                             });
    const struct
    {
        const char* name;
        const char* call;
        const char* message;
    } cases[] = {
        {"velocity_nan", "robot.velocity(0/0)",
         "robot.velocity: argument 1 is nan, not a finite number"},
        {"turn_nan", "robot.turn(0/0)", "robot.turn: argument 1 is nan"},
        {"turn_inf", "robot.turn(1/0)", "robot.turn: argument 1 is inf"},
        {"heading_inf", "robot.heading(-math.huge)", "robot.heading: argument 1 is -inf"},
        {"delta_nan", "robot.delta_heading(0/0)", "robot.delta_heading: argument 1 is nan"},
        {"move_nan", "robot.move(0/0)", "robot.move: argument 1 is nan"},
        {"velocity_text_inf", "robot.velocity('1e999')", "robot.velocity: argument 1 is inf"},
        {"velocity_huge", "robot.velocity(1e300)",
         "robot.velocity: 1e+300 mm/s is outside -32767 to 32767 mm/s"},
        {"move_huge", "robot.move(-40000)", "robot.move: -40000 mm is outside -32767 to 32767 mm"},
        {"turn_huge", "robot.turn(2^63)", "robot.turn: 9223372036854775808 deg/s is outside"},
        {"wait_nan", "wait(0/0)", "wait: argument 1 is nan"},
        {"sonar_nan", "robot.sonar(0/0)", "number has no integer representation"},
        {"added_nan", "behaviour.gain(1, 0/0)", "behaviour.gain: argument 2 is nan"},
        {"added_inf", "behaviour.gain(-1/0)", "behaviour.gain: argument 1 is -inf"},
    };
    for (const auto& c : cases)
    {
        r.expectStopped(c.name, std::string("print('before')\n") + c.call + "\n", 2, c.message);
    }
    EXPECT_TRUE(r.robot.commands.empty()) << "nothing reached the robot";
    EXPECT_EQ(got, 0) << "nor the program's function";
    r.activities.load(script("in_range",
                             "robot.velocity(32767) robot.turn(-32767) robot.move(0)\n"
                             "robot.heading(720) behaviour.gain(1e300) wait(1e300)\n"));
    r.activities.step(100);
    EXPECT_EQ(r.info("in_range").state, ActivityState::Waiting) << r.info("in_range").error;
    EXPECT_EQ(r.robot.commands.size(), 4u);
    EXPECT_EQ(got, 1e300) << "the program's functions check their own ranges";
}

TEST(ActivityLimits, WaitingInsidePcallAndCoroutinesStillWorks)
{
    Rig r;
    r.activities.load(script(
        "yields",
        "print(pcall(function() wait(1) return 'pcall' end))\n"
        "print(xpcall(function() wait(1) error('x', 0) end, function(e) return 'handled ' .. e "
        "end))\n"
        "local g = coroutine.wrap(function(a) local b = coroutine.yield(a + 1) return b * 2 end)\n"
        "print(g(1), g(5), pcall(g))\n"
        "print(pcall(coroutine.wrap(function() error('inner') end)))\n"
        "local co = coroutine.create(function() coroutine.yield(7) end)\n"
        "print(coroutine.resume(co))\nprint(coroutine.close(co), coroutine.status(co))\n"
        "local self\nself = coroutine.wrap(function() return pcall(self) end)\nprint(self())\n"));
    for (int k = 0; k < 4; ++k)
    {
        r.activities.step(k);
    }
    EXPECT_EQ(r.info("yields").state, ActivityState::Finished) << r.info("yields").error;
    EXPECT_TRUE(r.logged("yields: true\tpcall"));
    EXPECT_TRUE(r.logged("yields: false\thandled x"));
    EXPECT_TRUE(r.logged("yields: 2\t10\tfalse\tcannot resume dead coroutine"));
    EXPECT_TRUE(r.logged("yields: false\t")) << ::testing::PrintToString(r.log);
    EXPECT_TRUE(r.logged("yields.lua:5: inner")) << "the error keeps its position";
    EXPECT_TRUE(r.logged("yields: true\t7"));
    EXPECT_TRUE(r.logged("yields: true\tdead"));
    EXPECT_TRUE(r.logged("cannot resume non-suspended coroutine")) << "and it is not reset";
}

TEST(ActivityLimits, AStoppedCoroutineDoesNotRunItsCloseHandlersWithHooksOff)
{
    Rig r;
    // stopped inside a C function (sort's comparator cannot yield): the error kills the
    // coroutine, whose __close would then run with Lua's hooks off
    r.expectStopped("close_after_c",
                    "local mt = {__close = function() while true do end end}\n"
                    "local f = coroutine.wrap(function()\n"
                    "  local x <close> = setmetatable({}, mt)\n"
                    "  table.sort({3, 2, 1}, function(a, b) while true do end end)\n"
                    "end)\n"
                    "while true do pcall(f) end\n",
                    4, kInstructions);
    r.expectStopped("closed_by_hand",
                    "local mt = {__close = function() while true do end end}\n"
                    "local co = coroutine.create(function()\n"
                    "  local x <close> = setmetatable({}, mt)\n"
                    "  table.sort({3, 2, 1}, function(a, b) while true do end end)\n"
                    "end)\n"
                    "coroutine.resume(co)\nwhile true do pcall(coroutine.close, co) end\n",
                    4, kInstructions);
}

// Work that makes new data in C, or with the `..` operator, runs few counted instructions: a
// loop of s:upper() over a long string ran for hours at a few instructions per 10 ms call.
// The bytes made are charged (1 KB an instruction), and the stop names the loop's line.
TEST(ActivityLimits, WorkThatMakesDataIsChargedByItsBytes)
{
    Rig r;
    r.expectStopped("upper_loop",
                    "local s = string.rep('x', 1000000)\n"
                    "while true do local t = s:upper() end\n",
                    2, kInstructions);
    r.expectStopped("concat_loop",
                    "local t = {}\nfor i = 1, 1000 do t[i] = string.rep('y', 1000) end\n"
                    "while true do local u = table.concat(t) end\n",
                    3, kInstructions);
    r.expectStopped("reverse_in_pcall",
                    "local s = string.rep('z', 1000000)\n"
                    "while true do pcall(string.reverse, s) end\n",
                    2, kInstructions);
    r.expectStopped("operator_loop",
                    "local s = string.rep('w', 1000000)\n"
                    "while true do local t = s .. 'x' end\n",
                    2, kInstructions);
}
