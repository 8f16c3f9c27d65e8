// The option groups the apps share (apps/common): camera options made into
// the expected camera, render switches from flags, the same one-line errors
// and help lines in vedute-capture and vedute-bench.
#include "test_support.hpp"
#include "app_run.hpp"

#include "common/app_options.hpp"
#include "common/camera_options.hpp"
#include "common/cli.hpp"
#include "common/render_switches.hpp"

#include <array>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <sys/wait.h>

using namespace vedute;

namespace {

using Declare = std::function<void(cli::Parser&)>;

// A parser with the given groups, after parsing args.
cli::Parser parsed(const std::vector<std::string>& args, const Declare& declare) {
    cli::Parser p("test", "[options]", "A test.");
    declare(p);
    std::vector<const char*> argv = {"test"};
    for (const auto& a : args) argv.push_back(a.c_str());
    p.parse(int(argv.size()), argv.data());
    return p;
}

// The message of the vedute::Error f throws ("(no error)" when none).
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

void expectNear(glm::vec3 a, glm::vec3 b, const char* what) {
    EXPECT_NEAR(a.x, b.x, 1e-4f) << what;
    EXPECT_NEAR(a.y, b.y, 1e-4f) << what;
    EXPECT_NEAR(a.z, b.z, 1e-4f) << what;
}

void expectSameCamera(const render::Camera& a, const render::Camera& b) {
    expectNear(a.eye, b.eye, "eye");
    expectNear(a.target, b.target, "target");
    expectNear(a.up, b.up, "up");
    EXPECT_EQ(a.fovYDeg, b.fovYDeg);
    EXPECT_EQ(a.orthographic, b.orthographic);
    EXPECT_EQ(a.orthoHeight, b.orthoHeight);
    EXPECT_EQ(a.nearPlane, b.nearPlane);
    EXPECT_EQ(a.farPlane, b.farPlane);
}

const render::Framing kFraming = render::framingOfBox(glm::vec3(0, 0, 0), glm::vec3(1000, 800, 60));

render::Camera cameraFrom(const std::vector<std::string>& args, float aspect = 1.5f) {
    const cli::CameraOptions o = cli::readCameraOptions(parsed(args, cli::addCameraOptions));
    return cli::makeCamera(o, kFraming, aspect);
}

TEST(CliOptions, EyeAndTargetMakeAnExplicitCamera) {
    render::Camera expected;
    expected.eye = glm::vec3(100, -200, 50);
    expected.target = glm::vec3(10, 20, 0);
    expected.fovYDeg = 35.0f;
    expected.orthoHeight = glm::length(kFraming.max - kFraming.min) * 0.6f;
    render::fitClipPlanes(expected, kFraming);
    expectSameCamera(cameraFrom({"--eye", "100,-200,50", "--target", "10,20,0"}), expected);

    expected.fovYDeg = 50.0f;  // --fov overrides the explicit camera's 35 degrees
    expectSameCamera(cameraFrom({"--eye=100,-200,50", "--target=10,20,0", "--fov", "50"}), expected);

    expected.fovYDeg = 35.0f;
    expected.orthographic = true;  // clip planes fitted for it, then --ortho-height
    render::fitClipPlanes(expected, kFraming);
    expected.orthoHeight = 250.0f;
    expectSameCamera(cameraFrom({"--eye", "100,-200,50", "--target", "10,20,0", "--ortho", "--ortho-height", "250"}),
                     expected);
}

TEST(CliOptions, EyeAloneLooksAtTheCentreOnTheGround) {
    const render::Camera cam = cameraFrom({"--eye", "0,0,500"});
    expectNear(cam.target, glm::vec3(500, 400, 0), "target");
    EXPECT_FALSE(cam.orthographic);
}

TEST(CliOptions, PresetsAreTheEnginesWithOverrides) {
    expectSameCamera(cameraFrom({}), render::presetCamera(render::CameraPreset::Birdseye, kFraming, 1.5f));
    expectSameCamera(cameraFrom({"--camera", "street"}, 2.0f),
                     render::presetCamera(render::CameraPreset::Street, kFraming, 2.0f));
    render::Camera top = render::presetCamera(render::CameraPreset::Top, kFraming, 1.5f);
    top.orthoHeight = 300.0f;
    expectSameCamera(cameraFrom({"--camera", "top", "--ortho-height", "300"}), top);
    EXPECT_STREQ(cli::cameraName(cli::readCameraOptions(parsed({"--camera", "oblique"}, cli::addCameraOptions))),
                 "oblique");
    EXPECT_STREQ(cli::cameraName(cli::readCameraOptions(parsed({"--eye", "1,2,3"}, cli::addCameraOptions))),
                 "explicit");
}

TEST(CliOptions, CameraErrorsNameTheOption) {
    auto error = [](const std::vector<std::string>& args) { return errorOf([&] { cameraFrom(args); }); };
    EXPECT_EQ(error({"--camera", "sideways"}),
              "--camera: unknown preset 'sideways' (use birdseye, oblique, street, top)");
    EXPECT_EQ(error({"--target", "1,2,3"}), "--target: needs --eye as well");
    EXPECT_EQ(error({"--ortho"}), "--ortho: needs --eye (or use --camera top)");
    EXPECT_EQ(error({"--eye", "1,2"}), "--eye: expected three finite numbers x,y,z (got 1,2)");
    EXPECT_EQ(error({"--eye", "1,2,3", "--target", "1,2,3"}), "--eye/--target: must be different points");
    EXPECT_EQ(error({"--eye", "500,400,0"}), "--eye: must differ from the city centre (give --target)");
    EXPECT_EQ(error({"--fov", "171"}), "--fov: must be a number between 1 and 170 (got 171)");
}

cli::RenderSwitches switchesFrom(const std::vector<std::string>& args) {
    return cli::readRenderSwitches(parsed(args, cli::addRenderSwitches));
}

TEST(CliOptions, RenderSwitchesFromFlags) {
    const cli::RenderSwitches engine = switchesFrom({});
    EXPECT_EQ(engine.cull, cli::CullMode::GpuDriven);
    EXPECT_TRUE(engine.deterministic && engine.occlusion && engine.hierarchical);
    EXPECT_EQ(engine.edgeSource, cli::EdgeSource::Pulled);
    EXPECT_EQ(engine.edgeMethod, cli::EdgeMethod::Strokes);

    EXPECT_EQ(switchesFrom({"--no-cull"}).cull, cli::CullMode::Direct);
    EXPECT_EQ(switchesFrom({"--cpu-cull"}).cull, cli::CullMode::CpuPerObject);
    const cli::RenderSwitches s = switchesFrom({"--fast-cull", "--no-occlusion", "--no-hierarchy", "--edge-source",
                                                "expanded", "--edge-method=screen"});
    EXPECT_EQ(s.cull, cli::CullMode::GpuDriven);
    EXPECT_FALSE(s.deterministic || s.occlusion || s.hierarchical);
    EXPECT_EQ(s.edgeSource, cli::EdgeSource::Expanded);
    EXPECT_EQ(s.edgeMethod, cli::EdgeMethod::ScreenSpace);
    EXPECT_EQ(switchesFrom({"--edge-source", "geometry"}).edgeSource, cli::EdgeSource::Geometry);

    // The names the reports write.
    EXPECT_STREQ(cli::cullModeName(cli::CullMode::CpuPerObject), "cpu");
    EXPECT_STREQ(cli::edgeSourceName(s.edgeSource), "expanded");
    EXPECT_STREQ(cli::edgeMethodName(s.edgeMethod), "screen");
}

TEST(CliOptions, RenderSwitchErrors) {
    auto error = [](const std::vector<std::string>& args) { return errorOf([&] { switchesFrom(args); }); };
    EXPECT_EQ(error({"--no-cull", "--cpu-cull"}), "--no-cull: cannot be combined with --cpu-cull");
    EXPECT_EQ(error({"--edge-source", "pushed"}), "--edge-source: must be pulled, expanded or geometry (got pushed)");
    EXPECT_EQ(error({"--edge-method", "lines"}), "--edge-method: must be strokes or screen (got lines)");
    EXPECT_EQ(errorOf([] { parsed({"--fast-cull=1"}, cli::addRenderSwitches); }), "--fast-cull: takes no value");
}

TEST(CliOptions, ImageCityAndDeviceGroups) {
    auto image = [](const std::vector<std::string>& args) {
        return cli::readImageOptions(parsed(args, [](cli::Parser& p) { cli::addImageOptions(p, {1280, 720, 1}); }));
    };
    EXPECT_EQ(image({}).width, 1280u);  // the app's defaults
    EXPECT_EQ(image({}).msaa, 1u);
    EXPECT_EQ(image({"--width", "96", "--height", "64", "--msaa", "8"}).aspect(), 1.5f);
    EXPECT_EQ(errorOf([&] { image({"--msaa", "3"}); }), "--msaa: must be 1, 2, 4 or 8 (got 3)");
    EXPECT_EQ(errorOf([&] { image({"--width", "0"}); }), "--width: must be a whole number between 1 and 16384 (got 0)");

    auto city = [](const std::vector<std::string>& args, bool buildings) {
        return cli::readCityOptions(parsed(args, [&](cli::Parser& p) {
            if (buildings) cli::addBuildingsOption(p);
            cli::addCityOptions(p);
        }));
    };
    const cli::CityOptions c = city({"--buildings", "60", "--seed", "7", "--up", "y", "--lod", "2"}, true);
    EXPECT_EQ(c.buildings, 60u);
    EXPECT_EQ(c.seed, 7u);
    EXPECT_EQ(c.load.zUp, std::optional<bool>(false));
    EXPECT_EQ(c.load.lod, 2);
    EXPECT_EQ(city({}, false).buildings, 5000u);  // without --buildings (bench sweeps --sizes)
    EXPECT_EQ(errorOf([&] { city({"--buildings", "10"}, false); }), "--buildings: unknown option (see --help)");
    const std::string upError = "--up: must be y, z or a non-zero vector X,Y,Z of finite numbers (got ";
    EXPECT_EQ(errorOf([&] { city({"--up", "x"}, false); }), upError + "x)");
    // A vector: the file's up direction, any length.
    EXPECT_EQ(city({"--up", "0,0,1"}, false).load.up, std::optional<glm::dvec3>(glm::dvec3(0, 0, 1)));
    EXPECT_EQ(city({"--up", "-2.5,1e1,0"}, false).load.up, std::optional<glm::dvec3>(glm::dvec3(-2.5, 10, 0)));
    EXPECT_FALSE(city({"--up", "0,0,1"}, false).load.zUp);
    EXPECT_FALSE(city({"--up", "z"}, false).load.up);
    for (const char* bad : {"0,0,0", "nan,1,0", "inf,0,0", "1,2", "1,2,3,4", "1,,2", "1,2,3x", ",1,2,3", "1, 2, 3 "})
        EXPECT_EQ(errorOf([&] { city({"--up", bad}, false); }), upError + bad + ")") << bad;

    const cli::DeviceOptions d = cli::readDeviceOptions(parsed({"--device", "1", "--quiet"}, cli::addDeviceOptions));
    const vk::ContextOptions co = cli::contextOptions(d);
    EXPECT_EQ(co.device, "1");
    EXPECT_TRUE(co.quiet);
    EXPECT_FALSE(co.validate);
}

// Both apps, as a user runs them: exit code and everything printed.
std::pair<int, std::string> runApp(const char* exe, const std::string& args) {
    vedute::test::CliResult r = vedute::test::runCommand(std::string(exe) + " " + args);
    return {r.exitCode, r.output};
}

TEST(CliOptions, CaptureAndBenchGiveTheSameErrors) {
    for (const char* args : {"--msaa 3", "--seed -1", "--lod 9", "--up x", "--up 0,0,0",
                             "--up nan,1,0",
                             "--edge-source pushed", "--edge-method lines", "--no-cull --cpu-cull", "--style nope",
                             "--fast-cull=1"}) {
        const auto [captureCode, captureOut] = runApp(VEDUTE_CAPTURE_EXE, args);
        const auto [benchCode, benchOut] = runApp(VEDUTE_BENCH_EXE, args);
        EXPECT_EQ(captureCode, 1) << args << ": " << captureOut;
        EXPECT_EQ(benchCode, 1) << args << ": " << benchOut;
        ASSERT_EQ(captureOut.rfind("vedute-capture: ", 0), 0u) << captureOut;
        ASSERT_EQ(benchOut.rfind("vedute-bench: ", 0), 0u) << benchOut;
        EXPECT_EQ(captureOut.substr(16), benchOut.substr(14)) << args;
    }
    // The image size: the same message, each app's own range (vedute-capture
    // renders posters in tiles, vedute-bench whole frames).
    for (const char* opt : {"width", "height"}) {
        const std::string zero = std::string("--") + opt + " 0";
        EXPECT_EQ(runApp(VEDUTE_CAPTURE_EXE, zero),
                  std::make_pair(1, "vedute-capture: " + zero.substr(0, zero.size() - 2) +
                                        ": must be a whole number between 1 and 1000000 (got 0)\n"));
        EXPECT_EQ(runApp(VEDUTE_BENCH_EXE, zero),
                  std::make_pair(1, "vedute-bench: " + zero.substr(0, zero.size() - 2) +
                                        ": must be a whole number between 1 and 16384 (got 0)\n"));
    }
    EXPECT_EQ(runApp(VEDUTE_CAPTURE_EXE, "--height 1000001"),
              std::make_pair(1, std::string("vedute-capture: --height: must be a whole number between 1 and 1000000 "
                                            "(got 1000001)\n")));
    EXPECT_EQ(runApp(VEDUTE_BENCH_EXE, "--height 99999"),
              std::make_pair(1, std::string("vedute-bench: --height: must be a whole number between 1 and 16384 "
                                            "(got 99999)\n")));
}

// The help lines of the shared options, option by option (defaults aside).
std::map<std::string, std::string> sharedHelpLines(const std::string& help) {
    std::map<std::string, std::string> lines;
    std::istringstream in(help);
    std::string line;
    for (const char* o : {"--seed", "--model", "--lod", "--up", "--style", "--no-cull", "--fast-cull", "--cpu-cull",
                          "--no-occlusion", "--no-hierarchy", "--edge-source", "--edge-method", "--device",
                          "--validate", "--list-devices", "--quiet"}) {
        in.clear();
        in.seekg(0);
        while (std::getline(in, line))
            if (line.rfind(std::string("  ") + o + " ", 0) == 0 || line == std::string("  ") + o) lines[o] = line;
    }
    return lines;
}

TEST(CliOptions, CaptureAndBenchDescribeSharedOptionsAlike) {
    const auto [captureCode, captureHelp] = runApp(VEDUTE_CAPTURE_EXE, "--help");
    const auto [benchCode, benchHelp] = runApp(VEDUTE_BENCH_EXE, "--help");
    ASSERT_EQ(captureCode, 0);
    ASSERT_EQ(benchCode, 0);
    const auto capture = sharedHelpLines(captureHelp), bench = sharedHelpLines(benchHelp);
    EXPECT_EQ(capture.size(), 16u);
    EXPECT_EQ(capture, bench);
    EXPECT_NE(benchHelp.find("--width PX"), std::string::npos);
    EXPECT_NE(benchHelp.find("(default: 1280)"), std::string::npos);  // each app its own image defaults
    EXPECT_NE(captureHelp.find("(default: 1920)"), std::string::npos);
}

TEST(CliOptions, AnOptionIsNotTakenAsTheValueBeforeIt) {
    const Declare city = [](cli::Parser& p) {
        cli::addCityOptions(p);
        cli::addImageOptions(p, {});
    };
    EXPECT_EQ(errorOf([&] { parsed({"--model", "--width", "320"}, city); }),
              "--model: missing value FILE (got the option --width)");
    EXPECT_EQ(errorOf([&] { parsed({"--model", "--width=320"}, city); }),
              "--model: missing value FILE (got the option --width=320)");
    // A value that merely starts with dashes but names no option is a value.
    EXPECT_EQ(parsed({"--model", "--not-an-option.glb"}, city).str("model"), "--not-an-option.glb");
}

}  // namespace
