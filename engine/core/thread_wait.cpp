#include "core/thread_wait.hpp"

#include <sys/resource.h>

#include <chrono>

namespace vedute {

namespace {

#ifdef RUSAGE_THREAD
long voluntarySwitches() {
    rusage u{};
    if (getrusage(RUSAGE_THREAD, &u) != 0) return 0;
    return u.ru_nvcsw + u.ru_majflt;
}
#endif

long long nowMicroseconds() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

#ifdef RUSAGE_THREAD
BlockingProbe::BlockingProbe() : start_(voluntarySwitches()), startUs_(nowMicroseconds()) {}
bool BlockingProbe::blocked() const { return voluntarySwitches() > start_; }
#else
// Without per-thread counts: more than a millisecond of wall clock, which
// preemption can also take (then a false "blocked", never a missed one).
BlockingProbe::BlockingProbe() : start_(0), startUs_(nowMicroseconds()) {}
bool BlockingProbe::blocked() const { return nowMicroseconds() - startUs_ > 1000; }
#endif

}  // namespace vedute
