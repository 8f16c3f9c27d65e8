// Shadow pass, mask stage (shadow.frag: hard and hatched; shadow_soft.frag,
// with SHADOW_MASK_SOFT: soft): how much of this ground point the shadow covers,
// written to the single-channel mask with MAX blending, so overlapping quads
// (one object's, or neighbours') darken once, without seams. Depth-tested
// against the faces: a face in front of the ground is never shadowed.
//   hard:    1 (a tree's quad: inside its crown's ellipse or trunk line);
//   soft:    1 inside the quad, ramping to 0 across a penumbra that widens
//            with the distance from the caster (0 at the foot, k h at the
//            shadow of a point h above the base);
//   hatched: the coverage of parallel lines computed from the world ground
//            position (fixed on the ground as the camera moves),
//            anti-aliased over one pixel's ground footprint, optionally crossed.
// Fog thins the shadow as it does the faces.
// Only the soft variant reads the edge's feet and heights: llvmpipe sets up
// and interpolates every input a fragment shader declares, for every
// triangle and fragment, and hard or hatched shadows need only the ground
// point and, for a tree's quad, its ellipse (measured: the street view's
// mask in half the time).
#include "shadow_common.glsl"

layout(location = 0) in vec3 inGround;
#ifdef SHADOW_MASK_SOFT
layout(location = 1) flat in vec4 inFeet;
layout(location = 2) flat in vec2 inHeights;
#endif
layout(location = 3) flat in vec4 inTree;         // shadow.vert; z = 0: not a tree's quad
layout(location = 4) flat in float inTreeHeight;  // of its crown's centre above the base

layout(location = 0) out float outMask;

// Penumbra ramp beside the segment a-b whose penumbra is wa wide at a and wb at b.
float ramp(vec2 x, vec2 a, vec2 b, float wa, float wb) {
    vec2 ab = b - a;
    float t = clamp(dot(x - a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
    float w = mix(wa, wb, t);
    if (w <= 1e-6) return 0.0;
    return 1.0 - smoothstep(0.0, 1.0, length(x - (a + t * ab)) / w);
}

#ifdef SHADOW_MASK_SOFT
float softMask(vec2 x) {
    vec2 f0 = inFeet.xy, f1 = inFeet.zw, off = shadow.offsetPerMetre;
    float h0 = inHeights.x, h1 = inHeights.y;
    // x = f0 + a (f1 - f0) + b off: inside when 0 <= a <= 1 and 0 <= b <= h(a).
    vec2 edge = f1 - f0, d = x - f0;
    float det = cross2(edge, off);
    float a = cross2(d, off) / det, b = cross2(edge, d) / det;
    if (a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= mix(h0, h1, a)) return 1.0;
    float k = shadow.penumbraPerMetre;
    vec2 s0 = f0 + h0 * off, s1 = f1 + h1 * off;
    float m = max(ramp(x, f0, s0, 0.0, k * h0), ramp(x, f1, s1, 0.0, k * h1));
    return max(m, ramp(x, s0, s1, k * h0, k * h1));
}
#endif

// A tree's quad: its crown's ellipse (half axes inTree.z along the light,
// inTree.w across) and its trunk's line from the foot (the centre's shadow
// origin: inTreeHeight metres back along the offset) to the ellipse's
// centre; soft: ramping out over the penumbra of the crown's height.
float treeMask(vec2 x) {
    const float trunkRadius = TREE_TRUNK_RADIUS;
    vec2 off = shadow.offsetPerMetre;
    vec2 along = length(off) > 1e-6 ? normalize(off) : vec2(1.0, 0.0), across = vec2(-along.y, along.x);
    vec2 d = x - inTree.xy;
    float q = length(vec2(dot(d, along) / inTree.z, dot(d, across) / inTree.w));  // 1 on the ellipse
    float beyond = q > 1.0 ? (q - 1.0) * length(d) / q : 0.0;  // metres past the ellipse, along the ray from its centre
    vec2 seg = inTreeHeight * off, foot = inTree.xy - seg;
    float t = clamp(dot(x - foot, seg) / max(dot(seg, seg), 1e-12), 0.0, 1.0);
    float outside = max(min(beyond, length(x - foot - t * seg) - trunkRadius), 0.0);
    float pen = shadow.penumbraPerMetre * inTreeHeight;
    if (pen <= 1e-6) return outside > 0.0 ? 0.0 : 1.0;
    return 1.0 - smoothstep(0.0, 1.0, outside / pen);
}

// How many metres of ground one pixel spans along ground direction n at
// point p: the pixel (p_w metres across the view ray) stretched by
// 1 / sin(grazing angle) along the ray's ground direction. Computed, not
// taken from derivatives: a quad's border pixels would get their helper
// lanes' values, and the lines would flicker along every quad edge.
float groundPixel(vec3 p, vec2 n) {
    vec3 ray = frame.orthographic != 0u ? frame.viewDir : normalize(p - frame.eye);
    float across = frame.orthographic != 0u ? frame.unitPixelSize
                                            : max(dot(p - frame.eye, frame.viewDir), 1e-3) * frame.unitPixelSize;
    float flatLen = length(ray.xy);
    if (flatLen < 1e-6) return across;  // looking straight down
    vec2 along = ray.xy / flatLen;
    float stretch = 1.0 / max(abs(ray.z), 1e-3);
    return across * length(vec2(dot(n, along) * stretch, dot(n, vec2(-along.y, along.x))));
}

// Coverage of lines across unit direction n, shadow.hatchSpacing apart.
// Where a pixel spans half a spacing or more the lines cannot be told apart:
// they fade into their mean coverage (no moire in the distance).
float lines(vec3 p, vec2 n) {
    float c = dot(p.xy, n);
    float toLine = abs(fract(c / shadow.hatchSpacing + 0.5) - 0.5) * shadow.hatchSpacing;  // metres
    float pixel = max(groundPixel(p, n), 1e-6);  // metres per pixel across the lines
    float sharp = clamp((shadow.hatchHalfWidth - toLine) / pixel + 0.5, 0.0, 1.0);
    float mean = 2.0 * shadow.hatchHalfWidth / shadow.hatchSpacing;
    return mix(sharp, mean, smoothstep(0.5, 1.0, pixel / shadow.hatchSpacing));
}

float hatchMask(vec3 p) {
    vec2 n = shadow.hatchNormal;
    float m = lines(p, n);
    if (shadow.hatchCross != 0u) m = max(m, lines(p, vec2(-n.y, n.x)));
    return m;
}

void main() {
    float m = 1.0;
    if (inTree.z > 0.0) m = treeMask(inGround.xy);
#ifdef SHADOW_MASK_SOFT
    else m = softMask(inGround.xy);
#endif
    // No discard beside a tree's ellipse (0 blends to nothing): a discard
    // would move llvmpipe's depth test after the shader, for every fragment.
    if (shadow.type == SHADOW_TYPE_HATCHED) m *= hatchMask(inGround);
    if (frame.fogStrength > 0.0) {
        float dist = length(inGround - frame.eye);
        float f = clamp((dist - frame.fogStart) / max(frame.fogEnd - frame.fogStart, 1e-3), 0.0, 1.0);
        m *= 1.0 - f * frame.fogStrength;
    }
    outMask = m;
}
