#include "cli.hpp"

#include "core/error.hpp"

#include <chrono>
#include <cmath>
#include <sys/resource.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <sstream>

namespace vedute::cli {

Parser::Parser(std::string program, std::string usage, std::string summary)
    : program_(std::move(program)), usage_(std::move(usage)), summary_(std::move(summary)) {
    flag("help", "show this help and exit");
}

void Parser::option(const std::string& name, const std::string& metavar, const std::string& def,
                    const std::string& help) {
    opts_.push_back({name, metavar, def, help, false, currentSection_});
}

void Parser::flag(const std::string& name, const std::string& help) {
    opts_.push_back({name, "", "", help, true, currentSection_});
}

void Parser::section(const std::string& title) { currentSection_ = title; }

const Parser::Opt& Parser::find(const std::string& name) const {
    for (const auto& o : opts_)
        if (o.name == name) return o;
    throw Error("internal: option --" + name + " not declared");
}

bool Parser::isOption(const std::string& nameOrAssignment) const {
    const std::string name = nameOrAssignment.substr(0, nameOrAssignment.find('='));
    for (const auto& o : opts_)
        if (o.name == name) return true;
    return false;
}

bool Parser::parse(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg.size() == 2)
            throw Error("unexpected argument '" + arg + "' (options start with --; see --help)");
        std::string name = arg.substr(2), value;
        bool inlineValue = false;
        if (auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
            inlineValue = true;
        }
        const Opt* opt = nullptr;
        for (const auto& o : opts_)
            if (o.name == name) opt = &o;
        if (!opt) throw Error("--" + name + ": unknown option (see --help)");
        if (opt->isFlag) {
            if (inlineValue) throw Error("--" + name + ": takes no value");
            flags_.insert(name);
        } else {
            if (!inlineValue) {
                if (i + 1 >= argc) throw Error("--" + name + ": missing value " + opt->metavar);
                value = argv[++i];
                // "--model --width 320": the next option is not a value.
                if (value.rfind("--", 0) == 0 && value.size() > 2 && isOption(value.substr(2)))
                    throw Error("--" + name + ": missing value " + opt->metavar + " (got the option " + value + ")");
            }
            values_[name] = value;
        }
    }
    if (isSet("help")) {
        std::fputs(helpText().c_str(), stdout);
        return false;
    }
    return true;
}

bool Parser::declares(const std::string& name) const {
    for (const auto& o : opts_)
        if (o.name == name) return true;
    return false;
}

bool Parser::given(const std::string& name) const { return values_.count(name) != 0 || flags_.count(name) != 0; }

bool Parser::isSet(const std::string& name) const {
    find(name);
    return flags_.count(name) != 0;
}

std::string Parser::str(const std::string& name) const {
    const Opt& o = find(name);
    auto it = values_.find(name);
    return it != values_.end() ? it->second : o.def;
}

int64_t Parser::integer(const std::string& name, int64_t lo, int64_t hi) const {
    std::string s = str(name);
    auto fail = [&] {
        throw Error("--" + name + ": must be a whole number between " + std::to_string(lo) + " and " +
                    std::to_string(hi) + " (got " + (s.empty() ? "nothing" : s) + ")");
    };
    if (s.empty()) fail();
    size_t pos = 0;
    long long v = 0;
    try {
        v = std::stoll(s, &pos, 10);
    } catch (const std::exception&) {
        fail();
    }
    if (pos != s.size() || v < lo || v > hi) fail();
    return v;
}

double Parser::real(const std::string& name, double lo, double hi) const {
    std::string s = str(name);
    auto fail = [&] {
        std::ostringstream m;
        m << "--" << name << ": must be a number between " << lo << " and " << hi << " (got "
          << (s.empty() ? "nothing" : s) << ")";
        throw Error(m.str());
    };
    size_t pos = 0;
    double v = 0;
    try {
        v = std::stod(s, &pos);
    } catch (const std::exception&) {
        fail();
    }
    if (pos != s.size() || !std::isfinite(v) || v < lo || v > hi) fail();
    return v;
}

glm::vec3 Parser::vec3(const std::string& name) const {
    std::string s = str(name);
    glm::vec3 v;
    std::istringstream in(s);
    char c1 = 0, c2 = 0;
    std::string rest;
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || (in >> rest) ||
        !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw Error("--" + name + ": expected three finite numbers x,y,z (got " + (s.empty() ? "nothing" : s) + ")");
    return v;
}

std::string Parser::helpText() const {
    std::ostringstream out;
    out << "Usage: " << program_ << " " << usage_ << "\n\n" << summary_ << "\n";
    std::string section = "\x01";
    for (const auto& o : opts_) {
        if (o.section != section) {
            section = o.section;
            out << "\n" << (section.empty() ? "Options" : section) << ":\n";
        }
        std::string left = "  --" + o.name + (o.isFlag ? "" : " " + o.metavar);
        out << left;
        if (left.size() < 28) out << std::string(28 - left.size(), ' ');
        else out << "\n" << std::string(28, ' ');
        out << o.help;
        if (!o.isFlag && !o.def.empty()) out << " (default: " << o.def << ")";
        out << "\n";
    }
    return out.str();
}

namespace {
double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressLine::ProgressLine(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), tty_(::isatty(2) != 0), start_(nowSeconds()) {}

void ProgressLine::operator()(float fraction) {
    if (!enabled_ || nowSeconds() - start_ < 0.5) return;
    int pct = int(std::lround(std::fmin(std::fmax(fraction, 0.0f), 1.0f) * 100.0f));
    int step = tty_ ? 1 : 25;
    if (pct / step == lastShown_ / step && pct != 100) return;
    if (pct == lastShown_) return;
    lastShown_ = pct;
    if (tty_) std::fprintf(stderr, "\r%s: %3d%%%s", label_.c_str(), pct, pct == 100 ? "\n" : "");
    else std::fprintf(stderr, "%s: %d%%\n", label_.c_str(), pct);
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peakRssMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

int run(const char* program, const std::function<int()>& body) {
    try {
        return body();
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return e.exitCode();
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "%s: out of memory\n", program);
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
        return 70;
    }
}

}  // namespace vedute::cli
