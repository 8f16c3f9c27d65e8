#version 460
// Tone-shading pass, vertex stage: positions, flat normals and a packed
// material word per vertex (faces are flat, so vertices are per face), and
// the face's colour hint: the 4th byte of the normal (attribute 3 reads the
// same bytes unsigned), looked up in the scene's hint table. With height
// scaling or windows on it reads the vertex's object record (the building
// index of its material word): scaled positions and normals
// (height_scale.glsl), and the wall's floors and width for tone.frag.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared_types.h"
#include "height_scale.glsl"
#include "tone_features.glsl"

layout(location = 0) in vec3 inPos;
layout(location = 1) in vec4 inNormal;   // snorm8x4 (w: not a normal component)
layout(location = 2) in uint inMaterial;
layout(location = 3) in uvec4 inNormalBytes;  // the normal's bytes; w: colour hint index (0 none)
layout(location = 4) in float inWallAlong;    // fraction of its wall's width (wall_coordinates.hpp)
layout(location = 5) in float inWallWidth;    // the wall's width (m); 0: no vertical wall

layout(set = 0, binding = 0, std140) readonly buffer Frame { FrameUniforms frame; };

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer HintTable { vec4 colors[HINT_TABLE_SIZE]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ObjectList { GpuObject objects[]; };

layout(push_constant) uniform Push {
    uvec2 hintAddress;    // device address of the scene's HINT_TABLE_SIZE vec4 hint colours
    uvec2 objectAddress;  // of its GpuObject records
    uint objectCount;
} pc;

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec3 outWorld;
layout(location = 2) flat out uint outMaterial;
layout(location = 3) flat out vec4 outHint;  // rgb: hint colour (linear); a: 1 with a hint, 0 without
// Procedural windows, in wall cells (one bay wide, one floor tall): x the
// body's floors (0: no windows on this face), y a floor's height on screen
// at unit view depth (px; orthographic: at any), z 1 / the fade band (px).
layout(location = 4) flat out vec4 outWall;
// x bays from the wall's start, y floors above the ground, z view depth
// (orthographic: 1): all linear in the world, so interpolation keeps them exact.
layout(location = 5) out vec3 outWallPos;

// The wall's cells: the object's floor height (or the style's) fitted so a
// whole number of floors fills the body exactly (a wall of N floors shows N
// rows), round(width / bay_width) bays filling its width. No windows on
// faces other than vertical walls, on walls of objects with windows of
// their own, on patch prisms, on walls narrower than half a bay or bodies
// lower than half a floor.
void setWindows(GpuObject o, uint cls, vec3 pos) {
    bool wall = cls == SURFACE_WALL && inWallWidth > 0.0 &&
                (o.flags & (OBJECT_FLAG_OWN_WINDOWS | OBJECT_FLAG_GENERALIZED)) == 0u;
    float body = o.eave - o.ground;
    float fh = o.floorHeight > 0.0 ? o.floorHeight : frame.windowFloorHeight;
    float floors = round(body / max(fh, 1e-3));
    float bays = round(inWallWidth / max(frame.windowShape.w, 1e-3));
    if (!wall || floors < 1.0 || bays < 1.0) return;
    float scaledFloor = body / floors * (frame.heightScaled != 0u ? frame.bodyScale : 1.0);
    outWall = vec4(floors, scaledFloor / frame.unitPixelSize, 1.0 / max(frame.windowFadePx, 1e-3), 0.0);
    float depth = frame.orthographic != 0u ? 1.0 : dot(pos - frame.eye, frame.viewDir);
    outWallPos = vec3(inWallAlong * bays, (inPos.z - o.ground) * floors / body, depth);
}

void main() {
    vec3 pos = inPos;
    vec3 normal = inNormal.xyz;
    uint cls = inMaterial & MATERIAL_CLASS_MASK;
    outWall = vec4(0.0);
    outWallPos = vec3(0.0);
    uint object = inMaterial >> MATERIAL_BUILDING_SHIFT;
    bool scaled = kHeightScaleCode && frame.heightScaled != 0u;
    bool windows = kWindowCode && frame.windowsEnabled != 0u;
    if ((scaled || windows) && object < pc.objectCount) {
        GpuObject o = ObjectList(pc.objectAddress).objects[object];
        if (scaled) {
            pos = scalePoint(inPos, o.ground, o.eave, frame.bodyScale, frame.roofScale);
            normal = scaleNormal(normal, cls == SURFACE_ROOF ? frame.roofScale : frame.bodyScale);
        }
        if (windows) setWindows(o, cls, pos);
    }
    gl_Position = frame.viewProj * vec4(pos, 1.0);
    outNormal = normal;
    outWorld = pos;
    outMaterial = inMaterial;
    uint hint = inNormalBytes.w;
    outHint = vec4(0.0);
    if (kHintCode && hint != 0u && frame.hintStrength > 0.0) outHint = vec4(HintTable(pc.hintAddress).colors[hint].rgb, 1.0);
}
