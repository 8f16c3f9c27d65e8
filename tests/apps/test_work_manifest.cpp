// The work manifest (apps/common/work_manifest.hpp): an item is complete
// only when its bytes match a record made under the same job key; writing
// is atomic, so a process killed mid-write leaves nothing that counts as
// complete; several processes write into one folder at once.
#include "common/work_manifest.hpp"
#include "app_run.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using vedute::cli::WorkManifest;
using vedute::test::TempDir;

void writeText(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
}

std::string readText(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

// Files in `dir` (not the manifest folder) whose names start with '.'.
int hiddenFiles(const std::string& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename().string()[0] == '.') ++n;
    return n;
}

TEST(WorkManifest, Fnv1aMatchesPublishedValues) {
    EXPECT_EQ(vedute::cli::fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(vedute::cli::fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(vedute::cli::fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(WorkManifest, AnItemIsCompleteOnlyWithItsRecordAndBytes) {
    TempDir dir("vedute_manifest_");
    WorkManifest m(dir / "out", "job A");
    EXPECT_FALSE(m.complete("f_001.png"));
    m.writeAtomically("f_001.png", [](const std::string& tmp) { writeText(tmp, "pixels of frame one"); });
    EXPECT_EQ(readText(dir / "out/f_001.png"), "pixels of frame one");
    EXPECT_TRUE(m.complete("f_001.png"));
    EXPECT_TRUE(WorkManifest(dir / "out", "job A").complete("f_001.png"));  // another process, same job
    EXPECT_FALSE(WorkManifest(dir / "out", "job B").complete("f_001.png"));  // other options: other pixels
    EXPECT_EQ(hiddenFiles(dir / "out"), 0);                                   // no temporary left
}

TEST(WorkManifest, ATamperedTruncatedOrUnrecordedFileIsNotComplete) {
    TempDir dir("vedute_manifest_");
    WorkManifest m(dir / "out", "job");
    auto write = [&](const std::string& item) {
        m.writeAtomically(item, [](const std::string& tmp) { writeText(tmp, "0123456789abcdef"); });
        ASSERT_TRUE(m.complete(item));
    };
    write("tampered.bin");
    writeText(dir / "out/tampered.bin", "0123456789abcdeX");  // same size, one byte changed
    EXPECT_FALSE(m.complete("tampered.bin"));
    write("truncated.bin");
    fs::resize_file(dir / "out/truncated.bin", 8);
    EXPECT_FALSE(m.complete("truncated.bin"));
    write("removed.bin");
    fs::remove(dir / "out/removed.bin");
    EXPECT_FALSE(m.complete("removed.bin"));
    writeText(dir / "out/unrecorded.bin", "0123456789abcdef");  // right bytes, no record
    EXPECT_FALSE(m.complete("unrecorded.bin"));
    write("record_damaged.bin");
    for (const auto& e : fs::directory_iterator(WorkManifest::manifestFolder(dir / "out")))
        if (e.path().filename().string().rfind("record_damaged", 0) == 0) writeText(e.path().string(), "garbage");
    EXPECT_FALSE(m.complete("record_damaged.bin"));
    // Rewriting an item makes it complete again.
    write("tampered.bin");
}

TEST(WorkManifest, TheWriterGetsAHiddenTemporaryWithTheItemsExtension) {
    TempDir dir("vedute_manifest_");
    WorkManifest m(dir / "out", "job");
    std::string seen;
    m.writeAtomically("tiles/r0_c1.tif", [&](const std::string& tmp) {
        seen = tmp;
        EXPECT_FALSE(fs::exists(dir / "out/tiles/r0_c1.tif"));
        writeText(tmp, "tile");
    });
    const fs::path p(seen);
    EXPECT_EQ(p.parent_path(), fs::path(dir / "out/tiles"));
    EXPECT_EQ(p.extension(), ".tif");
    EXPECT_EQ(p.filename().string()[0], '.');
    EXPECT_TRUE(m.complete("tiles/r0_c1.tif"));
    EXPECT_FALSE(m.complete("tiles%2Fr0_c1.tif"));  // escaped record names do not collide
}

TEST(WorkManifest, AFailingWriterLeavesNothing) {
    TempDir dir("vedute_manifest_");
    WorkManifest m(dir / "out", "job");
    EXPECT_THROW(m.writeAtomically("f.png",
                                   [](const std::string& tmp) {
                                       writeText(tmp, "half");
                                       throw vedute::Error("disk full");
                                   }),
                 vedute::Error);
    EXPECT_FALSE(fs::exists(dir / "out/f.png"));
    EXPECT_EQ(hiddenFiles(dir / "out"), 0);
    EXPECT_FALSE(m.complete("f.png"));
}

TEST(WorkManifest, AProcessKilledMidWriteLeavesOnlyATemporaryThatIsCleanedUp) {
    TempDir dir("vedute_manifest_");
    WorkManifest m(dir / "out", "job");
    m.writeAtomically("done.png", [](const std::string& tmp) { writeText(tmp, "finished"); });
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        m.writeAtomically("killed.png", [](const std::string& tmp) {
            writeText(tmp, "half a fr");
            _exit(9);  // as if killed mid-write
        });
        _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_EQ(WEXITSTATUS(status), 9);
    EXPECT_FALSE(fs::exists(dir / "out/killed.png"));
    EXPECT_EQ(hiddenFiles(dir / "out"), 1);  // the child's temporary
    EXPECT_FALSE(m.complete("killed.png"));
    EXPECT_EQ(m.cleanStaleTemporaries(), 1);
    EXPECT_EQ(hiddenFiles(dir / "out"), 0);
    EXPECT_TRUE(m.complete("done.png"));
}

TEST(WorkManifest, ProcessesWritingIntoOneFolderAtOnceAllComplete) {
    TempDir dir("vedute_manifest_");
    const std::string out = dir / "out";
    constexpr int kProcesses = 4, kItems = 40;
    std::vector<pid_t> children;
    for (int p = 0; p < kProcesses; ++p) {
        const pid_t c = fork();
        ASSERT_GE(c, 0);
        if (c == 0) {
            WorkManifest m(out, "job");  // every process makes the folder too
            m.writeJob("{\"kind\": \"test\"}");
            for (int i = p; i < kItems; i += kProcesses)
                m.writeAtomically("item_" + std::to_string(i) + ".bin", [&](const std::string& tmp) {
                    writeText(tmp, std::string(size_t(1000 + i), char('a' + i % 26)));
                });
            _exit(0);
        }
        children.push_back(c);
    }
    for (pid_t c : children) {
        int status = 0;
        ASSERT_EQ(waitpid(c, &status, 0), c);
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    WorkManifest m(out, "job");
    for (int i = 0; i < kItems; ++i) EXPECT_TRUE(m.complete("item_" + std::to_string(i) + ".bin")) << i;
    EXPECT_EQ(WorkManifest::readJob(out), "{\"kind\": \"test\"}");
    EXPECT_EQ(hiddenFiles(out), 0);
}

TEST(WorkManifest, AnUnusableFolderIsAnOutputError) {
    TempDir dir("vedute_manifest_");
    writeText(dir / "file", "not a folder");
    try {
        WorkManifest m(dir / "file/frames", "job");
        FAIL() << "no error";
    } catch (const vedute::Error& e) {
        EXPECT_EQ(e.exitCode(), vedute::kExitOutput);
        EXPECT_NE(std::string(e.what()).find("file/frames: cannot create the output folder"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(WorkManifest::readJob(dir / "nothing"), vedute::Error);
}

}  // namespace
