// The streamer's "frames that waited" count: a frame waited when the render
// thread slept on the loaders (a lock, I/O). The probe must tell a sleep
// from a busy thread that other processes preempt, which a wall-clock
// threshold could not on a loaded CI machine.
#include "core/thread_wait.hpp"

#include <gtest/gtest.h>

#include <atomic>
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

namespace {

// One round: `other` tries the lock `main` holds, then takes it; main lets
// go 50 ms after the other thread is about to wait. Whether the try and the
// take slept.
struct LockRound {
    bool trySlept = true, tryOwned = true, takeSlept = false;
};
LockRound lockRound() {
    std::mutex m;
    std::unique_lock held(m);
    std::atomic<bool> tried{false}, aboutToWait{false};
    LockRound r;
    std::thread other([&] {
        {
            const vedute::BlockingProbe probe;
            std::unique_lock attempt(m, std::try_to_lock);
            r.trySlept = probe.blocked();
            r.tryOwned = attempt.owns_lock();
        }
        tried = true;
        const vedute::BlockingProbe probe;
        aboutToWait = true;
        std::lock_guard waits(m);  // the regression the streamer's count guards against
        r.takeSlept = probe.blocked();
    });
    while (!tried || !aboutToWait) std::this_thread::yield();
    std::this_thread::sleep_for(50ms);
    held.unlock();
    other.join();
    return r;
}

}  // namespace

TEST(BlockingProbe, TryingAHeldLockDoesNotBlockTakingItDoes) {
    // The try happens while main holds the lock, always; the take sleeps
    // unless the other thread was kept off its core for the whole 50 ms:
    // a few rounds, one is enough.
    bool takeSlept = false;
    for (int round = 0; round < 5 && !takeSlept; ++round) {
        const LockRound r = lockRound();
        EXPECT_FALSE(r.tryOwned) << "round " << round;
        EXPECT_FALSE(r.trySlept) << "round " << round << ": a try on a held lock returns at once";
        takeSlept = r.takeSlept;
    }
    EXPECT_TRUE(takeSlept) << "waiting for the lock is counted";
}
