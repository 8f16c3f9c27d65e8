// Depth pyramid, level 0 (included by depth_pyramid_base{,_ms}.comp with
// DEPTH_SAMPLER and fetchFarthest() defined): each texel takes the farthest
// depth (reversed Z: the minimum) over every source pixel it touches, so the
// pyramid never claims something is nearer than it is.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D dst;
layout(push_constant) uniform Push { uvec4 size; } push;  // xy: source size, zw: this level's size

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= push.size.z || p.y >= push.size.w) return;
    // Source pixels [floor(p * s / d), ceil((p + 1) * s / d)) in each axis.
    uvec2 lo = (p * push.size.xy) / push.size.zw;
    uvec2 hi = min(((p + 1u) * push.size.xy + push.size.zw - 1u) / push.size.zw, push.size.xy);
    float farthest = 1.0;
    for (uint y = lo.y; y < hi.y; ++y)
        for (uint x = lo.x; x < hi.x; ++x) farthest = min(farthest, fetchFarthest(ivec2(x, y)));
    imageStore(dst, ivec2(p), vec4(farthest));
}
