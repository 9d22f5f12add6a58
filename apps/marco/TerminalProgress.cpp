// SPDX-License-Identifier: BSD-3-Clause
#include "TerminalProgress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace marco::cli
{
namespace
{
constexpr int kBarWidth = 30;  //!< characters of the bar itself
}

TerminalProgress::TerminalProgress(std::ostream& err, bool terminal, bool quiet, Clock clock)
    : m_err(err), m_terminal(terminal), m_quiet(quiet), m_clock(std::move(clock))
{
    if (!m_clock)
    {
        m_clock = []
        {
            return std::chrono::duration<double>(
                       std::chrono::steady_clock::now().time_since_epoch())
                .count();
        };
    }
    if (!m_terminal)
    {
        m_last = m_clock();  // the first line after a second: short work prints nothing
    }
}

TerminalProgress::~TerminalProgress()
{
    finish();
}

TerminalProgress TerminalProgress::forStderr(bool quiet)
{
    return TerminalProgress(std::cerr, ::isatty(STDERR_FILENO) == 1, quiet);
}

core::Progress TerminalProgress::sink()
{
    core::Progress p;
    p.on_report = [this](std::string_view stage, double fraction) { report(stage, fraction); };
    return p;
}

void TerminalProgress::report(std::string_view stage, double fraction)
{
    if (m_quiet)
    {
        return;
    }
    fraction = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
    const bool newStage = stage != m_stage;
    m_stage = std::string(stage);
    m_fraction = fraction;
    const int percent = static_cast<int>(std::floor(fraction * 100));
    const double now = m_clock();
    if (m_terminal)
    {
        // a new stage or a new percent shows, at most every kBarInterval
        if ((newStage || percent != m_lastPercent) && (newStage || now - m_last >= kBarInterval))
        {
            m_last = now;
            draw();
        }
    }
    else if (now - m_last >= kLineInterval && percent != m_lastPercent)
    {
        m_last = now;
        m_lastPercent = percent;
        m_err << m_stage << ": " << percent << "%\n" << std::flush;
    }
}

void TerminalProgress::draw()
{
    const int percent = static_cast<int>(std::floor(m_fraction * 100));
    const int filled = static_cast<int>(std::lround(m_fraction * kBarWidth));
    m_err << "\r\033[K" << m_stage << " [" << std::string(static_cast<std::size_t>(filled), '#')
          << std::string(static_cast<std::size_t>(kBarWidth - filled), '.') << "] " << percent
          << "%" << std::flush;
    m_shown = true;
    m_lastPercent = percent;
}

void TerminalProgress::line(std::ostream& out, std::string_view text)
{
    const bool redraw = m_shown;
    finish();
    out << text << "\n" << std::flush;
    if (redraw)
    {
        draw();
    }
}

void TerminalProgress::finish()
{
    if (m_shown)
    {
        m_err << "\r\033[K" << std::flush;
        m_shown = false;
    }
}

}  // namespace marco::cli
