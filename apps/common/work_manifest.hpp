// Which items (frames, tiles) of a job in an output folder are complete, so
// that a preempted or rerun shard skips them, and writing an item so that a
// killed process never leaves one half-written.
//
// Records: one small text file per item in DIR/.vedute-manifest/ (the
// item's relative path with '%' and '/' escaped, plus ".rec"), holding the
// job key's hash, the item's size and its FNV-1a 64-bit checksum. One file
// per item, not one manifest per folder, because many shards write into one
// folder at once (on one machine or a shared file system): each record is
// written by the one shard that owns its item, through a temporary file and
// a rename, so no two processes ever rewrite the same file.
//
// Writing an item: the writer fills a temporary file in the item's own
// folder (".NAME.vedute-tmp-HOST-PID.EXT": hidden, and with the item's
// extension, since image writers choose the format by it); it is
// checksummed and fsynced, the old record is removed, the temporary is
// renamed over the item, then the record is written (temporary, fsync,
// rename). A process killed at any point leaves either a temporary file or
// an item without a valid record: complete() accepts neither, and the next
// run writes the item again. Temporaries of dead processes on this host are
// removed by cleanStaleTemporaries(); those of other hosts (a shared file
// system) once they are an hour old.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace vedute::cli {

// FNV-1a, 64-bit: `h` continues an earlier hash.
inline constexpr uint64_t kFnv1aOffset = 14695981039346656037ull;
uint64_t fnv1a64(const void* data, size_t size, uint64_t h = kFnv1aOffset);
uint64_t fnv1a64(const std::string& s);
// The checksum of a file's bytes; throws vedute::Error when it cannot be read.
uint64_t fileChecksum(const std::string& path);

class WorkManifest {
public:
    // `folder`: the output folder, created (with its parents) when missing.
    // `jobKey`: every input that changes the items' bytes, as a string the
    // caller builds (a record made under another key is not complete).
    // Throws vedute::Error (kExitOutput) when the folder cannot be created
    // or written.
    WorkManifest(std::string folder, std::string jobKey);

    const std::string& folder() const { return folder_; }
    const std::string& jobKey() const { return jobKey_; }

    // `item` (a path relative to the folder) exists and matches a record
    // made under this job key: same size, same checksum.
    bool complete(const std::string& item) const;

    // Writes `item` atomically: `write` fills the temporary file whose path
    // it is given (in the item's folder, with the item's extension); then
    // the item replaces the old one and its record is written. When `write`
    // throws, the temporary is removed and the exception passes on.
    void writeAtomically(const std::string& item, const std::function<void(const std::string& tmpPath)>& write);

    // Removes leftover temporaries of killed processes in the folder (not
    // its subfolders); returns how many.
    int cleanStaleTemporaries() const;

    // The job's description (JSON text the caller builds, e.g. "kind",
    // frame count, name pattern), as DIR/.vedute-manifest/job.json, written
    // atomically (every shard writes the same text). readJob throws
    // vedute::Error naming the folder when there is none.
    void writeJob(const std::string& json) const;
    static std::string readJob(const std::string& folder);

    // The path of `item` in the folder, and of the manifest folder.
    std::string pathOf(const std::string& item) const;
    static std::string manifestFolder(const std::string& folder);

private:
    std::string recordPath(const std::string& item) const;
    std::string folder_, jobKey_;
    uint64_t jobHash_;
};

}  // namespace vedute::cli
