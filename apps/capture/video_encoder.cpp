#include "video_encoder.hpp"

#include "core/error.hpp"

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vedute::capture {

namespace {

[[noreturn]] void outputError(const std::string& msg) { throw Error(msg, kExitOutput); }

std::string extensionOf(const std::string& path) {
    std::string e = fs::path(path).extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// The encoder's arguments after the input: codec by extension; sizes padded
// to even (what 4:2:0 chroma needs).
std::vector<std::string> outputArgs(const std::string& path) {
    std::vector<std::string> a = {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"};
    if (extensionOf(path) == ".webm")
        a.insert(a.end(), {"-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-f", "webm"});
    else
        a.insert(a.end(), {"-c:v", "libx264", "-preset", "medium", "-crf", "18", "-movflags", "+faststart", "-f", "mp4"});
    a.insert(a.end(), {"-y", path});
    return a;
}

// A temporary file for ffmpeg's messages, named after this process.
std::string logPathFor() {
    return (fs::temp_directory_path() / ("vedute-ffmpeg-" + std::to_string(getpid()) + ".log")).string();
}

// Starts ffmpeg with `args`; its stdin is `stdinFd` (closed here), its
// stdout /dev/null, its stderr the log file.
pid_t spawn(const std::vector<std::string>& args, int stdinFd, int parentEnd, const std::string& logPath) {
    std::string exe;
    try {
        exe = findFfmpeg();
    } catch (...) {
        if (stdinFd >= 0) ::close(stdinFd);
        throw;
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int logFd = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int devNull = ::open("/dev/null", O_RDWR);
        ::dup2(stdinFd >= 0 ? stdinFd : devNull, 0);
        ::dup2(devNull, 1);
        ::dup2(logFd >= 0 ? logFd : devNull, 2);
        if (parentEnd >= 0) ::close(parentEnd);
        ::execv(exe.c_str(), argv.data());
        _exit(127);
    }
    if (logFd >= 0) ::close(logFd);
    if (stdinFd >= 0) ::close(stdinFd);
    if (pid < 0) outputError(std::string("ffmpeg: cannot start (") + std::strerror(errno) + ")");
    return pid;
}

std::string lastLine(const std::string& path) {
    std::ifstream f(path);
    std::string line, last;
    while (std::getline(f, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    return last.empty() ? "no message" : last;
}

// Waits for ffmpeg; throws with its last message when it failed.
void waitFor(pid_t pid, const std::string& path, const std::string& logPath) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const std::string why = lastLine(logPath);
    std::remove(logPath.c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    std::remove(path.c_str());
    outputError(path + ": ffmpeg failed (" + why + ")");
}

}  // namespace

bool isVideoPath(const std::string& path) {
    const std::string e = extensionOf(path);
    return e == ".mp4" || e == ".webm";
}

std::string findFfmpeg() {
    const char* env = std::getenv("PATH");
    std::string dirs = env ? env : "";
    for (size_t start = 0; start <= dirs.size();) {
        size_t end = dirs.find(':', start);
        if (end == std::string::npos) end = dirs.size();
        const std::string dir = dirs.substr(start, end - start);
        const std::string exe = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
        if (::access(exe.c_str(), X_OK) == 0 && !fs::is_directory(exe)) return exe;
        start = end + 1;
    }
    outputError("ffmpeg: not found on PATH; .mp4 and .webm are encoded by Debian's ffmpeg program "
                "(apt-get install ffmpeg, or scripts/install-deps.sh)");
}

void checkVideoOutput(const std::string& path) {
    if (!isVideoPath(path)) outputError(path + ": a video is .mp4 or .webm");
    const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) outputError(path + ": cannot write: folder " + dir.string() + " does not exist");
    if (::access(dir.c_str(), W_OK) != 0) outputError(path + ": cannot write: " + std::strerror(errno));
    (void)findFfmpeg();
}

void writeVideoAtomically(const std::string& path, const std::function<void(const std::string& tmpPath)>& encode) {
    const fs::path p(path);
    const std::string tmp =
        (p.parent_path() / ("." + p.stem().string() + ".vedute-tmp-" + std::to_string(getpid()) + p.extension().string()))
            .string();
    try {
        encode(tmp);
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        outputError(path + ": cannot be written (" + why + ")");
    }
}

VideoEncoder::VideoEncoder(const std::string& path, uint32_t width, uint32_t height, double fps)
    : path_(path), logPath_(logPathFor()), width_(width), height_(height) {
    std::signal(SIGPIPE, SIG_IGN);  // ffmpeg dying shows as EPIPE, with its message, not as our death
    int fds[2];
    if (::pipe(fds) != 0) outputError(std::string("ffmpeg: cannot make a pipe (") + std::strerror(errno) + ")");
    std::vector<std::string> args = {"-hide_banner", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
                                     "-s", std::to_string(width) + "x" + std::to_string(height),
                                     "-r", number(fps), "-i", "pipe:0"};
    for (auto& a : outputArgs(path)) args.push_back(std::move(a));
    try {
        child_ = spawn(args, fds[0], fds[1], logPath_);
    } catch (...) {
        ::close(fds[1]);
        throw;
    }
    pipe_ = fds[1];
}

VideoEncoder::~VideoEncoder() {
    if (pipe_ >= 0) ::close(pipe_);
    if (child_ > 0) {
        ::kill(child_, SIGTERM);
        int status = 0;
        ::waitpid(child_, &status, 0);
        std::remove(path_.c_str());
        std::remove(logPath_.c_str());
    }
}

void VideoEncoder::addFrame(const image::Image8& frame) {
    if (frame.width != width_ || frame.height != height_) outputError(path_ + ": a frame of another size");
    const uint8_t* p = frame.rgb.data();
    size_t left = frame.rgb.size();
    while (left > 0) {
        const ssize_t n = ::write(pipe_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            finish();  // throws with ffmpeg's message
            outputError(path_ + ": ffmpeg stopped reading frames");
        }
        p += n;
        left -= size_t(n);
    }
}

void VideoEncoder::finish() {
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    const pid_t pid = child_;
    child_ = -1;
    if (pid > 0) waitFor(pid, path_, logPath_);
}

void encodeImageSequence(const std::string& pattern, int64_t first, int64_t count, double fps,
                         const std::string& path) {
    const std::string logPath = logPathFor();
    std::vector<std::string> args = {"-hide_banner", "-loglevel", "error", "-nostdin", "-f", "image2",
                                     "-framerate", number(fps), "-start_number", std::to_string(first),
                                     "-i", pattern, "-frames:v", std::to_string(count)};
    for (auto& a : outputArgs(path)) args.push_back(std::move(a));
    waitFor(spawn(args, -1, -1, logPath), path, logPath);
}

}  // namespace vedute::capture
