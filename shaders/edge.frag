#version 460
// Edge pass, fragment stage: the stroke's ink (stroke_ink.glsl: start cap,
// repeated middle, end cap from one texture array; no descriptor indexing
// on lavapipe), blended over the faces by the pipeline.
#extension GL_GOOGLE_include_directive : require
#include "edge_common.glsl"

layout(set = 1, binding = 1) uniform sampler2DArray strokes;

#include "stroke_ink.glsl"

layout(location = 0) noperspective in float inAlong;
layout(location = 1) noperspective in float inAcross;
layout(location = 2) flat in float inLength;
layout(location = 3) flat in vec4 inColor;
layout(location = 4) flat in uint inMiddleOnly;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 ink;
    if (!strokeInk(inAlong, inAcross, inLength, inColor, inMiddleOnly != 0u, pc.hiddenPass != 0u, ink)) discard;
    outColor = ink;
}
