// JSON a recursive parser cannot take is malformed input with the file named,
// not an internal error or a crash: numbers too large for a double, and
// nesting deep enough to overflow the stack (json_checks::checkJsonDepth,
// run before every JSON parse).
#include "test_support.hpp"

#include "core/json_checks.hpp"
#include "render/camera_path_file.hpp"
#include "render/style_file.hpp"

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace vedute;
using vedute::json_checks::checkJsonDepth;
using vedute::json_checks::findJsonDepthExcess;
using vedute::json_checks::kMaxJsonDepth;

namespace {

constexpr size_t kNone = std::string_view::npos;

std::string nested(size_t depth, const std::string& inner = "0") {
    return std::string(depth, '[') + inner + std::string(depth, ']');
}

// The exit code of the vedute::Error f throws (-1 when none).
template <class F>
int exitCodeOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.exitCode();
    }
    return -1;
}

// A file in a per-test temporary folder, removed with it.
class TempFile {
public:
    TempFile(const std::string& name, const std::string& text) {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               ("vedute_json_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
        path_ = (dir_ / name).string();
        std::ofstream(path_, std::ios::binary) << text;
    }
    ~TempFile() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    const std::string& path() const { return path_; }

private:
    std::filesystem::path dir_;
    std::string path_;
};

void expectNestedError(const std::string& msg, const std::string& file) {
    EXPECT_EQ(msg.rfind(file + ": JSON nested deeper than 512 levels", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

}  // namespace

TEST(JsonInput, NumberOverflowIsAOneLineErrorNamingTheFile) {
    std::string msg = test::errorOf([] { render::parseStyle(R"({"name": "x", "fog": {"start": 1e400}})", "big.json"); });
    EXPECT_EQ(msg.rfind("big.json: malformed JSON:", 0), 0u) << msg;
    msg = test::errorOf([] {
        render::parseCameraPath(R"({"vedute_camera_path": 1, "keyframes": [{"time": 1e400}]})", "path.json");
    });
    EXPECT_EQ(msg.rfind("path.json: malformed JSON:", 0), 0u) << msg;
}

TEST(JsonDepth, CountsArraysAndObjectsUpToTheLimit) {
    EXPECT_EQ(findJsonDepthExcess(nested(512)), kNone);
    EXPECT_EQ(findJsonDepthExcess(nested(513)), 512u);  // the bracket that opens level 513
    EXPECT_EQ(findJsonDepthExcess(nested(30), 30), kNone);
    EXPECT_EQ(findJsonDepthExcess(nested(30), 29), 29u);
    EXPECT_EQ(findJsonDepthExcess(R"({"a": {"b": [{}]}})", 4), kNone);
    EXPECT_EQ(findJsonDepthExcess(R"({"a": {"b": [{}]}})", 3), 13u);
    EXPECT_EQ(findJsonDepthExcess("", 0), kNone);
    EXPECT_EQ(findJsonDepthExcess("1", 0), kNone);
    EXPECT_EQ(findJsonDepthExcess("[]", 0), 0u);
}

TEST(JsonDepth, BracketsInsideStringsDoNotCount) {
    EXPECT_EQ(findJsonDepthExcess(R"(["[[[[{{{{", "]]]]", {"k[{": "[[["}])", 2), kNone);
    // Escaped quotes do not end the string; an escaped backslash does not escape the quote after it.
    EXPECT_EQ(findJsonDepthExcess(R"(["a\"[[[[", "\\", "\\\"[[["])", 1), kNone);
    EXPECT_EQ(findJsonDepthExcess(R"(["a\"", [[1]]])", 2), 9u);
    EXPECT_EQ(findJsonDepthExcess(R"(["\\", [[1]]])", 2), 8u);
    EXPECT_EQ(findJsonDepthExcess(R"(["\u005b[[", 0])", 1), kNone);
}

TEST(JsonDepth, EachValueOfASequenceStartsAtDepthZero) {
    const std::string line = R"({"type": "CityJSONFeature", "a": [[[1]]]})";
    EXPECT_EQ(findJsonDepthExcess(line + "\n" + line + "\n" + line + "\n", 4), kNone);
    // Unmatched closers are the parser's to report; they do not hide later nesting.
    EXPECT_EQ(findJsonDepthExcess("]]][[", 2), kNone);
    EXPECT_EQ(findJsonDepthExcess("]]][[[", 2), 5u);
}

TEST(JsonDepth, ErrorNamesFileLevelsAndPlaceOnOneLine) {
    EXPECT_NO_THROW(checkJsonDepth(nested(512), "ok.json"));
    std::string msg = test::errorOf([] { checkJsonDepth("[\n  [[", "f.json", 2); });
    EXPECT_EQ(msg, "f.json: JSON nested deeper than 2 levels (line 2, column 4)");
    msg = test::errorOf([] { checkJsonDepth("[[[", "m.glb", 2, "GLB JSON chunk"); });
    EXPECT_EQ(msg, "m.glb: JSON nested deeper than 2 levels (GLB JSON chunk, line 1, column 3)");
    EXPECT_EQ(exitCodeOf([] { checkJsonDepth(nested(600), "f.json"); }), kExitUsage);
}

TEST(JsonDepth, ScansAMillionLevelsQuickly) {
    const std::string deep(1'000'000, '[');
    EXPECT_EQ(findJsonDepthExcess(deep), size_t(kMaxJsonDepth));
    EXPECT_EQ(findJsonDepthExcess(deep, 2'000'000), kNone);
}

TEST(JsonDepth, DeeplyNestedStyleIsAOneLineError) {
    const std::string text = R"({"name": "x", "fog": )" + nested(15'000) + "}";
    expectNestedError(test::errorOf([&] { render::parseStyle(text, "deep.json"); }), "deep.json");
    TempFile f("deep_style.json", text);
    expectNestedError(test::errorOf([&] { render::loadStyle(f.path()); }), f.path());
    EXPECT_EQ(exitCodeOf([&] { render::loadStyle(f.path()); }), kExitUsage);
    // An edges section nested that deep fails the same way (it is part of the style's text).
    const std::string edges = R"({"name": "x", "edges": {"classes": )" + nested(600) + "}}";
    expectNestedError(test::errorOf([&] { render::parseStyle(edges, "edges.json"); }), "edges.json");
}

TEST(JsonDepth, DeeplyNestedCameraPathIsAOneLineError) {
    const std::string text = R"({"vedute_camera_path": 1, "keyframes": [{"time": 0, "extra": )" + nested(15'000) + "}]}";
    expectNestedError(test::errorOf([&] { render::parseCameraPath(text, "deep_path.json"); }), "deep_path.json");
    TempFile f("deep_path.json", text);
    expectNestedError(test::errorOf([&] { render::loadCameraPath(f.path()); }), f.path());
}

TEST(JsonDepth, BracketsInStylesStringsStillLoad) {
    const std::string brackets(2'000, '[');
    const render::Style s = render::parseStyle(R"({"name": "x[{", "description": ")" + brackets + R"(\"]"})", "ok.json");
    EXPECT_EQ(s.name, "x[{");
    const render::CameraPath p = render::parseCameraPath(
        R"({"vedute_camera_path": 1, "description": "\\)" + brackets + R"(", "keyframes": [{"time": 0, "position": [0, 0, 10], "target": [0, 0, 0], "fov": 60}]})",
        "ok_path.json");
    EXPECT_EQ(p.keyframes.size(), 1u);
}
