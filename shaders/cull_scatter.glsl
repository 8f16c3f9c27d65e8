// Deterministic cull, step 3 (included by cull_scatter.comp and
// cull_scatter_subgroup.comp, which define ranks()): every visible object
// writes its commands at its group's base plus its rank among the visible
// objects before it in the group: commands end up in object order, the same
// every run.
void main() {
    uint i = objectIndex();
    uint lod = i < cull.objectCount ? objectLod[i] : TIER_CULLED;
    bool faces = (lod & OBJECT_LOD_FACES) != 0u;
    bool edges = (lod & OBJECT_LOD_TIER_MASK) != TIER_CULLED;
    uvec2 rank = ranks(faces, edges);  // every invocation: it synchronizes the workgroup
    if (!faces && !edges) return;
    uint g = groupIndex(), G = objectGroups();
    GpuObject o = objects[i];
    if (faces) writeFaceCommand(faceCommandBase() + groups[CULL_GROUP_BASES(G, g)] + rank.x, o, i);
    if (edges) writeEdgeCommand(groups[CULL_GROUP_BASES(G, g) + 1u] + rank.y, o, i);
}
