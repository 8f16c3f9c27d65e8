#pragma once
// Whether the calling thread blocked between two points: slept on a lock,
// on I/O or on a page fault that read the disk. It counts the thread's
// voluntary context switches, which other processes taking the core do not
// add to (a wall-clock threshold counted those on a busy machine).

namespace vedute {

class BlockingProbe {
public:
    BlockingProbe();
    bool blocked() const;  // since construction

private:
    long start_;            // the thread's voluntary context switches and major faults (Linux)
    long long startUs_;     // elsewhere: the time, a coarser test
};

}  // namespace vedute
