// SPDX-License-Identifier: BSD-3-Clause
// Activities: Lua 5.4 scripts loaded at run time, each a coroutine stepped once per
// control cycle. Sandboxed: no io, os, package, debug, load or dofile unless configured. A
// script error stops only that activity and says file:line. Each runs in its own Lua state,
// under two limits that no pcall can get round (ActivityParams): instructions per step, over
// all its coroutines and finalizers, and the memory its state holds.
//
// What a script sees:
//   wait(seconds)          yields until that much time has passed (the control loop's time)
//   print(...)             to the activities' log, prefixed with the activity's name
//   robot.velocity(mm/s)   robot.turn(deg/s)   robot.heading(deg)   robot.delta_heading(deg)
//   robot.move(mm)         robot.stop()
//   robot.pose() -> x mm, y mm, heading deg     robot.time() -> s
//   robot.estimate() -> x mm, y mm, heading deg, localised (bool): the sonar localiser's
//                       estimate (which robot.pose() then is too), or nil without one
//   robot.sonar(i) -> range mm, or nil when sonar i hears nothing
//   robot.bumped() -> any, front, rear (bools): a bumper pressed, the front one, the rear one
// and whatever the program adds with Activities::addFunction (behaviours, parameters, and the
// control loop's ptu.* for the camera head).
// Every number a script passes must be finite (NaN and infinities are script errors naming
// the function); the robot's commands also take at most kMaxCommand in size.
#pragma once

#include <marco/robot/Robot.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace marco::activity
{
struct ActivityParams
{
    bool allow_io{false};  //!< (Default=false) the io library
    bool allow_os{false};  //!< (Default=false) the os library
    /** (Default=1000000) Lua instructions one step of an activity may run, counted over all
     *  its coroutines and the finalizers (__gc) that run meanwhile, and charged for work done
     *  inside library functions (a coroutine created, an element moved, a step of pattern
     *  matching in string.find, match, gmatch, gsub: see Patterns.h). Past it the activity
     *  is stopped, "file:line: instruction limit of N per step exceeded", whatever pcall it is
     *  in (a loop that never waits). Its finalizers get one more such budget when it ends.
     *  kMinInstructions to kMaxInstructions. */
    int instruction_limit{1000000};
    /** (Default=64 MB, MB = 2^20 bytes) memory one activity's Lua state may hold: the bytes Lua
     *  asks for, garbage not yet collected included. An allocation past it fails; when the
     *  failure stands (Lua's emergency collection could not make room, or the request was a
     *  buffer's, which Lua does not retry) the activity is stopped, "file:line: memory limit
     *  of 64 MB exceeded". kMinMemoryMb to kMaxMemoryMb. */
    double memory_limit_mb{64};

    static constexpr int kMinInstructions = 1000, kMaxInstructions = 1000000000;
    static constexpr double kMinMemoryMb = 1, kMaxMemoryMb = 4096;

    /** Throws core::ParamError naming the field for a value outside its range. */
    void validate() const;
};

/** The largest robot command a script may give (mm/s, deg/s, mm, deg): what the Pioneer
 *  protocol's argument carries. */
constexpr double kMaxCommand = robot::kMaxCommandArgument;

enum class ActivityState
{
    Running,  //!< stepped every cycle
    Waiting,  //!< in wait()
    Paused,
    Finished,  //!< the script ended
    Failed     //!< a script error: see error()
};

std::string stateName(ActivityState s);

/** A numeric function for scripts: numbers in, numbers out. Throw to raise a script error. */
using ScriptFunction = std::function<std::vector<double>(const std::vector<double>&)>;

class Activities
{
public:
    /** log receives every line a script prints and every error, with the activity's name.
     *  Throws core::ParamError for params out of their ranges. */
    Activities(robot::Robot& robot, std::function<void(const std::string&)> log,
               const ActivityParams& params = {});
    ~Activities();
    Activities(const Activities&) = delete;
    Activities& operator=(const Activities&) = delete;

    /** Loads a script and starts it at once; its name is the file's stem (made unique with
     *  #2, #3...). Throws core::InputError (file:line) for a missing file or a syntax error;
     *  nothing already running is touched. */
    std::string load(const std::string& path);
    /** table.name(...) for every script loaded afterwards. */
    void addFunction(const std::string& table, const std::string& name, ScriptFunction fn);

    /** One control cycle at time `now` (s): every running activity resumes once. An activity
     *  that fails (a script error or a limit) is logged and its Lua state closed at once. */
    void step(double now);
    bool pause(const std::string& name);
    bool resume(const std::string& name);
    bool remove(const std::string& name);
    /** Ends every activity now: each Lua state is closed, its finalizers run under the limits,
     *  what they print and a limit they hit logged; list() still tells what each was. The
     *  destructor does the same without logging. */
    void closeAll();

    struct Info
    {
        std::string name, path;
        ActivityState state;
        std::string error;            //!< file:line: message, when Failed
        std::size_t memory_bytes{0};  //!< what its Lua state holds now (0 once closed)
    };
    std::vector<Info> list() const;

    struct Impl;

private:
    std::unique_ptr<Impl> m;
};

}  // namespace marco::activity
