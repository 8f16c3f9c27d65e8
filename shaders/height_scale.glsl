// Panoramic height scaling (paper section 2): bodies taller, roofs flatter,
// so a bird's-eye view reads heights better. Heights are scaled about an
// object's ground (GpuObject::ground): the body, from the ground to the
// eave (GpuObject::eave), by `body`, what lies above the eave by `roof`.
// The map is continuous and increasing in z, so a face or edge between the
// two (a gable wall) keeps its corners on the scaled outline. Faces
// (tone.vert), strokes (edge_expand.glsl), cull bounds (cull_common.glsl)
// and anything else drawn from an object's geometry use these functions,
// and only when a factor is not 1 (FrameUniforms::heightScaled,
// CULL_FLAG_HEIGHT_SCALE): with both at 1 nothing is recomputed. The C++
// twin is engine/render/height_scale.cpp.

float scaleHeight(float z, float ground, float eave, float body, float roof) {
    float e = max(eave, ground);
    return ground + (min(z, e) - ground) * body + max(z - e, 0.0) * roof;
}

vec3 scalePoint(vec3 p, float ground, float eave, float body, float roof) {
    return vec3(p.xy, scaleHeight(p.z, ground, eave, body, roof));
}

// The normal of a plane whose heights are scaled by s (the inverse
// transpose of diag(1, 1, s), up to length): walls keep theirs, roofs tilt.
vec3 scaleNormal(vec3 n, float s) {
    vec3 m = vec3(n.xy * s, n.z);
    float len = length(m);
    return len > 1e-6 ? m / len : n;
}

// The factor of the part a face or edge lies in: the roof's when it lies
// wholly at or above the eave, the body's otherwise.
float partScale(float lowestZ, float eave, float body, float roof) {
    return lowestZ >= eave ? roof : body;
}
