// vedute-capture sequences as a user (or a scheduler) runs them: a camera
// path's frames, sharded across processes that run at once, resumed after a
// kill, encoded to video; and the one-line errors for bad input, with
// nothing written. Small frames (160 x 90, no MSAA, few buildings) keep
// lavapipe's time low; validation is on in every render.
#include "app_run.hpp"

#include "image/image_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace {

using vedute::test::CliResult;
using vedute::test::TempDir;

// 12 frames at 10 fps: keyframes at 0 and 1.1 s, the camera swinging
// round the city and coming down.
constexpr const char* kPath = R"({"vedute_camera_path": 1, "interpolation": "catmull_rom", "keyframes": [
  {"time": 0.0, "position": [-260, -320, 220], "target": [0, 0, 0], "fov": 40},
  {"time": 0.5, "position": [0, -380, 160], "target": [0, 0, 10], "fov": 45},
  {"time": 1.1, "position": [300, -200, 90], "target": [20, 0, 10], "fov": 50}]})";
constexpr int kFrames = 12;
const std::string kCity = "--buildings 40 --seed 3 --width 160 --height 90 --msaa 1 --validate --fps 10";

std::string writePath(const TempDir& dir) {
    const std::string p = dir / "fly.json";
    std::ofstream(p) << kPath;
    return p;
}

CliResult capture(const std::string& args, const std::string& env = "") {
    return vedute::test::runCommand(env + " " + VEDUTE_CAPTURE_EXE + " " + args);
}

std::string readBytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

std::string frame(const std::string& dir, int k) {
    char name[32];
    std::snprintf(name, sizeof name, "/f_%03d.png", k);
    return dir + name;
}

// Regular files in `dir` whose names start with '.' (temporaries).
int hiddenFiles(const std::string& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename().string()[0] == '.') ++n;
    return n;
}

size_t filesUnder(const std::string& dir) {
    size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (!e.is_directory()) ++n;
    return n;
}

// Renders all frames in one process into `dir`; fails the test otherwise.
void renderUnsharded(const std::string& path, const std::string& dir) {
    const CliResult r = capture(kCity + " --camera-path " + path + " --out " + dir + "/f_%03d.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("12 frame(s) rendered, 0 skipped"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("validation error"), std::string::npos) << r.output;
}

TEST(CaptureSequence, ThreeShardsAtOnceGiveTheFramesOfOneProcessByteForByte) {
    TempDir dir("vedute_seq_");
    const std::string path = writePath(dir);
    renderUnsharded(path, dir / "one");
    // Three processes at once, as a job array's tasks would run.
    std::string script;
    for (int i = 0; i < 3; ++i)
        script += "(" + std::string(VEDUTE_CAPTURE_EXE) + " " + kCity + " --camera-path " + path + " --out " +
                  (dir / "three") + "/f_%03d.png --shard " + std::to_string(i) + "/3 > " + (dir / "log") +
                  std::to_string(i) + " 2>&1; echo $? > " + (dir / "rc") + std::to_string(i) + ") & ";
    const CliResult all = vedute::test::runCommand(script + "wait");
    ASSERT_EQ(all.exitCode, 0) << all.output;
    for (int i = 0; i < 3; ++i) {
        const std::string log = readBytes(dir / ("log" + std::to_string(i)));
        EXPECT_EQ(readBytes(dir / ("rc" + std::to_string(i))), "0\n") << log;
        EXPECT_NE(log.find("4 frame(s) rendered, 0 skipped (already complete), shard " + std::to_string(i) +
                           "/3: 4 of 12"),
                  std::string::npos)
            << log;
    }
    for (int k = 0; k < kFrames; ++k) {
        const std::string a = readBytes(frame(dir / "one", k)), b = readBytes(frame(dir / "three", k));
        ASSERT_FALSE(a.empty()) << k;
        EXPECT_TRUE(a == b) << "frame " << k << " differs between one process and three shards";
    }
    EXPECT_FALSE(fs::exists(frame(dir / "three", kFrames)));
    EXPECT_EQ(hiddenFiles(dir / "three"), 0);
    // The camera moves: the first and last frames differ, and neither is blank.
    const auto first = vedute::image::readImage8(frame(dir / "one", 0));
    const auto last = vedute::image::readImage8(frame(dir / "one", kFrames - 1));
    EXPECT_EQ(first.width, 160u);
    EXPECT_NE(first.rgb, last.rgb);
    EXPECT_NE(std::count(first.rgb.begin(), first.rgb.end(), first.rgb[0]), std::ptrdiff_t(first.rgb.size()));
}

TEST(CaptureSequence, FrameZeroIsTheStillAtTheFirstKeyframe) {
    TempDir dir("vedute_seq_");
    const std::string path = writePath(dir);
    CliResult r = capture(kCity + " --camera-path " + path + " --frames 0:1 --out " + (dir / "f_%03d.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = capture(kCity + " --eye -260,-320,220 --target 0,0,0 --fov 40 --out " + (dir / "still.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string still = readBytes(dir / "still.png");
    ASSERT_FALSE(still.empty());
    EXPECT_TRUE(readBytes(dir / "f_000.png") == still);
    EXPECT_FALSE(fs::exists(dir / "f_001.png"));  // --frames 0:1 is frame 0 alone
}

struct FileId {
    ino_t inode;
    struct timespec mtime;
};

FileId idOf(const std::string& path) {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
    return {st.st_ino, st.st_mtim};
}

TEST(CaptureSequence, AShardKilledMidWriteResumesWithoutRedoingFinishedFrames) {
    TempDir dir("vedute_seq_");
    const std::string path = writePath(dir);
    renderUnsharded(path, dir / "reference");
    const std::string out = dir / "resumed";
    const std::string args = kCity + " --camera-path " + path + " --out " + out + "/f_%03d.png --shard 1/2";
    // The test hook kills the process (SIGKILL) while it writes its third frame.
    CliResult r = capture(args, "VEDUTE_TEST_KILL_AFTER_FRAMES=2");
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(frame(out, 1)) && fs::exists(frame(out, 3)));
    EXPECT_FALSE(fs::exists(frame(out, 5)));  // being written when killed: only its temporary
    EXPECT_EQ(hiddenFiles(out), 1);
    const FileId before1 = idOf(frame(out, 1)), before3 = idOf(frame(out, 3));

    r = capture(args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("4 frame(s) rendered, 2 skipped (already complete), shard 1/2: 6 of 12"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("1 stale temporary file(s) removed"), std::string::npos) << r.output;
    EXPECT_EQ(hiddenFiles(out), 0);
    for (const auto& [k, before] : {std::pair{1, before1}, std::pair{3, before3}}) {
        const FileId after = idOf(frame(out, k));  // the same file, untouched
        EXPECT_EQ(after.inode, before.inode) << k;
        EXPECT_EQ(after.mtime.tv_sec, before.mtime.tv_sec) << k;
        EXPECT_EQ(after.mtime.tv_nsec, before.mtime.tv_nsec) << k;
    }
    for (int k = 0; k < kFrames; ++k) {
        EXPECT_EQ(fs::exists(frame(out, k)), k % 2 == 1) << k;
        if (k % 2 == 1) {
            EXPECT_TRUE(readBytes(frame(out, k)) == readBytes(frame(dir / "reference", k))) << k;
        }
    }
    // A finished shard rerun renders nothing and touches nothing.
    r = capture(args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("0 frame(s) rendered, 6 skipped (already complete)"), std::string::npos) << r.output;
    EXPECT_EQ(idOf(frame(out, 1)).inode, before1.inode);
    // Other options: other pixels, so nothing counts as complete.
    r = capture(args + " --style pencil --frames 0:4");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("2 frame(s) rendered, 0 skipped"), std::string::npos) << r.output;
}

// Runs `args` expecting a one-line error containing `message` and exit code
// `code`, with nothing written into `dir`.
void expectError(const TempDir& dir, const std::string& args, const std::string& message, int code,
                 const std::string& env = "") {
    const size_t filesBefore = filesUnder(dir / "");
    const CliResult r = capture(args, env);
    EXPECT_EQ(r.exitCode, code) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
    EXPECT_EQ(filesUnder(dir / ""), filesBefore) << args;
    EXPECT_FALSE(fs::exists(dir / "frames")) << args;
}

TEST(CaptureSequence, BadInputIsAOneLineErrorAndWritesNothing) {
    TempDir dir("vedute_seq_");
    const std::string path = writePath(dir);
    std::ofstream(dir / "file") << "not a folder";
    const std::string base = kCity + " --camera-path " + path + " --out " + (dir / "frames/f_%03d.png");
    expectError(dir, base + " --shard 3/2", "vedute-capture: --shard: the index must be below the count (got 3/2)", 1);
    expectError(dir, base + " --shard 1/0", "--shard: the shard count must be at least 1 (got 0)", 1);
    expectError(dir, base + " --shard x", "--shard: must be i/n", 1);
    expectError(dir, base, "SLURM_ARRAY_TASK_ID: the index must be below the count", 1,
                "SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_COUNT=2");
    expectError(dir, base, "JOB_COMPLETION_INDEX: set, but --shard-count N", 1, "JOB_COMPLETION_INDEX=1");
    expectError(dir, base + " --frames 5:2", "--frames: the range 5:2 is empty", 1);
    expectError(dir, base + " --frames 0:13", "--frames: 0:13 goes beyond the camera path's 12 frames", 1);
    expectError(dir, base + " --frames 4", "--frames: with --camera-path, a range a:b", 1);
    expectError(dir, kCity + " --camera-path " + path + " --out " + (dir / "frames/f.png"), "--out: no frame number", 1);
    expectError(dir, kCity + " --camera-path " + path + " --out " + (dir / "file/frames/f_%03d.png"),
                "cannot create the folder", 3);
    expectError(dir, kCity + " --camera-path " + path + " --out " + (dir / "city.mp4"), "ffmpeg: not found on PATH", 3,
                "PATH=/nonexistent");
    expectError(dir, kCity + " --camera-path " + path + " --shard 0/2 --out " + (dir / "city.mp4"),
                "--out: shards write numbered images", 1);
    expectError(dir, "--assemble " + (dir / "nothing") + " --out " + (dir / "city.mp4"), "no job here", 1);
}

bool haveFfmpeg() {
    if (std::system("ffmpeg -version > /dev/null 2>&1") == 0 && std::system("ffprobe -version > /dev/null 2>&1") == 0)
        return true;
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") ADD_FAILURE() << "CI=true: ffmpeg/ffprobe missing (scripts/install-deps.sh)";
    return false;
}

// The number of video frames ffprobe counts in `video`.
int videoFrames(const std::string& video) {
    const CliResult r = vedute::test::runCommand("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                                 "stream=nb_read_frames,width,height -of csv=p=0 " + video);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r.output.rfind("160,90,", 0) == 0 ? std::atoi(r.output.c_str() + 7) : -1;
}

TEST(CaptureSequence, EncodesMp4DirectlyAndAssemblesShardedFrames) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed: no video test";
    TempDir dir("vedute_seq_");
    const std::string path = writePath(dir);
    CliResult r = capture(kCity + " --camera-path " + path + " --out " + (dir / "direct.mp4"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(videoFrames(dir / "direct.mp4"), kFrames);
    EXPECT_EQ(hiddenFiles(dir / ""), 0);

    const std::string frames = kCity + " --camera-path " + path + " --out " + (dir / "frames/f_%03d.png");
    r = capture(frames + " --shard 0/2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Half the frames: --assemble names what is missing and writes no video.
    r = capture("--assemble " + (dir / "frames") + " --out " + (dir / "assembled.mp4"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("6 of 12 frames missing or incomplete (rerun their shards): f_001.png, f_003.png"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "assembled.mp4"));
    r = capture(frames, "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2");  // the other half, as Slurm's task 1
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("shard 1/2"), std::string::npos) << r.output;
    r = capture("--assemble " + (dir / "frames") + " --out " + (dir / "assembled.webm"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("12 frames of"), std::string::npos) << r.output;
    EXPECT_EQ(videoFrames(dir / "assembled.webm"), kFrames);
    EXPECT_EQ(hiddenFiles(dir / ""), 0);
}

// A sequence split by hand (--frames 0:5 here, 5:12 later, into one
// folder): --assemble encodes the union of the runs' ranges, not only the
// last run's.
TEST(CaptureSequence, RangesSplitByHandAssembleTogether) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed: no video test";
    TempDir dir("vedute_seq_");
    const std::string path = writePath(dir);
    const std::string frames = kCity + " --camera-path " + path + " --out " + (dir / "frames/f_%03d.png");
    for (const char* range : {"5:12", "0:5"}) {
        const CliResult r = capture(frames + " --frames " + range);
        ASSERT_EQ(r.exitCode, 0) << range << ": " << r.output;
    }
    const CliResult r = capture("--assemble " + (dir / "frames") + " --out " + (dir / "all.mp4"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(videoFrames(dir / "all.mp4"), kFrames);
}

}  // namespace
