// Per-edge LOD tiers (paper section 5), shared by the edge pass
// (edge_expand.glsl) and the tests' probe (edge_tier_probe.comp). Reads the
// blocks `frame` (FrameUniforms) and `style` (EdgeUniforms).

// The length (px) of edge p0-p1 on screen: both endpoints projected, the
// part behind the near plane cut off (as the stroke is).
float projectedLength(vec3 p0, vec3 p1) {
    vec4 c0 = frame.viewProj * vec4(p0, 1.0), c1 = frame.viewProj * vec4(p1, 1.0);
    float d0 = c0.w - c0.z, d1 = c1.w - c1.z;  // reversed Z: visible where z <= w
    if (d0 < 0.0 && d1 < 0.0) return 0.0;
    if (d0 < 0.0) c0 = mix(c0, c1, d0 / (d0 - d1));
    if (d1 < 0.0) c1 = mix(c1, c0, d1 / (d1 - d0));
    if (c0.w <= 1e-6 || c1.w <= 1e-6) return 0.0;
    return length((c1.xy / c1.w - c0.xy / c0.w) * 0.5 * frame.viewportSize);
}

// Per-edge LOD (EDGE_FLAG_EDGE_TIERS, paper section 5): the tier of edge
// p0-p1 (as drawn: height-scaled) from its own projected length and its
// midpoint's distance, with the cull pass's thresholds (style.lod: full,
// middle, fade px, max distance) and fade band. The cull pass has already
// left out objects none of whose edges can reach the middle tier.
// cull_reference.cpp's edgeTier() is the same math.
uint edgeTier(vec3 p0, vec3 p1, out float fade) {
    fade = 0.0;
    bool ortho = frame.orthographic != 0u;
    float dist = max(length(0.5 * (p0 + p1) - frame.eye), 1e-3);
    if (style.lod.w > 0.0 && !ortho && dist > style.lod.w) return TIER_CULLED;
    float px = projectedLength(p0, p1);
    fade = clamp((px - style.lod.y) / max(style.lod.z, 1e-3), 0.0, 1.0);
    if (px >= style.lod.x) return TIER_FULL;
    return px >= style.lod.y ? TIER_MIDDLE : TIER_CULLED;
}
