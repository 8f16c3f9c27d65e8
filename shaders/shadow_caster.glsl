// Which edges cast a ground shadow, and from where: shadow.vert and the
// command step (shadow_commands.comp) decide it with these same functions.
// Needs cross2(), `shadow` (ShadowUniforms) and height_scale.glsl included first.

// The world position of an edge endpoint as the faces draw it (panoramic
// height scaling, height_scale.glsl).
vec3 casterPoint(vec3 p, GpuObject o) {
    return shadow.heightScaled != 0u ? scalePoint(p, o.ground, o.eave, shadow.bodyScale, shadow.roofScale) : p;
}

// True when the sweep goes into the object: every adjacent face that is
// not (nearly) horizontal faces against the offset; the footprint and the
// far side's quads cover that region.
bool sweepsInward(GpuEdge e, vec2 off) {
    vec3 n[2] = vec3[2](unpackSnorm4x8(e.n0).xyz, unpackSnorm4x8(e.n1).xyz);
    bool any = false;
    for (int k = 0; k < 2; ++k) {
        float horizontal = length(n[k].xy);
        if (horizontal < 0.1) continue;  // a roof or a missing face: says nothing
        any = true;
        if (dot(n[k].xy, off) >= -1e-3 * horizontal * length(off)) return false;
    }
    return any;
}

// An edge's endpoints as they cast (casterPoint) and their heights above
// the object's base.
struct CasterEdge {
    vec3 p0, p1;
    float h0, h1;
};

// False when the edge's quad has no area (at ground level, along the light,
// no offset) or sweeps into its object.
bool castsShadow(GpuEdge e, GpuObject o, out CasterEdge c) {
    c.p0 = casterPoint(e.p0, o);
    c.p1 = casterPoint(e.p1, o);
    float base = o.boxMin.z;
    c.h0 = max(c.p0.z - base, 0.0);
    c.h1 = max(c.p1.z - base, 0.0);
    vec2 off = shadow.offsetPerMetre, edge = c.p1.xy - c.p0.xy;
    if (max(c.h0, c.h1) < 1e-3 || abs(cross2(edge, off)) <= 1e-4 * length(edge) * length(off)) return false;
    return !sweepsInward(e, off);
}
