#include "ui/stats_overlay.hpp"
#include "ui/ui_scale.hpp"

#include "vk/context.hpp"

#include <imgui.h>

#include <algorithm>

namespace vedute::ui {

void StatsOverlay::update(double deltaTime, const std::optional<render::FrameStats>& stats) {
    frameMs_[next_] = float(deltaTime * 1000.0);
    next_ = (next_ + 1) % kHistory;
    count_ = std::min(count_ + 1, kHistory);
    if (stats) latest_ = stats;
}

double StatsOverlay::fps() const {
    double sum = 0.0;
    for (size_t i = 0; i < count_; ++i) sum += frameMs_[i];
    return sum > 0.0 ? 1000.0 * double(count_) / sum : 0.0;
}

void StatsOverlay::drawCulling(const render::FrameStats& s) const {
    const render::CullCounts& c = s.cull;
    if (!s.gpuDriven && !s.cpuCulled) {
        ImGui::TextUnformatted("culling off: everything drawn");
        return;
    }
    ImGui::Text("objects drawn %u (late %u)", c.faceDraws, c.lateFaceDraws);
    ImGui::Text("culled %u  occluded %u%s", c.frustumCulled, c.occluded, s.occlusion ? "" : " (no occlusion)");
    ImGui::Text("generalized: %u prisms for %u objects", c.prismsDrawn, c.generalizedAway);
    ImGui::Text("edge LOD: %u full, %u middle objects", c.fullTier, c.middleTier);
    ImGui::Text("edges drawn %u: %u full, %u middle", c.edgesDrawn, c.edgesFull, c.edgesDrawn - std::min(c.edgesFull, c.edgesDrawn));
    if (c.tiles > 0) ImGui::Text("tiles selected %u of %u", c.tilesSelected, c.tiles);
}

void StatsOverlay::draw(const vk::Context& ctx) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - scaled(10.0f), scaled(10.0f)), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("Stats", nullptr, flags)) {
        ImGui::Text("%.1f fps", fps());
        // The graph in time order, oldest first.
        std::array<float, kHistory> ordered{};
        for (size_t i = 0; i < count_; ++i) ordered[i] = frameMs_[(next_ + kHistory - count_ + i) % kHistory];
        const float top = std::max(33.4f, *std::max_element(ordered.begin(), ordered.end()));
        ImGui::PlotLines("##frametime", ordered.data(), int(count_), 0, "frame ms", 0.0f, top, ImVec2(scaled(240.0f), scaled(48.0f)));
        if (latest_) {
            const render::FrameStats& s = *latest_;
            ImGui::Text("frame %llu: GPU %.2f ms, CPU record %.2f ms", static_cast<unsigned long long>(s.frame),
                        s.gpuMs, s.cpuRecordMs);
            for (const vk::PassTime& p : s.passes) ImGui::Text("  %-10s %7.3f ms", p.name.c_str(), p.ms);
            ImGui::Text("triangles %llu, edges %llu submitted", static_cast<unsigned long long>(s.trianglesSubmitted),
                        static_cast<unsigned long long>(s.edgesSubmitted));
            drawCulling(s);
        } else {
            ImGui::TextUnformatted("no frame completed yet");
        }
        ImGui::Separator();
        ImGui::TextUnformatted(ctx.deviceName().c_str());
        ImGui::Text("GPU memory %.1f MiB (peak %.1f MiB)", double(ctx.allocatedBytes()) / (1024.0 * 1024.0),
                    double(ctx.peakAllocatedBytes()) / (1024.0 * 1024.0));
        const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        rect_ = glm::vec4(pos.x, pos.y, pos.x + size.x, pos.y + size.y);
    }
    ImGui::End();
}

}  // namespace vedute::ui
