// JSON numbers too large for a double are malformed input with the file
// named, not an internal error.
#include "test_support.hpp"

#include "render/camera_path_file.hpp"
#include "render/style_file.hpp"

using namespace vedute;

TEST(JsonInput, NumberOverflowIsAOneLineErrorNamingTheFile) {
    std::string msg = test::errorOf([] { render::parseStyle(R"({"name": "x", "fog": {"start": 1e400}})", "big.json"); });
    EXPECT_EQ(msg.rfind("big.json: malformed JSON:", 0), 0u) << msg;
    msg = test::errorOf([] {
        render::parseCameraPath(R"({"vedute_camera_path": 1, "keyframes": [{"time": 1e400}]})", "path.json");
    });
    EXPECT_EQ(msg.rfind("path.json: malformed JSON:", 0), 0u) << msg;
}
