// Command-line parsing shared by the apps: declared options with defaults
// and help text, strict values ("--width: must be a whole number between 1
// and 16384 (got 0)"), and one error path for every app.
#pragma once

#include <glm/vec3.hpp>

#include <chrono>

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace vedute::cli {

class Parser {
public:
    Parser(std::string program, std::string usage, std::string summary);

    // A value option: --name VALUE or --name=VALUE. Empty default = unset.
    void option(const std::string& name, const std::string& metavar, const std::string& defaultValue,
                const std::string& help);
    // A boolean flag: --name.
    void flag(const std::string& name, const std::string& help);
    // A section heading in --help.
    void section(const std::string& title);

    // Parses argv. Returns false when --help or --version was printed (exit 0).
    // Throws vedute::Error for unknown options or missing values.
    bool parse(int argc, const char* const* argv);

    bool declares(const std::string& name) const;  // declared by option() or flag()
    bool given(const std::string& name) const;  // on the command line
    bool isSet(const std::string& flagName) const;
    std::string str(const std::string& name) const;
    int64_t integer(const std::string& name, int64_t lo, int64_t hi) const;
    double real(const std::string& name, double lo, double hi) const;
    glm::vec3 vec3(const std::string& name) const;  // "x,y,z"
    std::string helpText() const;

private:
    struct Opt {
        std::string name, metavar, def, help;
        bool isFlag = false;
        std::string section;
    };
    const Opt& find(const std::string& name) const;
    bool isOption(const std::string& nameOrAssignment) const;  // "width" or "width=3": a declared option
    std::string program_, usage_, summary_, currentSection_;
    std::vector<Opt> opts_;
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
};

// A progress line on stderr for long work: silent for the first half second
// (short jobs print nothing), then "label: 42%" — rewritten in place on a
// terminal, a line per quarter otherwise (logs).
class ProgressLine {
public:
    ProgressLine(std::string label, bool enabled);
    void operator()(float fraction);

private:
    std::string label_;
    bool enabled_, tty_;
    double start_;
    int lastShown_ = -1;
};

// Seconds since t0 (steady clock), and this process's peak resident memory.
double secondsSince(std::chrono::steady_clock::time_point t0);
double peakRssMiB();

// Runs an app body: prints "program: message" for vedute::Error and returns
// its exit code; catches everything else as an internal error (exit 70).
int run(const char* program, const std::function<int()>& body);

}  // namespace vedute::cli
