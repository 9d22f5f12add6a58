// SPDX-License-Identifier: BSD-3-Clause
// Background work that must give way to a control loop.
#pragma once

namespace marco::pacing
{
/** Lowers the calling thread's scheduling priority by niceness steps (Linux: this thread only;
 *  0 to 19) and makes it a batch thread (SCHED_BATCH: when it wakes it does not preempt the
 *  thread running, it waits for its turn), so that heavy work started beside a real-time loop
 *  (planning a path, loading a map, opening a simulator) gives way to the loop's cycle. Without
 *  batch, the planner woken by the loop's request took the loop's core for a slice of the
 *  scheduler's, 1 to 5 ms. Returns false where the system refused or has neither. Written by
 *  hand: mrpt::system::changeCurrentThreadPriority sets a pthread priority, which Linux's
 *  default scheduling class ignores. */
bool lowerThisThreadPriority(int niceness = 10);

/** True when the calling thread is a batch thread (Linux SCHED_BATCH). */
bool thisThreadIsBatch();

/** The calling thread's niceness (Linux), or 0 where there is none. */
int thisThreadNiceness();

}  // namespace marco::pacing
