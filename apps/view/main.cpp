// vedute-view: the interactive viewer. A window with a Vulkan swapchain
// showing the frames the renderer draws (the same passes as vedute-capture),
// a camera moved with the mouse and keys, screenshots and camera paths.
#include "presenter.hpp"
#include "scene_loader.hpp"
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
    // The scene loads once the window is open (Viewer::run, in the
    // background); a missing or unreadable file fails before any window.
    if (!o.city.model.empty()) view::checkModelReadable(o.city.model);

    view::Window window(int(o.image.width), int(o.image.height), "Vedute");
    vk::ContextOptions co = cli::contextOptions(o.device);
    co.instanceExtensions = view::Window::requiredInstanceExtensions();
    co.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    vk::Context ctx(co);
    view::Surface surface(ctx.instance(), window);
    view::Presenter presenter(ctx, surface.get(), window.framebufferSize(), o.present, o.device.quiet);
    view::Viewer viewer(o, ctx, window, presenter);
    std::optional<view::ViewUi> ui;  // before the viewer's renderer goes: destroyed first
    if (!o.noUi) ui.emplace(viewer, window, o);
    const int rc = viewer.run();
    if (ui) ui->sayLayout();
    return rc;
}

}  // namespace

int main(int argc, char** argv) {
    return cli::run("vedute-view", [&] { return viewMain(argc, argv); });
}
