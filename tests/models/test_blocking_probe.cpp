// The streamer's "frames that waited" count: a frame waited when the render
// thread slept on the loaders (a lock, I/O). The probe must tell a sleep
// from a busy thread that other processes preempt, which a wall-clock
// threshold could not on a loaded CI machine.
#include "core/thread_wait.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

using namespace std::chrono_literals;

TEST(BlockingProbe, ASleepIsBlocking) {
    const vedute::BlockingProbe probe;
    std::this_thread::sleep_for(5ms);
    EXPECT_TRUE(probe.blocked());
}

TEST(BlockingProbe, BusyWorkIsNotBlockingHoweverLongItTakes) {
    const vedute::BlockingProbe probe;
    const auto until = std::chrono::steady_clock::now() + 30ms;
    volatile unsigned sink = 0;
    while (std::chrono::steady_clock::now() < until) sink = sink + 1;
    EXPECT_FALSE(probe.blocked()) << "preemption is not a wait";
}

TEST(BlockingProbe, TryingAHeldLockDoesNotBlockTakingItDoes) {
    std::mutex m;
    std::unique_lock held(m);
    bool tried = true, took = false;
    std::thread other([&] {
        {
            const vedute::BlockingProbe probe;
            std::unique_lock attempt(m, std::try_to_lock);
            tried = probe.blocked() || attempt.owns_lock();
        }
        const vedute::BlockingProbe probe;
        std::lock_guard waits(m);  // the regression the streamer's count guards against
        took = probe.blocked();
    });
    std::this_thread::sleep_for(50ms);
    held.unlock();
    other.join();
    EXPECT_FALSE(tried) << "a try on a held lock returns at once, unowned";
    EXPECT_TRUE(took) << "waiting for the lock is counted";
}
