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
// Procedural windows: x floor height, y body height (ground to eave), z wall
// width (m, unscaled); w 1 where the face gets windows, else 0.
layout(location = 4) flat out vec4 outWall;
layout(location = 5) out vec2 outWallPos;    // metres along the wall, above the ground (unscaled)

// The wall's floors: the object's floor height (or the style's), fitted so
// a whole number of floors fills the body exactly (a wall of N floors shows
// N rows); no windows on faces other than vertical walls, on walls of
// objects with windows of their own, on patch prisms, below one floor.
void setWindows(GpuObject o, uint cls) {
    bool wall = cls == SURFACE_WALL && inWallWidth > 0.0 &&
                (o.flags & (OBJECT_FLAG_OWN_WINDOWS | OBJECT_FLAG_GENERALIZED)) == 0u;
    float body = o.eave - o.ground;
    float fh = o.floorHeight > 0.0 ? o.floorHeight : frame.windowFloorHeight;
    float floors = round(body / max(fh, 1e-3));
    if (!wall || floors < 1.0) return;
    outWall = vec4(body / floors, body, inWallWidth, 1.0);
    outWallPos = vec2(inWallAlong * inWallWidth, inPos.z - o.ground);
}

void main() {
    vec3 pos = inPos;
    vec3 normal = inNormal.xyz;
    uint cls = inMaterial & MATERIAL_CLASS_MASK;
    outWall = vec4(0.0);
    outWallPos = vec2(0.0);
    uint object = inMaterial >> MATERIAL_BUILDING_SHIFT;
    if ((frame.heightScaled != 0u || frame.windowsEnabled != 0u) && object < pc.objectCount) {
        GpuObject o = ObjectList(pc.objectAddress).objects[object];
        if (frame.heightScaled != 0u) {
            pos = scalePoint(inPos, o.ground, o.eave, frame.bodyScale, frame.roofScale);
            normal = scaleNormal(normal, cls == SURFACE_ROOF ? frame.roofScale : frame.bodyScale);
        }
        if (frame.windowsEnabled != 0u) setWindows(o, cls);
    }
    gl_Position = frame.viewProj * vec4(pos, 1.0);
    outNormal = normal;
    outWorld = pos;
    outMaterial = inMaterial;
    uint hint = inNormalBytes.w;
    outHint = vec4(0.0);
    if (hint != 0u && frame.hintStrength > 0.0) outHint = vec4(HintTable(pc.hintAddress).colors[hint].rgb, 1.0);
}
