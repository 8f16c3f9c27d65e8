// The ink of one stroke at one point: three stroke textures along the
// stroke (the start cap, the middle repeated every `period` pixels, never
// stretched, the end cap) from one texture array, times the stroke's
// colour; hidden parts faint and dashed. Shared by the quad path's fragment
// stage (edge.frag) and the compute path (stroke_raster.comp), so both ink
// alike. Needs `strokes` (sampler2DArray) and `style` (EdgeUniforms)
// declared before. False where the quad path discards the fragment.
bool strokeInk(float along, float across, float L, vec4 color, bool middleOnly, bool hidden, out vec4 ink) {
    float s = clamp(along, 0.0, L);
    float texel = 1.0 / float(textureSize(strokes, 0).x);
    float cap = middleOnly ? 0.0 : min(style.capLengthPx, 0.5 * L);
    float base = style.firstLayer;
    vec3 tc;
    if (s < cap) {
        tc = vec3(clamp(s / cap, 0.5 * texel, 1.0 - 0.5 * texel), across, base);
    } else if (s > L - cap) {
        tc = vec3(clamp((s - (L - cap)) / cap, 0.5 * texel, 1.0 - 0.5 * texel), across, base + 2.0);
    } else {
        tc = vec3((s - cap) / max(style.periodPx, 1.0), across, base + 1.0);  // repeats (sampler wraps u)
    }
    vec4 t = textureLod(strokes, tc, 0.0);
    float a = t.a * color.a;
    ink = vec4(0.0);
    if (hidden) {
        a *= style.hiddenAlpha;
        if (style.hiddenDashPx > 0.0 && fract(along / style.hiddenDashPx) > 0.5) return false;
    }
    if (a < 0.004) return false;
    ink = vec4(color.rgb * t.rgb, a);
    return true;
}
