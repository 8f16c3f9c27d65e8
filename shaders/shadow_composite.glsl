// Shadow pass, composite (shadow_composite.frag, and _ms.frag for
// multisampled targets): blends the style's shadow colour over the target
// by mask x opacity. A multisampled mask is averaged over the pixel's
// samples (the colour is then blended into each of them alike): a face
// pixel has no shadowed sample, so only pixels where a face meets shadowed
// ground mix.
#include "shadow_common.glsl"

#ifdef MULTISAMPLED
layout(set = 1, binding = 2) uniform sampler2DMS mask;
#else
layout(set = 1, binding = 2) uniform sampler2D mask;
#endif

layout(location = 0) out vec4 outColor;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
#ifdef MULTISAMPLED
    int n = textureSamples(mask);
    float m = 0.0;
    for (int i = 0; i < n; ++i) m += texelFetch(mask, p, i).r;
    m /= float(n);
#else
    float m = texelFetch(mask, p, 0).r;
#endif
    float a = m * shadow.color.a;
    if (a <= 0.0) discard;
    outColor = vec4(shadow.color.rgb, a);
}
