// The viewer's UI headless (lavapipe, validation on): the UI pass changes
// a frame only inside its windows, a click driven through ui::UiInput edits
// the style and the next frame, the stats overlay shows, and switched off
// the frame is exactly the frame without the UI.
#include "small_city.hpp"
#include "test_support.hpp"

#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style_file.hpp"
#include "ui/ui.hpp"

#include <memory>

using namespace vedute;

namespace {

struct Scene : test::SmallCity {
    Scene() : SmallCity(150, 5) {}
};

Scene& scene() {
    static Scene s;
    return s;
}

// A target of width x height pixels for a display of (width, height) / scale points.
struct Stage {
    uint32_t width, height;
    float scale;
    render::OffscreenTarget target{test::gpu(), width, height, VK_SAMPLE_COUNT_1_BIT};
    render::Renderer renderer{test::gpu(), target.formats()};
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, render::framingOf(scene().city),
                                              float(width) / float(height));

    Stage(uint32_t w, uint32_t h, float s = 1.0f) : width(w), height(h), scale(s) {}

    ui::UiInput input() const {
        ui::UiInput in;
        in.displaySize = glm::vec2(float(width), float(height)) / scale;
        in.framebufferScale = glm::vec2(scale);
        return in;
    }
    std::vector<float> render(const render::Style& style) {
        renderer.renderOffscreen(target, scene().buffers, cam, style);
        return target.read().pixels;
    }
};

// Pixels that differ between a and b: inside the rectangle (pixels) and outside it.
struct Diff {
    size_t inside = 0, outside = 0, insideArea = 0;
};
Diff diff(const std::vector<float>& a, const std::vector<float>& b, uint32_t width, glm::vec4 rect) {
    Diff d;
    for (size_t i = 0; i < a.size() / 4; ++i) {
        const float x = float(i % width) + 0.5f, y = float(i / width) + 0.5f;
        const bool in = x >= rect.x && x < rect.z && y >= rect.y && y < rect.w;
        const bool differs = !std::equal(a.begin() + i * 4, a.begin() + i * 4 + 4, b.begin() + i * 4);
        d.insideArea += in;
        (in ? d.inside : d.outside) += differs;
    }
    return d;
}

// A window rectangle in points to pixels, grown by the 1 px of anti-aliased
// fringe ImGui draws around a window's border.
glm::vec4 toPixels(glm::vec4 r, float scale) { return r * scale + glm::vec4(-1.0f, -1.0f, 1.0f, 1.0f); }

glm::vec2 centre(glm::vec4 r) { return {(r.x + r.z) * 0.5f, (r.y + r.w) * 0.5f}; }

// Moves the mouse onto a point, presses and releases there: three UI frames.
void click(ui::Ui& u, const Stage& st, render::Style& style, glm::vec2 at) {
    ui::UiInput in = st.input();
    in.mouseInWindow = true;
    in.mousePos = at;
    u.frame(in, style);
    in.mouseDown[0] = true;
    u.frame(in, style);
    in.mouseDown[0] = false;
    u.frame(in, style);
}

class UiFrames : public test::GpuTest, public ::testing::WithParamInterface<float> {};

TEST_P(UiFrames, ThePanelChangesTheFrameOnlyInsideItsRectangle) {
    const float scale = GetParam();
    const render::Style style = render::loadStyle("ink");
    Stage plain(640, 400, scale);
    const std::vector<float> without = plain.render(style);

    Stage st(640, 400, scale);
    ui::Ui u(st.renderer);
    render::Style edited = style;
    for (int i = 0; i < 2; ++i) u.frame(st.input(), edited);  // the mouse is not in the window
    const std::vector<float> with = st.render(edited);
    const glm::vec4 rect = toPixels(u.panel().rect(), scale);
    ASSERT_LT(rect.z, 640.0f) << "the panel leaves room to its right";
    const Diff d = diff(without, with, 640, rect);
    EXPECT_EQ(d.outside, 0u) << "pixels outside the panel changed";
    EXPECT_GT(d.inside, d.insideArea / 2) << "the panel covers its rectangle";
    EXPECT_FALSE(u.wantsMouse());
}

INSTANTIATE_TEST_SUITE_P(FramebufferScales, UiFrames, ::testing::Values(1.0f, 2.0f),
                         [](const ::testing::TestParamInfo<float>& i) { return i.param == 1.0f ? "1x" : "2x"; });

class Ui : public test::GpuTest {};

TEST_F(Ui, SwitchedOffTheFrameIsExactlyTheFrameWithoutTheUi) {
    const render::Style style = render::loadStyle("panorama");
    Stage plain(320, 200);
    const std::vector<float> without = plain.render(style);
    Stage st(320, 200);
    ui::Ui u(st.renderer, {.panelOpen = true, .statsOpen = true});
    render::Style edited = style;
    for (int i = 0; i < 3; ++i) u.frame(st.input(), edited);
    EXPECT_FALSE(st.render(edited) == without) << "with the UI drawn";
    u.setDrawnInFrames(false);
    EXPECT_TRUE(st.render(edited) == without) << "switched off: the same pixels";
}

TEST_F(Ui, ClickingTheEdgesCheckboxChangesTheStyleAndTheNextFrame) {
    Stage st(640, 400);
    ui::Ui u(st.renderer);
    render::Style style = render::loadStyle("ink");
    ASSERT_TRUE(style.edges.enabled);
    u.frame(st.input(), style);
    u.setDrawnInFrames(false);  // compare the city, not the panel
    const std::vector<float> before = st.render(style);

    auto header = u.panel().widgetRect("Edges");
    ASSERT_TRUE(header.has_value());
    EXPECT_FALSE(u.panel().widgetRect("drawn##edges").has_value()) << "the section starts closed";
    click(u, st, style, centre(*header));
    EXPECT_TRUE(u.wantsMouse()) << "the mouse is over the panel";
    u.frame(st.input(), style);
    auto box = u.panel().widgetRect("drawn##edges");
    ASSERT_TRUE(box.has_value()) << "the click opened the section";
    EXPECT_TRUE(style.edges.enabled) << "opening the section changed nothing";
    // The checkbox square is at the left of the item.
    click(u, st, style, {box->x + 6.0f, (box->y + box->w) * 0.5f});
    EXPECT_FALSE(style.edges.enabled) << "the click switched the edges off";
    const std::vector<float> after = st.render(style);
    EXPECT_FALSE(after == before) << "the next frame has no strokes";
    // And back on: the frame is the first one again.
    click(u, st, style, {box->x + 6.0f, (box->y + box->w) * 0.5f});
    EXPECT_TRUE(style.edges.enabled);
    EXPECT_TRUE(st.render(style) == before);
}

TEST_F(Ui, DraggingASliderChangesTheValueWithinTheParsersRange) {
    Stage st(640, 400);
    ui::Ui u(st.renderer);
    render::Style style = render::loadStyle("ink");
    u.frame(st.input(), style);
    auto header = u.panel().widgetRect("Light");
    ASSERT_TRUE(header.has_value());
    click(u, st, style, centre(*header));
    auto slider = u.panel().widgetRect("elevation##light");
    ASSERT_TRUE(slider.has_value()) << "the click opened the section";
    // Press at the slider's left end and drag far past its right end.
    ui::UiInput in = st.input();
    in.mouseInWindow = true;
    in.mousePos = {slider->x + 2.0f, (slider->y + slider->w) * 0.5f};
    u.frame(in, style);
    in.mouseDown[0] = true;
    u.frame(in, style);
    EXPECT_LT(style.light.elevationDeg, 5.0f);
    in.mousePos.x = 2000.0f;
    u.frame(in, style);
    EXPECT_EQ(style.light.elevationDeg, render::limits::kElevation.hi);
    in.mouseDown[0] = false;
    u.frame(in, style);
}

TEST_F(Ui, TheStatsOverlayShowsInItsRectangle) {
    const render::Style style = render::loadStyle("plan");
    Stage st(640, 400);
    ui::Ui u(st.renderer, {.panelOpen = false, .statsOpen = false});
    render::Style s = style;
    std::optional<render::FrameStats> stats = st.renderer.renderOffscreen(st.target, scene().buffers, st.cam, s);
    for (int i = 0; i < 2; ++i) u.frame(st.input(), s, stats);
    const std::vector<float> hidden = st.render(s);
    u.setStatsOpen(true);
    for (int i = 0; i < 3; ++i) u.frame(st.input(), s, stats);
    ASSERT_TRUE(u.stats().latest().has_value());
    EXPECT_GT(u.stats().fps(), 0.0);
    const std::vector<float> shown = st.render(s);
    const glm::vec4 rect = toPixels(u.stats().rect(), 1.0f);
    ASSERT_GT(rect.z - rect.x, 100.0f);
    ASSERT_GT(rect.w - rect.y, 60.0f);
    EXPECT_GE(rect.z, 620.0f) << "at the top right";
    const Diff d = diff(hidden, shown, 640, rect);
    EXPECT_EQ(d.outside, 0u);
    EXPECT_GT(d.inside, d.insideArea / 2);
}

// The selection window (a picked object's values) at the bottom left,
// inside its rectangle only; gone again with showObject(nullopt).
TEST_F(Ui, TheSelectionWindowShowsInItsRectangle) {
    const render::Style style = render::loadStyle("plan");
    Stage st(640, 400);
    ui::Ui u(st.renderer, {.panelOpen = false, .statsOpen = false});
    render::Style s = style;
    for (int i = 0; i < 2; ++i) u.frame(st.input(), s);
    const std::vector<float> hidden = st.render(s);
    u.showObject(ui::ObjectInfo{"building 12", {{"height", "21.0 m"}, {"floors", "7"}, {"roof", "hip"}}});
    for (int i = 0; i < 2; ++i) u.frame(st.input(), s);
    const std::vector<float> shown = st.render(s);
    const glm::vec4 rect = toPixels(u.objectWindow().rect(), 1.0f);
    ASSERT_GT(rect.z - rect.x, 60.0f);
    ASSERT_GT(rect.w - rect.y, 40.0f);
    EXPECT_LE(rect.x, 12.0f) << "at the left";
    EXPECT_GE(rect.w, 385.0f) << "at the bottom";
    const Diff d = diff(hidden, shown, 640, rect);
    EXPECT_EQ(d.outside, 0u);
    EXPECT_GT(d.inside, d.insideArea / 2);
    u.showObject(std::nullopt);
    for (int i = 0; i < 2; ++i) u.frame(st.input(), s);
    EXPECT_TRUE(st.render(s) == hidden);
}

// A model's object with many rows and long values: the window stops at
// ObjectWindow::kMaxWidth and half the screen's height (the rows scroll,
// long values wrap), and still draws only inside its rectangle.
TEST_F(Ui, TheSelectionWindowStaysBoundedWithManyLongRows) {
    const render::Style style = render::loadStyle("plan");
    Stage st(640, 400);
    ui::Ui u(st.renderer, {.panelOpen = false, .statsOpen = false});
    render::Style s = style;
    for (int i = 0; i < 2; ++i) u.frame(st.input(), s);
    const std::vector<float> hidden = st.render(s);
    ui::ObjectInfo info{"object 3", {}};
    for (int k = 0; k < 120; ++k) info.rows.emplace_back("attribute " + std::to_string(k), "value " + std::to_string(k));
    info.rows.emplace_back("description", std::string(3000, 'w'));
    u.showObject(info);
    for (int i = 0; i < 3; ++i) u.frame(st.input(), s);
    const std::vector<float> shown = st.render(s);
    const glm::vec4 rect = toPixels(u.objectWindow().rect(), 1.0f);
    EXPECT_LE(rect.z - rect.x, ui::ObjectWindow::kMaxWidth + 2.0f) << "long values wrap";
    EXPECT_GE(rect.z - rect.x, ui::ObjectWindow::kMaxWidth - 1.0f) << "held at its widest";
    EXPECT_LE(rect.w - rect.y, 400.0f * 0.5f + 2.0f) << "the rows scroll";
    EXPECT_GE(rect.w, 385.0f) << "at the bottom";
    const Diff d = diff(hidden, shown, 640, rect);
    EXPECT_EQ(d.outside, 0u);
    EXPECT_GT(d.inside, d.insideArea / 2);
}

}  // namespace
