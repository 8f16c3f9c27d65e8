// vedute-view: the interactive viewer. A window with a Vulkan swapchain
// showing the frames the renderer draws (the same passes as vedute-capture),
// a camera moved with the mouse and keys, screenshots and camera paths.
#include "presenter.hpp"
#include "view_options.hpp"
#include "view_ui.hpp"
#include "viewer.hpp"
#include "window.hpp"

#include "common/cli.hpp"
#include "common/render_switches.hpp"
#include "common/scene_source.hpp"
#include "vk/context.hpp"

#include <optional>

using namespace vedute;

namespace {

int viewMain(int argc, char** argv) {
    cli::Parser args = view::makeViewParser();
    if (!args.parse(argc, argv)) return 0;
    if (cli::readDeviceOptions(args).listDevices) return cli::listDevices();
    const view::ViewOptions o = view::readViewOptions(args);
    // The scene before the window: a broken file fails with no window opened.
    const cli::LoadedScene scene = cli::loadScene(o.city, "vedute-view", o.device.quiet);

    view::Window window(int(o.image.width), int(o.image.height), "Vedute");
    vk::ContextOptions co = cli::contextOptions(o.device);
    co.instanceExtensions = view::Window::requiredInstanceExtensions();
    co.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    vk::Context ctx(co);
    view::Surface surface(ctx.instance(), window);
    const auto buffers = cli::makeSceneBuffers(ctx, scene.mesh, {o.switches});
    view::Presenter presenter(ctx, surface.get(), window.framebufferSize(), o.present, o.device.quiet);
    view::Viewer viewer(o, scene, ctx, window, presenter, *buffers);
    std::optional<view::ViewUi> ui;  // before the viewer's renderer goes: destroyed first
    if (!o.noUi) ui.emplace(viewer, window, o, scene);
    const int rc = viewer.run();
    if (ui) ui->sayLayout();
    return rc;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-view", [&] { return viewMain(argc, argv); });
}
