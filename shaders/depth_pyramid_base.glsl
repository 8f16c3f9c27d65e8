// Depth pyramid, level 0 (included by depth_pyramid_base{,_ms}.comp with
// depthImage and fetchFarthest() defined): each texel takes the farthest
// depth (reversed Z: the minimum) over every source pixel it touches, so the
// pyramid never claims something is nearer than it is.
layout(local_size_x = PYRAMID_GROUP_SIZE, local_size_y = PYRAMID_GROUP_SIZE) in;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D dst;
layout(push_constant) uniform Push { PyramidPush push; };

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    uvec2 s = push.srcSize, d = push.dstSize;
    if (p.x >= d.x || p.y >= d.y) return;
    // Source pixels [floor(p * s / d), ceil((p + 1) * s / d)) in each axis.
    uvec2 lo = (p * s) / d;
    uvec2 hi = min(((p + 1u) * s + d - 1u) / d, s);
    float farthest = 1.0;
    for (uint y = lo.y; y < hi.y; ++y)
        for (uint x = lo.x; x < hi.x; ++x) farthest = min(farthest, fetchFarthest(ivec2(x, y)));
    imageStore(dst, ivec2(p), vec4(farthest));
}
