#include "models/gltf_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

namespace vedute::models::gltf {

namespace {

void checkChildrenExist(const Ctx& c, const tinygltf::Model& m) {
    const size_t nn = m.nodes.size();
    for (size_t i = 0; i < nn; ++i)
        for (int ch : m.nodes[i].children) {
            if (ch < 0 || size_t(ch) >= nn)
                c.fail("child " + std::to_string(ch) + " does not exist", "node " + std::to_string(i));
        }
}

// "node a -> node b -> ... -> node child": the cycle on the search path.
std::string cycleText(const std::vector<std::pair<int, size_t>>& stack, int child) {
    std::string loop;
    bool on = false;
    for (const auto& e : stack) {
        if (e.first == child) on = true;
        if (on) loop += "node " + std::to_string(e.first) + " -> ";
    }
    return loop + "node " + std::to_string(child);
}

// Iterative depth-first search over all nodes: 0 new, 1 on the path, 2 done.
void checkNoCycles(const Ctx& c, const tinygltf::Model& m) {
    const size_t nn = m.nodes.size();
    std::vector<uint8_t> state(nn, 0);
    std::vector<std::pair<int, size_t>> stack;
    for (size_t s = 0; s < nn; ++s) {
        if (state[s]) continue;
        stack.push_back({int(s), 0});
        state[s] = 1;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const auto& ch = m.nodes[size_t(node)].children;
            if (next >= ch.size()) {
                state[size_t(node)] = 2;
                stack.pop_back();
                continue;
            }
            int child = ch[next++];
            if (state[size_t(child)] == 1) c.fail("node cycle: " + cycleText(stack, child), "nodes");
            if (state[size_t(child)] == 0) {
                state[size_t(child)] = 1;
                stack.push_back({child, 0});
            }
        }
    }
}

void checkSingleParents(const Ctx& c, const tinygltf::Model& m) {
    const size_t nn = m.nodes.size();
    std::vector<int> parent(nn, -1);
    for (size_t i = 0; i < nn; ++i)
        for (int ch : m.nodes[i].children) {
            if (parent[size_t(ch)] >= 0 && parent[size_t(ch)] != int(i))
                c.fail("node " + std::to_string(ch) + " has two parents, nodes " + std::to_string(parent[size_t(ch)]) +
                           " and " + std::to_string(i) + " (the hierarchy must be a tree)",
                       "nodes");
            parent[size_t(ch)] = int(i);
        }
}

glm::dmat4 localTransform(const Ctx& c, const tinygltf::Model& m, int ni) {
    const auto& n = m.nodes[size_t(ni)];
    std::string where = "node " + std::to_string(ni);
    auto finite = [&](const std::vector<double>& v, const char* what) {
        for (double x : v)
            if (!std::isfinite(x)) c.fail(std::string(what) + " has a NaN or infinite value", where);
    };
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16)
            c.fail("matrix has " + std::to_string(n.matrix.size()) + " values, expected 16", where);
        finite(n.matrix, "matrix");
        return glm::make_mat4(n.matrix.data());  // column-major, as glTF
    }
    glm::dmat4 t(1.0);
    if (!n.translation.empty()) {
        if (n.translation.size() != 3) c.fail("translation needs 3 values", where);
        finite(n.translation, "translation");
        t = glm::translate(t, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4) c.fail("rotation needs 4 values", where);
        finite(n.rotation, "rotation");
        glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
        double len = glm::length(q);
        if (len < 1e-12) c.fail("rotation is a zero quaternion", where);
        t = t * glm::mat4_cast(q / len);
    }
    if (!n.scale.empty()) {
        if (n.scale.size() != 3) c.fail("scale needs 3 values", where);
        finite(n.scale, "scale");
        t = glm::scale(t, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    }
    return t;
}

std::string instanceName(const tinygltf::Model& m, int ni) {
    const auto& n = m.nodes[size_t(ni)];
    if (!n.name.empty()) return n.name;
    if (n.mesh >= 0 && size_t(n.mesh) < m.meshes.size() && !m.meshes[size_t(n.mesh)].name.empty())
        return m.meshes[size_t(n.mesh)].name;
    return "node " + std::to_string(ni);
}

// EXT_mesh_gpu_instancing's TRANSLATION, ROTATION and SCALE, each decoded
// and checked (empty when not given), and their common count, given to
// `counted` before anything is decoded.
struct InstancingData {
    std::vector<double> t, r, s;
    int64_t count = -1;
};

InstancingData readInstancing(const Ctx& c, const tinygltf::Model& m, const Accessors& acc, int ni,
                              const std::string& where, const std::function<void(uint64_t)>& counted) {
    const auto& ext = m.nodes[size_t(ni)].extensions.at("EXT_mesh_gpu_instancing");
    const auto& attrs = ext.IsObject() ? ext.Get("attributes") : tinygltf::Value();
    if (!attrs.IsObject()) c.fail("no attributes", where);
    InstancingData d;
    auto read = [&](const char* name, int comps, std::vector<double>& out) {
        if (!attrs.Has(name)) return;
        if (!attrs.Get(name).IsNumber()) c.fail(std::string(name) + " is not an accessor index", where);
        int ai = acc.checkIndex(attrs.Get(name).GetNumberAsInt(), name, where);
        const auto& a = m.accessors[size_t(ai)];
        if (typeComponents(a.type) != comps || a.type == TINYGLTF_TYPE_MAT2)
            c.fail(std::string(name) + " " + accWhere(ai) + " is " + typeName(a.type), where);
        if (a.count > kMaxInstances) c.fail(std::string(name) + " has too many instances (" + std::to_string(a.count) + ")", where);
        if (d.count >= 0 && int64_t(a.count) != d.count) c.fail("TRANSLATION, ROTATION and SCALE counts differ", where);
        const bool first = d.count < 0;
        d.count = int64_t(a.count);
        if (first) counted(uint64_t(d.count));
        out = acc.decode<double>(ai, where + " " + name);
        for (double v : out)
            if (!std::isfinite(v)) c.fail(std::string(name) + " has a NaN or infinite value", where);
    };
    read("TRANSLATION", 3, d.t);
    read("ROTATION", 4, d.r);
    read("SCALE", 3, d.s);
    if (d.count < 0) c.fail("none of TRANSLATION, ROTATION, SCALE given", where);
    return d;
}

// The transform of instance k.
glm::dmat4 instanceTransform(const InstancingData& d, size_t k) {
    glm::dmat4 t(1.0);
    if (!d.t.empty()) t = glm::translate(t, glm::dvec3(d.t[3 * k], d.t[3 * k + 1], d.t[3 * k + 2]));
    if (!d.r.empty()) {
        glm::dquat q(d.r[4 * k + 3], d.r[4 * k], d.r[4 * k + 1], d.r[4 * k + 2]);
        double len = glm::length(q);
        if (len > 1e-12) t = t * glm::mat4_cast(q / len);
    }
    if (!d.s.empty()) t = glm::scale(t, glm::dvec3(d.s[3 * k], d.s[3 * k + 1], d.s[3 * k + 2]));
    return t;
}

// `count` instances of `mesh` charged to the budget (`instances` collected
// before them); fails when they do not fit.
void charge(const Ctx& c, TriangleBudget& budget, int mesh, uint64_t count, size_t instances,
            const std::string& where) {
    budget.total += count * budget.meshTriangles(mesh);
    if (budget.total > budget.limit)
        c.fail("more than " + std::to_string(budget.limit) + " triangles (" + std::to_string(instances + count) +
                   " mesh instances), too large to load for a file of this size",
               where);
}

// EXT_mesh_gpu_instancing: one instance per TRANSLATION/ROTATION/SCALE element.
void addInstancing(const Ctx& c, const tinygltf::Model& m, const Accessors& acc, int ni, const Instance& base,
                   std::vector<Instance>& inst, TriangleBudget& budget) {
    std::string where = "node " + std::to_string(ni) + ", EXT_mesh_gpu_instancing";
    const InstancingData d = readInstancing(c, m, acc, ni, where, [&](uint64_t count) {
        if (inst.size() + count > kMaxInstances)
            c.fail("more than " + std::to_string(kMaxInstances) + " mesh instances, too many to load", where);
        charge(c, budget, base.mesh, count, inst.size(), where);
    });
    for (int64_t i = 0; i < d.count; ++i) {
        Instance in = base;
        in.world = base.world * instanceTransform(d, size_t(i));
        in.flip = glm::determinant(glm::dmat3(in.world)) < 0.0;
        in.name = base.name + " #" + std::to_string(i);
        inst.push_back(std::move(in));
    }
}

// The instances of node `ni` (placed by `world`), if it has a mesh.
void addNodeInstances(const Ctx& c, const tinygltf::Model& m, const Accessors& acc, int ni, const glm::dmat4& world,
                      std::vector<Instance>& inst, TriangleBudget& budget) {
    const auto& node = m.nodes[size_t(ni)];
    if (node.mesh < 0) return;
    if (size_t(node.mesh) >= m.meshes.size())
        c.fail("mesh " + std::to_string(node.mesh) + " does not exist", "node " + std::to_string(ni));
    Instance in;
    in.world = world;
    in.flip = glm::determinant(glm::dmat3(world)) < 0.0;
    in.node = ni;
    in.mesh = node.mesh;
    in.name = instanceName(m, ni);
    if (node.extensions.count("EXT_mesh_gpu_instancing")) {
        addInstancing(c, m, acc, ni, in, inst, budget);
    } else {
        charge(c, budget, node.mesh, 1, inst.size(), "node " + std::to_string(ni));
        inst.push_back(std::move(in));
    }
    if (inst.size() > kMaxInstances)
        c.fail("more than " + std::to_string(kMaxInstances) + " mesh instances, too many to load",
               "node " + std::to_string(ni));
}

}  // namespace

void checkNodeGraph(const Ctx& c, const tinygltf::Model& m) {
    checkChildrenExist(c, m);
    checkNoCycles(c, m);
    checkSingleParents(c, m);
}

std::vector<int> sceneRoots(const Ctx& c, const tinygltf::Model& m, std::string& where) {
    const size_t nn = m.nodes.size();
    std::vector<int> roots;
    if (m.defaultScene >= 0) {
        if (size_t(m.defaultScene) >= m.scenes.size())
            c.fail("default scene " + std::to_string(m.defaultScene) + " does not exist", "scene");
        roots = m.scenes[size_t(m.defaultScene)].nodes;
        where = "scene " + std::to_string(m.defaultScene);
    } else if (!m.scenes.empty()) {
        for (const auto& s : m.scenes) roots.insert(roots.end(), s.nodes.begin(), s.nodes.end());
        where = "scenes";
    } else {
        std::vector<int> parent(nn, -1);
        for (size_t i = 0; i < nn; ++i)
            for (int ch : m.nodes[i].children) parent[size_t(ch)] = int(i);
        for (size_t i = 0; i < nn; ++i)
            if (parent[i] < 0) roots.push_back(int(i));
        where = "nodes";
    }
    for (int r : roots)
        if (r < 0 || size_t(r) >= nn) c.fail("root node " + std::to_string(r) + " does not exist", where);
    return roots;
}

std::vector<Instance> collectInstances(const Ctx& c, const tinygltf::Model& m, const Accessors& acc,
                                       const std::vector<int>& roots, const glm::dmat4& frame,
                                       TriangleBudget& budget) {
    std::vector<Instance> inst;
    // Walk the trees (each node once: a node listed as a root and also as a
    // child is drawn once).
    const size_t nn = m.nodes.size();
    std::vector<uint8_t> seen(nn, 0);
    std::vector<std::pair<int, glm::dmat4>> stack;
    std::set<int> rootSet;
    for (int r : roots) {
        if (!rootSet.insert(r).second || seen[size_t(r)]) continue;
        stack.push_back({r, frame});
        while (!stack.empty()) {
            auto [ni, parentM] = stack.back();
            stack.pop_back();
            if (seen[size_t(ni)]) continue;
            seen[size_t(ni)] = 1;
            glm::dmat4 world = parentM * localTransform(c, m, ni);
            addNodeInstances(c, m, acc, ni, world, inst, budget);
            const auto& children = m.nodes[size_t(ni)].children;
            for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, world});
        }
    }
    // No scenes and no nodes: draw every mesh once, untransformed.
    if (m.scenes.empty() && nn == 0)
        for (size_t mi = 0; mi < m.meshes.size(); ++mi) {
            Instance in;
            in.world = frame;
            in.mesh = int(mi);
            in.name = m.meshes[mi].name.empty() ? "mesh " + std::to_string(mi) : m.meshes[mi].name;
            charge(c, budget, in.mesh, 1, inst.size(), "meshes");
            inst.push_back(std::move(in));
        }
    return inst;
}

}  // namespace vedute::models::gltf
