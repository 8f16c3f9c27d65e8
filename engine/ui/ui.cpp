#include "ui/ui.hpp"
#include "ui/ui_scale.hpp"

#include "render/renderer.hpp"
#include "ui/ui_draw_data.hpp"
#include "ui/ui_pass.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace vedute::ui {

static_assert(sizeof(ImDrawVert) == sizeof(UiVertex) && offsetof(ImDrawVert, pos) == offsetof(UiVertex, pos) &&
              offsetof(ImDrawVert, uv) == offsetof(UiVertex, uv) && offsetof(ImDrawVert, col) == offsetof(UiVertex, rgba));
static_assert(sizeof(ImDrawIdx) == sizeof(uint16_t));

namespace {

// Makes this Ui's context current for the scope (several may exist: tests).
class CurrentContext {
public:
    explicit CurrentContext(ImGuiContext* c) : previous_(ImGui::GetCurrentContext()) { ImGui::SetCurrentContext(c); }
    ~CurrentContext() { ImGui::SetCurrentContext(previous_); }

private:
    ImGuiContext* previous_;
};

UiFontAtlas buildFont(ImGuiIO& io, float scale) {
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImFontConfig font;  // as AddFontDefault() sets it without a template: a pixel font, unfiltered
    font.OversampleH = font.OversampleV = 1;
    font.PixelSnapH = true;
    font.SizePixels = std::round(kBaseFontPixels * scale);  // ProggyClean, built in: no font files
    io.Fonts->AddFontDefault(&font);
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.Fonts->SetTexID(ImTextureID(nullptr));  // one texture: the pass binds it for every command
    UiFontAtlas atlas;
    atlas.width = uint32_t(w);
    atlas.height = uint32_t(h);
    atlas.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    return atlas;
}

void mapKeys(ImGuiIO& io) {
    const std::pair<ImGuiKey, UiKey> keys[] = {
        {ImGuiKey_Tab, UiKey::Tab},         {ImGuiKey_LeftArrow, UiKey::Left},   {ImGuiKey_RightArrow, UiKey::Right},
        {ImGuiKey_UpArrow, UiKey::Up},      {ImGuiKey_DownArrow, UiKey::Down},   {ImGuiKey_PageUp, UiKey::PageUp},
        {ImGuiKey_PageDown, UiKey::PageDown}, {ImGuiKey_Home, UiKey::Home},      {ImGuiKey_End, UiKey::End},
        {ImGuiKey_Insert, UiKey::Insert},   {ImGuiKey_Delete, UiKey::Delete},    {ImGuiKey_Backspace, UiKey::Backspace},
        {ImGuiKey_Space, UiKey::Space},     {ImGuiKey_Enter, UiKey::Enter},      {ImGuiKey_Escape, UiKey::Escape},
        {ImGuiKey_KeyPadEnter, UiKey::KeypadEnter}, {ImGuiKey_A, UiKey::A},      {ImGuiKey_C, UiKey::C},
        {ImGuiKey_V, UiKey::V},             {ImGuiKey_X, UiKey::X},              {ImGuiKey_Y, UiKey::Y},
        {ImGuiKey_Z, UiKey::Z},
    };
    for (const auto& [imgui, ours] : keys) io.KeyMap[imgui] = int(ours);
}

}  // namespace

Ui::Ui(render::Renderer& renderer, const UiOptions& options) : renderer_(renderer), options_(options) {
    IMGUI_CHECKVERSION();
    ImGuiContext* previous = ImGui::GetCurrentContext();
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini beside the viewer: the panel starts the same every time
    io.LogFilename = nullptr;
    io.BackendRendererName = "vedute_ui_pass";
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // 16-bit indices, any number of vertices
    io.FontGlobalScale = options.fontScale;
    mapKeys(io);
    ImGui::StyleColorsDark();
    // Opaque windows: blended in the linear target, ImGui's 94 % dark
    // background over a pale city reads as grey.
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 1.0f;
    ImGui::GetStyle().ScaleAllSizes(options.scale);
    const UiFontAtlas font = buildFont(io, options.scale);
    ImGui::SetCurrentContext(previous);
    channel_ = std::make_shared<UiChannel>();
    renderer.addPass(std::make_unique<UiPass>(renderer.context(), renderer.formats(), font, channel_));
}

Ui::~Ui() {
    channel_->data.reset();  // the renderer keeps the pass; it draws nothing more
    ImGui::DestroyContext(context_);
}

void Ui::feed(const UiInput& in) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(std::max(in.displaySize.x, 1.0f), std::max(in.displaySize.y, 1.0f));
    io.DisplayFramebufferScale = ImVec2(in.framebufferScale.x, in.framebufferScale.y);
    io.DeltaTime = float(std::max(in.deltaTime, 1e-5));
    io.MousePos = in.mouseInWindow ? ImVec2(in.mousePos.x, in.mousePos.y) : ImVec2(-FLT_MAX, -FLT_MAX);
    for (int i = 0; i < 3; ++i) io.MouseDown[i] = in.mouseDown[size_t(i)];
    io.MouseWheel += in.wheel.y;
    io.MouseWheelH += in.wheel.x;
    std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
    for (int k = 0; k < kUiKeyCount; ++k) io.KeysDown[k] = in.keysDown[size_t(k)];
    io.KeyCtrl = in.ctrl;
    io.KeyShift = in.shift;
    io.KeyAlt = in.alt;
    io.KeySuper = in.super;
    for (uint32_t c : in.text) io.AddInputCharacter(c);
}

bool Ui::frame(const UiInput& input, render::Style& style, const std::optional<render::FrameStats>& stats) {
    CurrentContext current(context_);
    feed(input);
    stats_.update(input.deltaTime, stats);
    ImGui::NewFrame();
    bool changed = false;
    if (options_.panelOpen) changed = panel_.draw(style, renderer_.settings());
    else changed = panel_.pollWatcher(style);
    if (options_.statsOpen) stats_.draw(renderer_.context());
    if (object_) objectWindow_.draw(*object_);
    loadWindow_.draw(loading_, loadError_);
    ImGui::Render();
    snapshot();
    return changed;
}

void Ui::snapshot() {
    const ImDrawData* dd = ImGui::GetDrawData();
    auto out = std::make_shared<UiDrawData>();
    out->displayPos = glm::vec2(dd->DisplayPos.x, dd->DisplayPos.y);
    out->displaySize = glm::vec2(dd->DisplaySize.x, dd->DisplaySize.y);
    out->framebufferScale = glm::vec2(dd->FramebufferScale.x, dd->FramebufferScale.y);
    out->vertices.reserve(size_t(dd->TotalVtxCount));
    out->indices.reserve(size_t(dd->TotalIdxCount));
    for (int l = 0; l < dd->CmdListsCount; ++l) {
        const ImDrawList* list = dd->CmdLists[l];
        const int32_t vertexBase = int32_t(out->vertices.size());
        const uint32_t indexBase = uint32_t(out->indices.size());
        const size_t nv = size_t(list->VtxBuffer.Size), ni = size_t(list->IdxBuffer.Size);
        out->vertices.resize(out->vertices.size() + nv);
        std::memcpy(out->vertices.data() + vertexBase, list->VtxBuffer.Data, nv * sizeof(ImDrawVert));
        out->indices.insert(out->indices.end(), list->IdxBuffer.Data, list->IdxBuffer.Data + ni);
        for (const ImDrawCmd& c : list->CmdBuffer) {
            if (c.UserCallback || c.ElemCount == 0) continue;  // no callbacks are used
            out->commands.push_back({glm::vec4(c.ClipRect.x, c.ClipRect.y, c.ClipRect.z, c.ClipRect.w), c.ElemCount,
                                     indexBase + c.IdxOffset, vertexBase + int32_t(c.VtxOffset)});
        }
    }
    channel_->data = std::move(out);
}

bool Ui::wantsMouse() const {
    CurrentContext current(context_);
    return ImGui::GetIO().WantCaptureMouse;
}

bool Ui::wantsKeyboard() const {
    CurrentContext current(context_);
    return ImGui::GetIO().WantCaptureKeyboard;
}

void Ui::setDrawnInFrames(bool on) { channel_->enabled = on; }
bool Ui::drawnInFrames() const { return channel_->enabled; }

}  // namespace vedute::ui
