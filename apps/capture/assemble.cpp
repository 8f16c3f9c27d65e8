#include "assemble.hpp"

#include "poster_tiles.hpp"
#include "sequence_options.hpp"
#include "video_encoder.hpp"

#include "common/work_manifest.hpp"

#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;

namespace vedute::capture {

namespace {

// "a, b, c and 7 more": the first few of a long list.
std::string someOf(const std::vector<std::string>& names, size_t shown = 8) {
    std::string s;
    for (size_t i = 0; i < names.size() && i < shown; ++i) s += (i ? ", " : "") + names[i];
    if (names.size() > shown) s += " and " + std::to_string(names.size() - shown) + " more";
    return s;
}

template <typename T>
T field(const nlohmann::json& job, const char* name, const std::string& dir) {
    if (!job.contains(name)) throw Error(dir + ": job.json: /" + std::string(name) + ": missing", kExitUsage);
    try {
        return job.at(name).get<T>();
    } catch (const nlohmann::json::exception&) {
        throw Error(dir + ": job.json: /" + std::string(name) + ": wrong type", kExitUsage);
    }
}

// Encodes a sharded sequence's frames once all of them are complete.
int assembleSequence(const std::string& dir, const nlohmann::json& job, const std::string& out, bool quiet) {
    if (out.empty()) throw Error("--assemble: a sequence needs --out FILE (a .mp4 or .webm video)", kExitUsage);
    if (!isVideoPath(out))
        throw Error("--out: --assemble of a sequence encodes a .mp4 or .webm video (got " + out + ")", kExitUsage);
    checkVideoOutput(out);
    const auto pattern = field<std::string>(job, "pattern", dir);
    const auto first = field<int64_t>(job, "first", dir), end = field<int64_t>(job, "end", dir);
    const auto fps = field<double>(job, "fps", dir);
    checkFramePattern(pattern);
    const cli::WorkManifest manifest(dir, field<std::string>(job, "job_key", dir));
    std::vector<std::string> missing;
    for (int64_t k = first; k < end; ++k)
        if (!manifest.complete(frameName(pattern, k))) missing.push_back(frameName(pattern, k));
    if (!missing.empty())
        throw Error(dir + ": " + std::to_string(missing.size()) + " of " + std::to_string(end - first) +
                        " frames missing or incomplete (rerun their shards): " + someOf(missing),
                    kExitUsage);
    writeVideoAtomically(out, [&](const std::string& tmp) {
        encodeImageSequence((fs::path(dir) / pattern).string(), first, end - first, fps, tmp);
    });
    if (!quiet) std::printf("vedute-capture: %lld frames of %s encoded -> %s\n", (long long)(end - first), dir.c_str(),
                            out.c_str());
    return 0;
}

}  // namespace

int assemble(const std::string& dir, const std::string& out, bool quiet) {
    nlohmann::json job;
    const std::string jobText = cli::WorkManifest::readJob(dir);
    try {
        job = nlohmann::json::parse(jobText);
    } catch (const nlohmann::json::exception&) {
        throw Error(dir + ": " + cli::WorkManifest::manifestFolder(dir) + "/job.json: not JSON", kExitUsage);
    }
    const auto kind = job.is_object() ? job.value("kind", std::string()) : std::string();
    if (kind == "sequence") return assembleSequence(dir, job, out, quiet);
    if (kind == "poster") {
        assemblePoster(dir, jobText, out, quiet);  // out empty: the poster's own --out
        return 0;
    }
    throw Error(dir + ": job.json: /kind: unknown job kind '" + kind + "'", kExitUsage);
}

}  // namespace vedute::capture
