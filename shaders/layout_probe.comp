#version 460
// For tests/render/test_gpu_layout.cpp only: reads every struct of
// shared_types.h the way the passes do (std140 per-frame blocks, std430
// storage buffers; push constants follow std430 too) and writes each member back, in declaration order and padding
// included, as 4-byte words. When GLSL lays a struct out as C++ does, the
// words written equal the C++ struct's words one for one.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"

layout(local_size_x = 1) in;

layout(set = 0, binding = 0, std140) readonly buffer Cull { CullUniforms cull; };
layout(set = 0, binding = 1, std140) readonly buffer Frame { FrameUniforms frame; };
layout(set = 0, binding = 2, std140) readonly buffer Edges { EdgeUniforms edgeStyle; };
layout(set = 0, binding = 3, std430) readonly buffer Objects { GpuObject objects[]; };
layout(set = 0, binding = 4, std430) readonly buffer Clusters { GpuCluster clusters[]; };
layout(set = 0, binding = 5, std430) readonly buffer Edges430 { GpuEdge edges[]; };
layout(set = 0, binding = 6, std430) readonly buffer Pushes { PyramidPush pyramidPushes[]; };
layout(set = 0, binding = 7, std140) readonly buffer Shadow { ShadowUniforms shadow; };
layout(set = 0, binding = 8, std430) readonly buffer Tiles { GpuTile tiles[]; };
// Struct s's words from s * LAYOUT_PROBE_STRIDE; count[s]: how many.
#define LAYOUT_PROBE_STRIDE 512
layout(set = 0, binding = 9, std430) writeonly buffer Probe { uint count[9]; uint words[]; } probe;

uint section = 0u, at = 0u;
void begin(uint s) { section = s; at = 0u; }
void end() { probe.count[section] = at; }
void put(uint v) { probe.words[section * LAYOUT_PROBE_STRIDE + at++] = v; }
void put(float v) { put(floatBitsToUint(v)); }
void put(vec2 v) { put(v.x); put(v.y); }
void put(uvec2 v) { put(v.x); put(v.y); }
void put(vec3 v) { put(v.x); put(v.y); put(v.z); }
void put(vec4 v) { put(v.x); put(v.y); put(v.z); put(v.w); }
void put(mat4 m) { for (int c = 0; c < 4; ++c) put(m[c]); }

void putCull() {
    for (int i = 0; i < 6; ++i) put(cull.planes[i]);
    put(cull.eye); put(cull.pixelsPerMetre);
    put(cull.lodFullPx); put(cull.lodMiddlePx); put(cull.lodFadePx); put(cull.maxEdgeDistance);
    put(cull.landmarkMargin); put(cull.strokeReachPx); put(cull.sinMaxTilt); put(cull.strokeReachM);
    put(cull.generalizeDistance); put(cull.pad0); put(cull.pad1); put(cull.pad2);
    put(cull.objectCount); put(cull.flags); put(cull.workgroups); put(cull.clusterCount);
    put(cull.viewProj);
    put(cull.viewDir); put(cull.pyramidLevels);
    put(cull.depthSlack); put(cull.depthSlackM); put(cull.pyramidSize);
    put(cull.bodyScale); put(cull.roofScale); put(cull.pad3); put(cull.pad4);
    put(cull.shadowOffsetPerMetre); put(cull.shadowPenumbraPerMetre); put(cull.shadows);
    put(cull.coarseBelowPx); put(cull.generalizeBelowPx); put(cull.pad5); put(cull.pad6);
    put(cull.maxScreenSpaceError); put(cull.tileCount); put(cull.pad7); put(cull.pad8);
}

void putFrame() {
    put(frame.viewProj);
    put(frame.eye); put(frame.pad0);
    put(frame.lightDir); put(frame.pad1);
    put(frame.darkBelow); put(frame.lightAbove); put(frame.toneLevels); put(frame.hintStrength);
    put(frame.sky);
    put(frame.fogColor);
    put(frame.fogStart); put(frame.fogEnd); put(frame.fogStrength); put(frame.pad2);
    put(frame.viewDir); put(frame.orthographic);
    put(frame.viewportSize); put(frame.unitPixelSize); put(frame.pad3);
    for (int i = 0; i < PALETTE_ROWS * 3; ++i) put(frame.palette[i]);
    for (int i = 0; i < SHADOW_CASCADES_MAX; ++i) put(frame.lightViewProj[i]);
    put(frame.cascadeFar); put(frame.cascadeBias); put(frame.cascadeOffset);
    put(frame.shadowCascades); put(frame.pad4); put(frame.selectedObject); put(frame.selectionColor);
    put(frame.windowShape);
    put(frame.windowFloorHeight); put(frame.windowsPx); put(frame.windowBandsPx); put(frame.windowFadePx);
    put(frame.windowsEnabled); put(frame.bodyScale); put(frame.roofScale); put(frame.heightScaled);
    put(frame.imageSize); put(frame.imageOffset);
}

void putEdgeStyle() {
    for (int i = 0; i < EDGE_CLASS_COUNT; ++i) put(edgeStyle.classColor[i]);
    for (int i = 0; i < EDGE_CLASS_COUNT; ++i) put(edgeStyle.classWidth[i]);
    put(edgeStyle.overshootMean); put(edgeStyle.overshootSpread); put(edgeStyle.tiltMean); put(edgeStyle.tiltSpread);
    put(edgeStyle.widthSpread); put(edgeStyle.brightnessSpread); put(edgeStyle.alphaSpread); put(edgeStyle.seed);
    put(edgeStyle.capLengthPx); put(edgeStyle.periodPx); put(edgeStyle.firstLayer); put(edgeStyle.pad0);
    put(edgeStyle.depthBias); put(edgeStyle.slopeBias); put(edgeStyle.maxSlope); put(edgeStyle.cosCrease);
    put(edgeStyle.hiddenAlpha); put(edgeStyle.hiddenDashPx); put(edgeStyle.flags); put(edgeStyle.pad1);
    put(edgeStyle.lod);
}

// Element 1 of each array: the array stride counts too.
void putObject() {
    GpuObject o = objects[1];
    put(o.sphere);
    put(o.boxMin); put(o.floorHeight);
    put(o.boxMax); put(o.eave);
    put(o.firstIndex); put(o.indexCount); put(o.firstEdge); put(o.edgeCount);
    put(o.flags); put(o.patchIndex); put(o.cluster); put(o.identity);
    put(o.patchCentre); put(o.ground);
    put(o.coarseFirstIndex); put(o.coarseIndexCount); put(o.patchRadius); put(o.tile);
}

void putCluster() {
    GpuCluster k = clusters[1];
    put(k.boxMin); put(k.maxObjectRadius);
    put(k.boxMax); put(k.hasLandmark);
    put(k.sphere);
    put(k.firstObject); put(k.objectCount); put(k.base); put(k.splitObjects);
    put(k.patchCentre); put(k.wholePatch);
}

void putEdge() {
    GpuEdge e = edges[1];
    put(e.p0); put(e.importance);
    put(e.p1); put(e.building);
    put(e.n0); put(e.n1); put(e.classFlags); put(e.seed);
}

void putPyramidPush() {
    PyramidPush p = pyramidPushes[1];
    put(p.srcSize); put(p.dstSize);
}

void putShadow() {
    put(shadow.color);
    put(shadow.offsetPerMetre); put(shadow.penumbraPerMetre); put(shadow.type);
    put(shadow.hatchNormal); put(shadow.hatchSpacing); put(shadow.hatchHalfWidth);
    put(shadow.hatchCross); put(shadow.source); put(shadow.depthPull); put(shadow.depthPullM);
    put(shadow.bodyScale); put(shadow.roofScale); put(shadow.heightScaled); put(shadow.closedShells);
}

void putTile() {
    GpuTile t = tiles[1];
    put(t.sphere);
    put(t.geometricError); put(t.parent); put(t.firstChild); put(t.childCount);
    put(t.flags); put(t.depth); put(t.firstObject); put(t.objectCount);
}

void main() {
    begin(0u); putCull(); end();
    begin(1u); putFrame(); end();
    begin(2u); putEdgeStyle(); end();
    begin(3u); putObject(); end();
    begin(4u); putCluster(); end();
    begin(5u); putEdge(); end();
    begin(6u); putPyramidPush(); end();
    begin(7u); putShadow(); end();
    begin(8u); putTile(); end();
}
