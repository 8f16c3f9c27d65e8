#include "core/thread_wait.hpp"

#include <sys/resource.h>

#include <chrono>

namespace vedute {

#ifdef RUSAGE_THREAD
long BlockingProbe::switches() {
    rusage u{};
    if (getrusage(RUSAGE_THREAD, &u) != 0) return 0;
    return u.ru_nvcsw + u.ru_majflt;
}
#else
// Without per-thread counts: a millisecond of wall clock, which preemption
// can also take (then a false "blocked", never a missed one).
long BlockingProbe::switches() {
    return long(std::chrono::duration_cast<std::chrono::milliseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count());
}
#endif

BlockingProbe::BlockingProbe() : start_(switches()) {}

bool BlockingProbe::blocked() const { return switches() > start_; }

}  // namespace vedute
