// Which edges cast a ground shadow, and from where: shadow.vert and the
// command step (shadow_commands.comp) decide it with these same functions.
// Needs cross2(), `shadow` (ShadowUniforms) and height_scale.glsl included first.

// A caster's quad is drawn indexed: SHADOW_QUAD_INDICES indices (two
// triangles, as many as a stroke's EDGE_QUAD_VERTICES, so the host's draws
// count edges alike) whose values are SHADOW_QUAD_CORNERS vertices an edge:
// lavapipe shades the two shared corners once, not twice
// (render/shadow_pass.cpp: the index buffer, kQuadCorners/kQuadIndices).
#define SHADOW_QUAD_CORNERS 4u
#define SHADOW_QUAD_INDICES 6u

// The world position of an edge endpoint as the faces draw it (panoramic
// height scaling, height_scale.glsl).
vec3 casterPoint(vec3 p, GpuObject o) {
    return shadow.heightScaled != 0u ? scalePoint(p, o.ground, o.eave, shadow.bodyScale, shadow.roofScale) : p;
}

// Whether a face of this normal faces the light. The light is (-off, 1)
// up to its length (off = -L.xy / L.z); height scaling stretches slopes by
// the roof factor (a vertical wall's answer does not change with it; the
// closed shells this is used for have vertical walls and sloped roofs).
bool facesLight(vec3 n, vec2 off) {
    float slope = shadow.heightScaled != 0u ? shadow.roofScale : 1.0;
    return n.z - slope * dot(n.xy, off) > 1e-4;
}

// True when the sweep goes into the object: every adjacent face that is
// not (nearly) horizontal faces against the offset; the footprint and the
// far side's quads cover that region. Needs no face to be lit the right
// way round: the rule for meshes whose winding may be inconsistent.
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

// True when the edge lies on the object's outline as the light sees it:
// one adjacent face lit and the other not, or only one face (an open
// mesh's border). The shadow of a solid standing on its base is the union
// of its outline edges' sweeps (and the footprint, which it covers); an
// edge between two lit faces, or two unlit ones, sweeps inside that union.
bool onLightOutline(GpuEdge e, vec2 off) {
    vec3 n0 = unpackSnorm4x8(e.n0).xyz, n1 = unpackSnorm4x8(e.n1).xyz;
    if (dot(n1, n1) < 0.25) return true;  // a boundary edge (no second face)
    return facesLight(n0, off) != facesLight(n1, off);
}

// An edge's endpoints as they cast (casterPoint) and their heights above
// the object's base.
struct CasterEdge {
    vec3 p0, p1;
    float h0, h1;
};

CasterEdge casterEdge(GpuEdge e, GpuObject o) {
    CasterEdge c;
    c.p0 = casterPoint(e.p0, o);
    c.p1 = casterPoint(e.p1, o);
    float base = o.boxMin.z;
    c.h0 = max(c.p0.z - base, 0.0);
    c.h1 = max(c.p1.z - base, 0.0);
    return c;
}

// False when the edge's quad has no area (at ground level, along the light,
// no offset) or lies inside its object's shadow: off the light's outline
// for closed shells, sweeping into the object for other meshes (their
// normals' signs are not to be trusted).
bool castsShadow(GpuEdge e, GpuObject o, out CasterEdge c) {
    c = casterEdge(e, o);
    vec2 off = shadow.offsetPerMetre, edge = c.p1.xy - c.p0.xy;
    if (max(c.h0, c.h1) < 1e-3 || abs(cross2(edge, off)) <= 1e-4 * length(edge) * length(off)) return false;
    return shadow.closedShells != 0u ? onLightOutline(e, off) : !sweepsInward(e, off);
}

// Trees (OBJECT_FLAG_TREES) cast one ground quad each, not one per crown
// edge: an ellipse, the crown's shadow, and the trunk's line to it. A
// tree's edges are TREE_EDGES consecutive ones of its group's range
// (city/tree_mesh.cpp); the first starts at the crown's top and ends on its
// widest ring, the TREE_EDGE_BOTTOM-th starts at its bottom.
bool isTreeEdge(GpuObject o) { return (o.flags & OBJECT_FLAG_TREES) != 0u; }
bool isTreeFirstEdge(GpuObject o, uint edge) { return (edge - o.firstEdge) % TREE_EDGES == 0u; }

struct TreeShadow {
    vec2 centre;   // of the crown's ellipse on the ground
    vec2 along;    // unit ground direction of the light's offset
    float a, b;    // its half axes along and across
    vec2 foot;     // the trunk's foot
    float height;  // of the crown's centre above the base (penumbra, trunk)
};

TreeShadow treeShadow(GpuEdge top, GpuEdge bottom, GpuObject o) {
    vec3 t = casterPoint(top.p0, o), ring = casterPoint(top.p1, o), btm = casterPoint(bottom.p0, o);
    vec3 c = 0.5 * (t + btm);
    float halfHeight = 0.5 * (t.z - btm.z), r = length(ring.xy - c.xy);
    vec2 off = shadow.offsetPerMetre;
    float offLen = length(off);
    TreeShadow s;
    s.height = max(c.z - o.boxMin.z, 0.0);
    s.foot = c.xy;
    s.centre = c.xy + s.height * off;
    s.along = offLen > 1e-6 ? off / offLen : vec2(1.0, 0.0);
    // The spheroid (r, r, halfHeight) projected along the light: r across, and
    // sqrt(r^2 + (halfHeight |off|)^2) along.
    s.a = sqrt(r * r + halfHeight * halfHeight * offLen * offLen);
    s.b = r;
    return s;
}
