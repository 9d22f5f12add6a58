// SPDX-License-Identifier: BSD-3-Clause
// Background work that must give way to a control loop.
#pragma once

namespace marco::pacing
{
/** Lowers the calling thread's scheduling priority by niceness steps (Linux: this thread only;
 *  0 to 19), so that heavy work started beside a real-time loop (planning a path, loading a
 *  map, opening a simulator) gives way to the loop's cycle when the cores are busy. Returns
 *  false where the system refused or has no per-thread niceness. Written by hand:
 *  mrpt::system::changeCurrentThreadPriority sets a pthread priority, which Linux's default
 *  scheduling class ignores. */
bool lowerThisThreadPriority(int niceness = 10);

/** The calling thread's niceness (Linux), or 0 where there is none. */
int thisThreadNiceness();

}  // namespace marco::pacing
