// JSON numbers too large for a double are malformed input with the file
// named, not an internal error.
#include "test_support.hpp"

#include "io/camera_path_io.hpp"
#include "io/style_loader.hpp"

using namespace vedute;

TEST(JsonInput, NumberOverflowIsAOneLineErrorNamingTheFile) {
    std::string msg = test::errorOf([] { io::parseStyle(R"({"name": "x", "fog": {"start": 1e400}})", "big.json"); });
    EXPECT_EQ(msg.rfind("big.json: malformed JSON:", 0), 0u) << msg;
    msg = test::errorOf([] {
        io::parseCameraPath(R"({"vedute_camera_path": 1, "keyframes": [{"time": 1e400}]})", "path.json");
    });
    EXPECT_EQ(msg.rfind("path.json: malformed JSON:", 0), 0u) << msg;
}
