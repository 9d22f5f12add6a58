// SPDX-License-Identifier: BSD-3-Clause
// Activities [SPEC 5]: Lua 5.4 scripts loaded at run time, each a coroutine stepped once per
// control cycle. Sandboxed: no io, os, package, debug, load or dofile unless configured. A
// script error stops only that activity and says file:line. Each runs in its own Lua state.
//
// What a script sees:
//   wait(seconds)          yields until that much time has passed (the control loop's time)
//   print(...)             to the activities' log, prefixed with the activity's name
//   robot.velocity(mm/s)   robot.turn(deg/s)   robot.heading(deg)   robot.delta_heading(deg)
//   robot.move(mm)         robot.stop()
//   robot.pose() -> x mm, y mm, heading deg     robot.time() -> s
//   robot.sonar(i) -> range mm, or nil when sonar i hears nothing     robot.bumped() -> bool
// and whatever the program adds with Activities::addFunction (behaviours, parameters).
#pragma once

#include <marco/robot/Robot.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace marco::activity
{
struct ActivityParams
{
    bool allow_io{false};   //!< (Default=false) the io library
    bool allow_os{false};   //!< (Default=false) the os library
    /** (Default=1000000) Lua instructions a step may run before the activity is stopped (a
     *  loop that never waits). */
    int instruction_limit{1000000};
};

enum class ActivityState
{
    Running,   //!< stepped every cycle
    Waiting,   //!< in wait()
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
    /** log receives every line a script prints and every error, with the activity's name. */
    Activities(robot::Robot& robot, std::function<void(const std::string&)> log, const ActivityParams& params = {});
    ~Activities();
    Activities(const Activities&) = delete;
    Activities& operator=(const Activities&) = delete;

    /** Loads a script and starts it at once; its name is the file's stem (made unique with
     *  #2, #3...). Throws core::InputError (file:line) for a missing file or a syntax error;
     *  nothing already running is touched. */
    std::string load(const std::string& path);
    /** table.name(...) for every script loaded afterwards. */
    void addFunction(const std::string& table, const std::string& name, ScriptFunction fn);

    /** One control cycle at time `now` (s): every running activity resumes once. */
    void step(double now);
    bool pause(const std::string& name);
    bool resume(const std::string& name);
    bool remove(const std::string& name);

    struct Info
    {
        std::string name, path;
        ActivityState state;
        std::string error;  //!< file:line: message, when Failed
    };
    std::vector<Info> list() const;

    struct Impl;

private:
    std::unique_ptr<Impl> m;
};

}  // namespace marco::activity
