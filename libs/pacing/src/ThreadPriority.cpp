// SPDX-License-Identifier: BSD-3-Clause
#include <marco/pacing/ThreadPriority.h>

#ifdef __linux__
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#endif

namespace marco::pacing
{
bool lowerThisThreadPriority(int niceness)
{
#ifdef __linux__
    if (niceness < 0 || niceness > 19)
    {
        return false;
    }
    // on Linux a thread id names one thread to setpriority (POSIX would say the process)
    const auto self = static_cast<id_t>(gettid());
    // batch: a thread that wakes does not preempt the one running (it waits for its turn)
    const sched_param none{};
    const bool batch = sched_setscheduler(static_cast<pid_t>(self), SCHED_BATCH, &none) == 0;
    return setpriority(PRIO_PROCESS, self, thisThreadNiceness() + niceness) == 0 && batch;
#else
    (void)niceness;
    return false;
#endif
}

bool thisThreadIsBatch()
{
#ifdef __linux__
    return sched_getscheduler(static_cast<pid_t>(gettid())) == SCHED_BATCH;
#else
    return false;
#endif
}

int thisThreadNiceness()
{
#ifdef __linux__
    errno = 0;
    const int n = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    return errno == 0 ? n : 0;
#else
    return 0;
#endif
}

}  // namespace marco::pacing
