#include "common/work_manifest.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vedute::cli {

namespace {

constexpr const char* kManifestDir = ".vedute-manifest";
constexpr const char* kTmpMarker = ".vedute-tmp-";
constexpr const char* kRecordMagic = "vedute-manifest-record 1";

[[noreturn]] void outputError(const std::string& path, const std::string& reason) {
    throw Error(path + ": " + reason, kExitOutput);
}

std::string hex(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

// This host's name with '.' and '-' replaced, so a temporary's name splits
// back into host and process id.
std::string hostTag() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return "host";
    std::string h(buf);
    for (char& c : h)
        if (c == '.' || c == '-' || c == '/') c = '_';
    return h.empty() ? "host" : h;
}

std::string tmpSuffix() { return kTmpMarker + hostTag() + "-" + std::to_string(getpid()); }

// ".NAME.vedute-tmp-HOST-PID.EXT" beside `path` (NAME.EXT).
std::string tmpPathFor(const std::string& path) {
    const fs::path p(path);
    return (p.parent_path() / ("." + p.stem().string() + tmpSuffix() + p.extension().string())).string();
}

void fsyncPath(const std::string& path, bool directory) {
    const int fd = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
    if (fd < 0) outputError(path, std::string("cannot open to sync (") + std::strerror(errno) + ")");
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0 && err != EINVAL) outputError(path, std::string("cannot sync (") + std::strerror(err) + ")");
}

void renameOver(const std::string& from, const std::string& to) {
    if (std::rename(from.c_str(), to.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(from.c_str());
        outputError(to, "cannot be written (" + reason + ")");
    }
}

// Writes `text` to `path` through a synced temporary and a rename.
void writeTextAtomically(const std::string& path, const std::string& text) {
    const std::string tmp = tmpPathFor(path);
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        if (!f) {
            std::remove(tmp.c_str());
            outputError(path, "cannot be written");
        }
    }
    fsyncPath(tmp, false);
    renameOver(tmp, path);
    fsyncPath(fs::path(path).parent_path().string(), true);
}

std::string escapeItem(const std::string& item) {
    std::string out;
    for (char c : item) {
        if (c == '%') out += "%25";
        else if (c == '/') out += "%2F";
        else out += c;
    }
    return out;
}

struct Record {
    uint64_t job = 0, size = 0, checksum = 0;
};

bool readRecord(const std::string& path, Record& r) {
    std::ifstream f(path);
    std::string magic, key;
    if (!std::getline(f, magic) || magic != kRecordMagic) return false;
    std::string job, size, sum;
    if (!(f >> key >> job) || key != "job") return false;
    if (!(f >> key >> size) || key != "size") return false;
    if (!(f >> key >> sum) || key != "fnv1a64") return false;
    try {
        r.job = std::stoull(job, nullptr, 16);
        r.size = std::stoull(size);
        r.checksum = std::stoull(sum, nullptr, 16);
    } catch (const std::exception&) {
        return false;
    }
    return true;
}

// A temporary name's host and process id ("...vedute-tmp-HOST-PID[.EXT]").
bool tmpOwner(const std::string& name, std::string& host, long& pid) {
    const auto at = name.find(kTmpMarker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) return false;
    const std::string rest = name.substr(at + std::strlen(kTmpMarker));
    const auto dash = rest.find('-');
    if (dash == std::string::npos) return false;
    host = rest.substr(0, dash);
    pid = std::strtol(rest.c_str() + dash + 1, nullptr, 10);
    return pid > 0;
}

// Left by a killed process: this host's and not a running process's (our
// own id counts as dead: a restarted container gets the same id again), or
// another host's and an hour old.
bool staleTemporary(const fs::directory_entry& e) {
    std::string host;
    long pid = 0;
    if (!e.is_regular_file() || !tmpOwner(e.path().filename().string(), host, pid)) return false;
    if (host == hostTag())
        return pid == long(getpid()) || (::kill(pid_t(pid), 0) != 0 && errno == ESRCH);
    std::error_code ec;
    const auto age = fs::file_time_type::clock::now() - fs::last_write_time(e.path(), ec);
    return !ec && age > std::chrono::hours(1);
}

int removeStaleIn(const std::string& dir) {
    int removed = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (staleTemporary(e) && fs::remove(e.path(), ec)) ++removed;
    return removed;
}

}  // namespace

uint64_t fnv1a64(const void* data, size_t size, uint64_t h) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

uint64_t fnv1a64(const std::string& s) { return fnv1a64(s.data(), s.size()); }

uint64_t fileChecksum(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path + ": cannot be read", kExitOutput);
    std::vector<char> buf(1 << 20);
    uint64_t h = kFnv1aOffset;
    while (f) {
        f.read(buf.data(), std::streamsize(buf.size()));
        h = fnv1a64(buf.data(), size_t(f.gcount()), h);
    }
    if (f.bad()) throw Error(path + ": cannot be read", kExitOutput);
    return h;
}

WorkManifest::WorkManifest(std::string folder, std::string jobKey)
    : folder_(folder.empty() ? "." : std::move(folder)), jobKey_(std::move(jobKey)), jobHash_(fnv1a64(jobKey_)) {
    const std::string dir = manifestFolder(folder_);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) outputError(folder_, "cannot create the output folder (" + ec.message() + ")");
    if (::access(dir.c_str(), W_OK) != 0 || ::access(folder_.c_str(), W_OK) != 0)
        outputError(folder_, std::string("the output folder is not writable (") + std::strerror(errno) + ")");
}

std::string WorkManifest::manifestFolder(const std::string& folder) {
    return (fs::path(folder.empty() ? "." : folder) / kManifestDir).string();
}

std::string WorkManifest::pathOf(const std::string& item) const { return (fs::path(folder_) / item).string(); }

std::string WorkManifest::recordPath(const std::string& item) const {
    return (fs::path(manifestFolder(folder_)) / (escapeItem(item) + ".rec")).string();
}

bool WorkManifest::complete(const std::string& item) const {
    Record r;
    if (!readRecord(recordPath(item), r) || r.job != jobHash_) return false;
    std::error_code ec;
    const auto size = fs::file_size(pathOf(item), ec);
    if (ec || size != r.size) return false;
    try {
        return fileChecksum(pathOf(item)) == r.checksum;
    } catch (const Error&) {
        return false;
    }
}

void WorkManifest::writeAtomically(const std::string& item,
                                   const std::function<void(const std::string& tmpPath)>& write) {
    const std::string path = pathOf(item);
    const std::string tmp = tmpPathFor(path);
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);  // items may lie in subfolders
    if (ec) outputError(path, "cannot create its folder (" + ec.message() + ")");
    try {
        write(tmp);
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    const auto size = fs::file_size(tmp, ec);
    if (ec) outputError(path, "the writer left no file (" + ec.message() + ")");
    const uint64_t sum = fileChecksum(tmp);
    fsyncPath(tmp, false);
    std::remove(recordPath(item).c_str());  // no record may vouch for the item while it changes
    renameOver(tmp, path);
    fsyncPath(fs::path(path).parent_path().string(), true);
    std::ostringstream rec;
    rec << kRecordMagic << "\njob " << hex(jobHash_) << "\nsize " << size << "\nfnv1a64 " << hex(sum) << "\n";
    writeTextAtomically(recordPath(item), rec.str());
}

int WorkManifest::cleanStaleTemporaries() const {
    return removeStaleIn(folder_) + removeStaleIn(manifestFolder(folder_));
}

void WorkManifest::writeJob(const std::string& json) const {
    writeTextAtomically((fs::path(manifestFolder(folder_)) / "job.json").string(), json);
}

std::string WorkManifest::readJob(const std::string& folder) {
    const std::string path = (fs::path(manifestFolder(folder)) / "job.json").string();
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(folder + ": no job here (" + path + " is missing): not an output folder of vedute-capture",
                        kExitUsage);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace vedute::cli
