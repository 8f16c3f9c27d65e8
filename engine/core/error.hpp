// One error type for everything a user can get wrong or a device can refuse.
// Its message is one line: "<what>: <reason>" (the file or option first).
#pragma once

#include <stdexcept>
#include <string>

namespace vedute {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& msg, int exitCode = 1)
        : std::runtime_error(msg), exitCode_(exitCode) {}
    int exitCode() const { return exitCode_; }

private:
    int exitCode_;
};

// Exit codes used by the apps (documented in README).
inline constexpr int kExitUsage = 1;     // bad option or input file
inline constexpr int kExitNoDevice = 2;  // no usable Vulkan device
inline constexpr int kExitOutput = 3;    // output cannot be written
inline constexpr int kExitDeviceMemory = 4;  // what was asked does not fit in device memory
inline constexpr int kExitDeviceLost = 5;    // the device was lost or stopped responding mid-run

}  // namespace vedute
