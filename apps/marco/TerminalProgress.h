// SPDX-License-Identifier: BSD-3-Clause
// Progress of long work (a replay, a mission, a planner's preparation) shown to the person at
// the terminal, on stderr so that stdout stays the command's result: a bar redrawn in place
// when stderr is a terminal, else (a log file, CI) one line a second at most, the first after
// a second (work done sooner prints none); nothing with --quiet. The clock is injected, so tests
// drive it without sleeping.
#pragma once

#include <marco/core/Progress.h>

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace marco::cli
{
class TerminalProgress
{
public:
    using Clock = std::function<double()>;  //!< s, monotonic

    /** (Default=0.1 s) least time between two redraws of the bar on a terminal. */
    static constexpr double kBarInterval = 0.1;
    /** (Default=1 s) least time between two progress lines when stderr is not a terminal. */
    static constexpr double kLineInterval = 1.0;

    /** err: where progress goes; terminal: err is a terminal (draw a bar); quiet: show
     *  nothing. clock: empty for the steady clock. */
    TerminalProgress(std::ostream& err, bool terminal, bool quiet, Clock clock = {});
    ~TerminalProgress();
    TerminalProgress(const TerminalProgress&) = delete;
    TerminalProgress& operator=(const TerminalProgress&) = delete;

    /** For a command on the real stderr: a bar when it is a terminal. */
    static TerminalProgress forStderr(bool quiet);

    /** A core::Progress that reports here (never cancelled). It refers to this object. */
    core::Progress sink();

    /** stage: what is being done; fraction 0 to 1 (clamped). Rate limited. */
    void report(std::string_view stage, double fraction);

    /** A line of the command's own output, written to out and flushed at once (a pipe or a
     *  file sees it when it happens); the bar is taken away first and drawn again after. */
    void line(std::ostream& out, std::string_view text);

    /** Takes the bar away (also done by the destructor). */
    void finish();

private:
    void draw();

    std::ostream& m_err;
    bool m_terminal;
    bool m_quiet;
    Clock m_clock;
    std::string m_stage;
    double m_fraction{0};
    double m_last{-1e300};  //!< when the bar or the line was last drawn
    bool m_shown{false};    //!< a bar is on the screen
    int m_lastPercent{-1};
};

}  // namespace marco::cli
