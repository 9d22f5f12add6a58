// SPDX-License-Identifier: BSD-3-Clause
#include <marco/activity/Activity.h>
#include <marco/core/Diagnostic.h>
#include <marco/core/TextParse.h>
#include <mrpt/core/bits_math.h>

#include <filesystem>
#include <lua.hpp>
#include <map>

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
    std::vector<std::unique_ptr<Script>> scripts;
    struct Added
    {
        std::string table, name;
        ScriptFunction fn;
    };
    std::vector<Added> functions;
};

namespace
{
Script& scriptOf(lua_State* L) { return **static_cast<Script**>(lua_getextraspace(L)); }

/** Raises a Lua error with the script's position: only once no C++ object is alive (Lua's
 *  errors jump over C++ frames). */
int raise(lua_State* L, const char* message)
{
    luaL_where(L, 1);
    lua_pushstring(L, message);
    lua_concat(L, 2);
    return lua_error(L);
}

int luaWait(lua_State* L)
{
    Script& s = scriptOf(L);
    const double seconds = luaL_checknumber(L, 1);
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
    s.owner->log(s.name + ": " + lua_tostring(L, -1));
    return 0;
}

robot::Robot& robotOf(lua_State* L) { return scriptOf(L).owner->robot; }

int luaVelocity(lua_State* L)
{
    robotOf(L).setVelocity(luaL_checknumber(L, 1) / 1000.0);
    return 0;
}
int luaTurn(lua_State* L)
{
    robotOf(L).setRotationalVelocity(mrpt::DEG2RAD(luaL_checknumber(L, 1)));
    return 0;
}
int luaHeading(lua_State* L)
{
    robotOf(L).setHeading(mrpt::DEG2RAD(luaL_checknumber(L, 1)));
    return 0;
}
int luaDeltaHeading(lua_State* L)
{
    robotOf(L).setDeltaHeading(mrpt::DEG2RAD(luaL_checknumber(L, 1)));
    return 0;
}
int luaMove(lua_State* L)
{
    robotOf(L).move(luaL_checknumber(L, 1) / 1000.0);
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
int luaBumped(lua_State* L)
{
    lua_pushboolean(L, robotOf(L).state().bumpers.any() ? 1 : 0);
    return 1;
}

/** A function added with addFunction: upvalue 1 is its index. */
int luaAdded(lua_State* L)
{
    const auto index = static_cast<std::size_t>(lua_tointeger(L, lua_upvalueindex(1)));
    const int n = lua_gettop(L);
    for (int i = 1; i <= n; ++i)
    {
        luaL_checknumber(L, i);  // (before any C++ object exists: a bad argument jumps)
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

void instructionLimit(lua_State* L, lua_Debug*)
{
    luaL_error(L, "the activity ran too long without waiting (wait() gives the control loop its turn)");
}

void openLibraries(lua_State* L, const ActivityParams& p)
{
    const std::pair<const char*, lua_CFunction> libs[] = {{"_G", luaopen_base},         {LUA_COLIBNAME, luaopen_coroutine},
                                                          {LUA_TABLIBNAME, luaopen_table}, {LUA_STRLIBNAME, luaopen_string},
                                                          {LUA_MATHLIBNAME, luaopen_math}, {LUA_UTF8LIBNAME, luaopen_utf8}};
    for (const auto& [name, open] : libs)
    {
        luaL_requiref(L, name, open, 1);
        lua_pop(L, 1);
    }
    if (p.allow_io)
    {
        luaL_requiref(L, LUA_IOLIBNAME, luaopen_io, 1);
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
}
}  // namespace

Activities::Activities(robot::Robot& robot, std::function<void(const std::string&)> log, const ActivityParams& params)
    : m(std::make_unique<Impl>(Impl{robot, std::move(log), params, 0, {}, {}}))
{
}

Activities::~Activities() = default;

void Activities::addFunction(const std::string& table, const std::string& name, ScriptFunction fn)
{
    m->functions.push_back({table, name, std::move(fn)});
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
    s->L = luaL_newstate();
    if (!s->L)
    {
        throw std::runtime_error("cannot create a Lua state");
    }
    *static_cast<Script**>(lua_getextraspace(s->L)) = s.get();
    openLibraries(s->L, m->params);
    lua_register(s->L, "wait", luaWait);
    lua_register(s->L, "print", luaPrint);
    const luaL_Reg robotFns[] = {{"velocity", luaVelocity}, {"turn", luaTurn},   {"heading", luaHeading},
                                 {"delta_heading", luaDeltaHeading}, {"move", luaMove}, {"stop", luaStop},
                                 {"pose", luaPose},         {"time", luaTime},   {"sonar", luaSonar},
                                 {"bumped", luaBumped},     {nullptr, nullptr}};
    luaL_newlib(s->L, robotFns);
    lua_setglobal(s->L, "robot");
    for (std::size_t k = 0; k < m->functions.size(); ++k)
    {
        const auto& f = m->functions[k];
        if (lua_getglobal(s->L, f.table.c_str()) != LUA_TTABLE)
        {
            lua_pop(s->L, 1);
            lua_newtable(s->L);
            lua_pushvalue(s->L, -1);
            lua_setglobal(s->L, f.table.c_str());
        }
        lua_pushinteger(s->L, static_cast<lua_Integer>(k));
        lua_pushcclosure(s->L, luaAdded, 1);
        lua_setfield(s->L, -2, f.name.c_str());
        lua_pop(s->L, 1);
    }
    // the script, as text only
    if (luaL_loadfilex(s->L, path.c_str(), "t") != LUA_OK)
    {
        const std::string message = lua_tostring(s->L, -1);  // "path:line: text"
        int line = 0;
        std::string text = message;
        const auto at = message.find(path + ":");
        if (at == 0)
        {
            const std::string rest = message.substr(path.size() + 1);
            const auto colon = rest.find(':');
            if (const auto n = core::parseInt(rest.substr(0, colon)); n && colon != std::string::npos)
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
    s->co = lua_newthread(s->L);
    luaL_ref(s->L, LUA_REGISTRYINDEX);  // (keeps the thread alive)
    lua_xmove(s->L, s->co, 1);          // the chunk onto the coroutine
    // a unique name: the file's stem
    std::string name = std::filesystem::path(path).stem().string();
    const auto taken = [&](const std::string& n) {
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
        if (s->paused || s->state == ActivityState::Finished || s->state == ActivityState::Failed)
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
        lua_sethook(s->co, instructionLimit, LUA_MASKCOUNT, m->params.instruction_limit);
        int results = 0;
        const int status = lua_resume(s->co, s->L, 0, &results);
        if (status == LUA_OK)
        {
            s->state = ActivityState::Finished;
            m->log(s->name + ": finished");
        }
        else if (status == LUA_YIELD)
        {
            lua_pop(s->co, results);
            if (s->state != ActivityState::Waiting)
            {
                s->state = ActivityState::Running;  // a bare coroutine.yield(): next cycle
            }
        }
        else
        {
            const char* msg = lua_tostring(s->co, -1);
            s->error = msg ? msg : "an error that is not a message";
            s->state = ActivityState::Failed;
            m->log(s->name + ": stopped: " + s->error);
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
            m->scripts.erase(it);
            return true;
        }
    }
    return false;
}

std::vector<Activities::Info> Activities::list() const
{
    std::vector<Info> out;
    for (const auto& s : m->scripts)
    {
        out.push_back({s->name, s->path, s->paused ? ActivityState::Paused : s->state, s->error});
    }
    return out;
}

}  // namespace marco::activity
