// Screen-space edge detection (issue 6c baseline, the usual game-engine
// post-process), shared by screen_edges.comp (single-sample depth) and
// screen_edges_ms.comp (sample 0 of multisampled depth). Per pixel, from
// the depth buffer only (the tone pass writes no normals):
//  - depth edge: linearize reversed-Z depth to view depth z; on a plane 1/z
//    (perspective) or z (orthographic) is affine in screen space, so the
//    centre predicted from its two neighbours along an axis is exact and
//    g = (z_pred - z) / z is zero; g > depthThreshold marks the NEAR side
//    of a jump (one pixel wide, on the occluding surface). Using second
//    differences keeps grazing planes (the ground near the horizon) clean.
//  - crease: view-space positions of the centre and its 4 neighbours give
//    the normals of the 4 triangles around the pixel; on a plane they agree,
//    across a crease they differ by its dihedral angle (marks ~2 px: both
//    sides). Triangles reaching over a depth jump or into the sky are skipped.
// Writes straight rgba (colour, alpha) for screen_edges.frag; the outermost
// pixel ring (no neighbours on one side) is left blank.

layout(local_size_x = 8, local_size_y = 8) in;

#ifdef MULTISAMPLED
layout(set = 0, binding = 0) uniform sampler2DMS depthTex;
#define FETCH_DEPTH(p) texelFetch(depthTex, p, 0).r
#else
layout(set = 0, binding = 0) uniform sampler2D depthTex;
#define FETCH_DEPTH(p) texelFetch(depthTex, p, 0).r
#endif
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D edgeImage;

layout(push_constant) uniform Push {
    vec4 proj;        // x: near, y: far, z: 1 orthographic, w: unused
    vec4 scale;       // xy: view-space x, y per unit z at ndc 1 (perspective: tan of the half fovs) or half extents (ortho); z: depth threshold; w: cos(crease angle)
    vec4 silhouette;  // rgb (linear), a: alpha (0: off)
    vec4 crease;
    uvec4 size;       // xy: target size
} pc;

const float kContinuity = 0.1;  // |g| above this: the axis spans a depth jump (no crease triangles across)

float linearDepth(float d) {
    float n = pc.proj.x, f = pc.proj.y;
    if (pc.proj.z > 0.5) return f - d * (f - n);
    return n * f / (d * (f - n) + n);
}

vec3 viewPos(ivec2 p, float z) {
    vec2 ndc = (vec2(p) + 0.5) / vec2(pc.size.xy) * 2.0 - 1.0;
    return pc.proj.z > 0.5 ? vec3(ndc * pc.scale.xy, z) : vec3(ndc * pc.scale.xy * z, z);
}

// Signed relative gap of the centre against the prediction from its two
// neighbours (see above); positive when the neighbours lie farther.
float gap(float zc, float za, float zb) {
    float pred = pc.proj.z > 0.5 ? 0.5 * (za + zb) : 2.0 / (1.0 / za + 1.0 / zb);
    return (pred - zc) / max(abs(zc), 1e-6);
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(pc.size.x) || p.y >= int(pc.size.y)) return;
    ivec2 lim = ivec2(pc.size.xy) - 1;
    const ivec2 off[4] = ivec2[4](ivec2(1, 0), ivec2(0, 1), ivec2(-1, 0), ivec2(0, -1));  // r, d, l, u
    float dc = FETCH_DEPTH(p);
    vec4 outColor = vec4(0.0);
    bool border = any(equal(p, ivec2(0))) || any(equal(p, lim));
    if (dc > 0.0 && !border) {  // not sky (cleared to 0: reversed Z)
        float zc = linearDepth(dc);
        float z[4];
        bool sky[4];
        for (int i = 0; i < 4; ++i) {
            float d = FETCH_DEPTH(p + off[i]);
            sky[i] = d <= 0.0;
            z[i] = sky[i] ? 1e30 : linearDepth(d);
        }
        float gx = gap(zc, z[0], z[2]), gy = gap(zc, z[1], z[3]);
        if (sky[0] || sky[2]) gx = 1.0;
        if (sky[1] || sky[3]) gy = 1.0;
        bool depthEdge = max(gx, gy) > pc.scale.z;
        bool continuousX = abs(gx) < kContinuity, continuousY = abs(gy) < kContinuity;
        bool creaseEdge = false;
        if (!depthEdge && continuousX && continuousY) {
            vec3 c = viewPos(p, zc);
            vec3 n[4];
            for (int i = 0; i < 4; ++i) {
                vec3 a = viewPos(p + off[i], z[i]) - c, b = viewPos(p + off[(i + 1) & 3], z[(i + 1) & 3]) - c;
                n[i] = normalize(cross(a, b));
            }
            float m = 1.0;
            for (int i = 0; i < 4; ++i)
                for (int j = i + 1; j < 4; ++j) m = min(m, dot(n[i], n[j]));
            creaseEdge = m < pc.scale.w;
        }
        if (depthEdge) outColor = pc.silhouette;
        else if (creaseEdge) outColor = pc.crease;
    }
    imageStore(edgeImage, p, outColor);
}
