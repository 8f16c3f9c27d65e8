// The body of the edge pass's expansion, shared by the vertex-pulled
// shader (edge.vert), the pre-expanded baseline (edge_expanded.vert) and
// the geometry-shader baseline (edge.geom), so all three draw the same
// quads: strokeQuad() does the per-edge work, emitCorner() writes one
// corner. Included after edge_common.glsl.

// STROKE_QUAD_ONLY (the compute stroke path, stroke_bin.glsl): strokeQuad()
// and its helpers without the vertex stage's outputs.
#ifndef STROKE_QUAD_ONLY
layout(location = 0) noperspective out float outAlong;   // pixels from the stroke's start
layout(location = 1) noperspective out float outAcross;  // 0..1 across the stroke
layout(location = 2) flat out float outLength;           // stroke length in pixels
layout(location = 3) flat out vec4 outColor;             // linear rgb, alpha
layout(location = 4) flat out uint outMiddleOnly;        // LOD tier "middle only": no caps
#endif

uint hash(uint x) {
    x ^= x >> 16; x *= 0x7feb352du;
    x ^= x >> 15; x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// Uniform in [-1, 1), fixed per edge and draw k: the same every frame.
float rnd(uint seed, uint k) {
    return float(hash(seed ^ (k * 0x9e3779b9u)) >> 8) * (2.0 / 16777216.0) - 1.0;
}

#ifndef STROKE_QUAD_ONLY
void cull() {
    gl_Position = vec4(0.0, 0.0, -1.0, 1.0);  // outside the depth range: clipped
    outAlong = 0.0; outAcross = 0.0; outLength = 0.0; outColor = vec4(0.0); outMiddleOnly = 0u;
}
#endif

// World size of one pixel at point p.
float pixelSize(vec3 p) {
    if (frame.orthographic != 0u) return frame.unitPixelSize;
    return max(dot(p - frame.eye, frame.viewDir), 1e-3) * frame.unitPixelSize;
}

// Pulls p toward the eye along its view ray (no shift on screen) so the
// stroke wins the depth test against the faces it lies on: a constant part
// (fraction of the distance) plus a slope part covering the half width of
// the stroke over the steepest adjacent face. Documented in edge_pass.cpp.
vec3 pullTowardEye(vec3 p, float halfWidthPx, float slope) {
    float px = pixelSize(p);
    if (frame.orthographic != 0u) {
        float bias = style.depthBias * frame.unitPixelSize * frame.imageSize.y +
                     (halfWidthPx + 1.0) * px * slope * style.slopeBias;
        return p - frame.viewDir * bias;
    }
    vec3 d = p - frame.eye;
    float dist = length(d);
    float bias = dist * style.depthBias + (halfWidthPx + 1.0) * px * slope * style.slopeBias;
    return frame.eye + d * max(1.0 - bias / max(dist, 1e-3), 0.05);
}

layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer ObjectLodList { uint lod[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ObjectList { GpuObject objects[]; };

// Panoramic height scaling: the edge moves with the faces it lies on (the
// same function of the same corners as in tone.vert), and its faces'
// normals tilt with the part it lies in.
void scaleEdge(uint building, inout vec3 p0, inout vec3 p1, inout vec3 n0, inout vec3 n1) {
    if (frame.heightScaled == 0u || building >= pc.objectCount) return;
    GpuObject o = ObjectList(pc.objectAddress).objects[building];
    float s = partScale(min(p0.z, p1.z), o.eave, frame.bodyScale, frame.roofScale);
    p0 = scalePoint(p0, o.ground, o.eave, frame.bodyScale, frame.roofScale);
    p1 = scalePoint(p1, o.ground, o.eave, frame.bodyScale, frame.roofScale);
    n0 = scaleNormal(n0, s);
    n1 = scaleNormal(n1, s);  // a zero normal (boundary edge) stays zero
}

#include "edge_tier.glsl"

// One edge's stroke quad in screen space (pixels), before corner emission.
struct StrokeQuad {
    vec2 a0, a1;     // start and end of the stroke's centre line
    vec2 perp;       // unit, across the stroke
    float w0, w1;    // widths at start and end (px)
    float za, zb;    // depths at start and end
    float total;     // stroke length (px)
    vec4 color;      // linear rgb (fogged), alpha
    uint middleOnly;
};

// The stroke quad of edge `e` of object `object` (gl_InstanceIndex of the
// cull pass's commands); false when the edge draws nothing this frame.
bool strokeQuad(GpuEdge e, uint object, out StrokeQuad q) {
    uint cls = e.classFlags & EDGE_CLASS_MASK;
    vec4 color = style.classColor[min(cls, uint(EDGE_CLASS_COUNT - 1))];
    if (color.a <= 0.0) return false;
    uint middleOnly = (style.flags & EDGE_FLAG_MIDDLE_ONLY) != 0u ? 1u : 0u;
    bool perEdge = false;
    if (pc.useLod != 0u) {
        // The cull pass's tier and fade for this object (edge LOD, paper section 5).
        uint lod = ObjectLodList(pc.lodAddress).lod[object];
        perEdge = (style.flags & EDGE_FLAG_EDGE_TIERS) != 0u && (lod & OBJECT_LOD_PER_EDGE) != 0u;
        if (perEdge) lod = TIER_FULL | (0xffffu << OBJECT_LOD_FADE_SHIFT);  // the edge's own below
        if ((lod & OBJECT_LOD_TIER_MASK) == TIER_MIDDLE) middleOnly = 1u;
        color.a *= float(lod >> OBJECT_LOD_FADE_SHIFT) / 65535.0;
        if (color.a <= 0.0) return false;
    }
    uint flags = style.flags;

    vec3 p0 = e.p0, p1 = e.p1;
    vec3 n0 = unpackSnorm4x8(e.n0).xyz, n1 = unpackSnorm4x8(e.n1).xyz;
    scaleEdge(e.building, p0, p1, n0, n1);
    if (perEdge) {
        float fade;
        uint tier = edgeTier(p0, p1, fade);
        if (tier == TIER_CULLED) return false;  // a degenerate quad
        if (tier == TIER_MIDDLE) middleOnly = 1u;
        color.a *= fade;
        if (color.a <= 0.0) return false;
    }
    bool boundary = dot(n1, n1) < 0.25;
    vec3 mid = 0.5 * (p0 + p1);
    vec3 toEye = frame.orthographic != 0u ? -frame.viewDir : normalize(frame.eye - mid);
    float f0 = dot(n0, toEye), f1 = boundary ? f0 : dot(n1, toEye);
    bool front0 = f0 > -1e-3, front1 = f1 > -1e-3;  // edge-on faces count as facing the eye
    if ((flags & EDGE_FLAG_KEEP_BACKFACING) == 0u && !boundary && !front0 && !front1) return false;
    bool silhouette = !boundary && front0 != front1;
    if ((flags & EDGE_FLAG_FEATURES) != 0u) {
        bool crease = !boundary && dot(n0, n1) < style.cosCrease;
        if (!(boundary || silhouette || crease)) return false;
    } else if (cls == EDGE_SMOOTH && !silhouette) {
        return false;  // smooth edges only ever show as silhouettes
    }

    // Per-edge jitter from the edge's own seed and the style's seed.
    uint seed = e.seed ^ hash(style.seed + 0x51ed27u);
    cls = min(cls, uint(EDGE_CLASS_COUNT - 1));
    float width = style.classWidth[cls].x * max(1.0 + style.widthSpread * rnd(seed, 1u), 0.05);
    // The viewer's selection: its strokes wider, in the highlight colour, opaque.
    bool selected = frame.selectedObject != SELECTED_NONE && e.building == frame.selectedObject;
    if (selected) width *= 1.75;
    float bright = max(1.0 + style.brightnessSpread * rnd(seed, 2u), 0.0);
    float alpha = color.a * clamp(1.0 + style.alphaSpread * rnd(seed, 3u), 0.0, 1.0);
    float over0 = style.overshootMean + style.overshootSpread * rnd(seed, 4u);
    float over1 = style.overshootMean + style.overshootSpread * rnd(seed, 5u);
    float tilt = style.tiltMean + style.tiltSpread * rnd(seed, 6u);

    bool worldWidth = (flags & EDGE_FLAG_WORLD_WIDTH) != 0u;
    float w0 = worldWidth ? width / pixelSize(p0) : width;
    float w1 = worldWidth ? width / pixelSize(p1) : width;

    // Steepest front-facing adjacent face, for the slope-scaled depth bias.
    float slope = 0.0;
    for (int i = 0; i < 2; ++i) {
        float f = i == 0 ? f0 : f1;
        if (f > 0.0) {
            float c = clamp(f, 0.05, 1.0);  // snorm8 normals can be a hair longer than 1
            slope = max(slope, sqrt(max(1.0 - c * c, 0.0)) / c);
        }
    }
    slope = min(slope, style.maxSlope);
    vec4 c0 = frame.viewProj * vec4(pullTowardEye(p0, 0.5 * w0, slope), 1.0);
    vec4 c1 = frame.viewProj * vec4(pullTowardEye(p1, 0.5 * w1, slope), 1.0);

    // Clip the segment to the near plane (reversed Z: visible where z <= w).
    float d0 = c0.w - c0.z, d1 = c1.w - c1.z;
    if (d0 < 0.0 && d1 < 0.0) return false;
    if (d0 < 0.0) c0 = mix(c0, c1, d0 / (d0 - d1));
    if (d1 < 0.0) c1 = mix(c1, c0, d1 / (d1 - d0));
    if (c0.w <= 1e-6 || c1.w <= 1e-6) return false;

    vec2 vp = frame.viewportSize;
    vec2 s0 = (c0.xy / c0.w * 0.5 + 0.5) * vp, s1 = (c1.xy / c1.w * 0.5 + 0.5) * vp;
    float z0 = c0.z / c0.w, z1 = c1.z / c1.w;
    vec2 d = s1 - s0;
    float len = length(d);
    vec2 u = len > 1e-4 ? d / len : vec2(1.0, 0.0);  // seen end-on: a dot, not a sliver
    if ((flags & EDGE_FLAG_RELATIVE_LENGTH) != 0u) { over0 *= len; over1 *= len; }
    // A stroke is never shorter than it is wide (end-on edges stay visible).
    float total = len + over0 + over1;
    float wMax = max(w0, w1);
    if (total < wMax) { float grow = 0.5 * (wMax - total); over0 += grow; over1 += grow; total = wMax; }
    float t0 = len > 1e-4 ? -over0 / len : 0.0, t1 = len > 1e-4 ? 1.0 + over1 / len : 0.0;
    vec2 a0 = s0 - u * over0, a1 = s1 + u * over1;
    // Overshoot keeps the endpoints' depth: extrapolating it along a nearly
    // end-on edge would throw the stroke in front of or behind everything.
    float za = mix(z0, z1, clamp(t0, 0.0, 1.0)), zb = mix(z0, z1, clamp(t1, 0.0, 1.0));
    // Tilt: rotate the stroke about its midpoint.
    vec2 m = 0.5 * (a0 + a1);
    float ct = cos(tilt), st = sin(tilt);
    mat2 rot = mat2(ct, st, -st, ct);
    a0 = m + rot * (a0 - m);
    a1 = m + rot * (a1 - m);
    vec2 dir = rot * u;
    vec2 perp = vec2(-dir.y, dir.x);

    vec3 rgb = color.rgb * bright;
    if (frame.fogStrength > 0.0) {
        float dist = length(mid - frame.eye);
        float f = clamp((dist - frame.fogStart) / max(frame.fogEnd - frame.fogStart, 1e-3), 0.0, 1.0);
        rgb = mix(rgb, frame.fogColor.rgb, f * frame.fogStrength);
    }
    q.a0 = a0; q.a1 = a1; q.perp = perp;
    q.w0 = w0; q.w1 = w1; q.za = za; q.zb = zb; q.total = total;
    if (selected) { rgb = unpackUnorm4x8(frame.selectionColor).rgb; alpha = 1.0; }
    q.color = vec4(rgb, alpha);
    q.middleOnly = middleOnly;
    return true;
}

#ifndef STROKE_QUAD_ONLY
// Writes corner `corner` (0..5) of the quad: triangles (0,1,2) and (3,4,5)
// of start-/end- x side-/side+ (corners 0, 1, 2, 5 as a strip: the same two).
void emitCorner(StrokeQuad q, uint corner) {
    const uint along[6] = uint[6](0u, 1u, 0u, 0u, 1u, 1u);
    const float side[6] = float[6](-1.0, -1.0, 1.0, 1.0, -1.0, 1.0);
    vec2 vp = frame.viewportSize;
    uint a = along[corner];
    vec2 s = (a == 0u ? q.a0 : q.a1) + q.perp * side[corner] * 0.5 * (a == 0u ? q.w0 : q.w1);
    float z = a == 0u ? q.za : q.zb;
    gl_Position = vec4(s / vp * 2.0 - 1.0, clamp(z, 0.0, 1.0), 1.0);
    outAlong = a == 0u ? 0.0 : q.total;
    outAcross = side[corner] * 0.5 + 0.5;
    outLength = q.total;
    outColor = q.color;
    outMiddleOnly = q.middleOnly;
}

// Vertex stages: corner `corner` of edge `e`'s quad, or a clipped vertex.
void expandEdge(GpuEdge e, uint object, uint corner) {
    StrokeQuad q;
    if (strokeQuad(e, object, q)) emitCorner(q, corner);
    else cull();
}
#endif
