// 3D Tiles 1.0 i3dm: one object per instance, placed by POSITION,
// NORMAL_UP/NORMAL_RIGHT and SCALE after the Y-up conversion, named from the
// batch table row of its BATCH_ID; one-line errors for broken files.
#include "gltf_test_util.hpp"

#include "models/i3dm.hpp"

#include <map>

using namespace gltf_test;
using vedute::Error;
using vedute::models::loadModel;

namespace {

void putU32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }
template <class T>
void put(std::string& s, std::initializer_list<T> values) {
    for (T v : values) s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// A unit box (glTF coordinates [0,1]^3) as a GLB with one JSON chunk.
std::string boxGlb() {
    std::string text = meshDoc(boxPositions({0, 0, 0}, {1, 1, 1}), kBoxIndices).dump();
    while (text.size() % 4) text += ' ';
    std::string glb = "glTF";
    putU32(glb, 2);
    putU32(glb, uint32_t(20 + text.size()));
    putU32(glb, uint32_t(text.size()));
    return glb + "JSON" + text;
}

std::string padded(std::string s, size_t before) {
    while ((before + s.size()) % 8) s += ' ';
    return s;
}

std::string i3dm(const json& ft, const std::string& ftBin, const json& bt, const std::string& glb, uint32_t format = 1) {
    std::string ftj = padded(ft.dump(), 32);
    std::string btj = bt.is_null() ? std::string() : padded(bt.dump(), 32 + ftj.size() + ftBin.size());
    std::string out = "i3dm";
    putU32(out, 1);
    putU32(out, uint32_t(32 + ftj.size() + ftBin.size() + btj.size() + glb.size()));
    for (size_t n : {ftj.size(), ftBin.size(), btj.size(), size_t(0)}) putU32(out, uint32_t(n));
    putU32(out, format);
    return out + ftj + ftBin + btj + glb;
}

// Three instances: at the origin, 10 m east, and 20 m north turned a quarter about z.
struct Sample {
    json ft;
    std::string bin;
};
Sample threeInstances() {
    Sample s;
    put<float>(s.bin, {0, 0, 0, 10, 0, 0, 0, 20, 0});                 // POSITION at 0
    put<float>(s.bin, {0, 0, 1, 0, 0, 1, -1, 0, 0});                  // NORMAL_UP at 36
    put<float>(s.bin, {1, 0, 0, 1, 0, 0, 0, 1, 0});                   // NORMAL_RIGHT at 72
    put<uint8_t>(s.bin, {0, 1, 0, 0});                                // BATCH_ID at 108
    s.ft = {{"INSTANCES_LENGTH", 3},
            {"POSITION", {{"byteOffset", 0}}},
            {"NORMAL_UP", {{"byteOffset", 36}}},
            {"NORMAL_RIGHT", {{"byteOffset", 72}}},
            {"BATCH_ID", {{"byteOffset", 108}, {"componentType", "UNSIGNED_BYTE"}}}};
    return s;
}

// World bounding box centre of each object, by its "instance" attribute.
std::map<std::string, glm::dvec3> centres(const LoadedModel& m) {
    std::map<std::string, glm::dvec3> out;
    for (size_t o = 0; o < m.mesh.buildings.size(); ++o) {
        const auto& r = m.mesh.buildings[o];
        glm::dvec3 lo(1e30), hi(-1e30);
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
            glm::dvec3 p = m.origin + glm::dvec3(m.mesh.vertices[m.mesh.indices[k]].pos);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        out[std::string(m.attributes.find(o, "instance"))] = (lo + hi) * 0.5;
    }
    return out;
}

void expectNear(glm::dvec3 a, glm::dvec3 b) {
    EXPECT_LT(glm::length(a - b), 1e-5) << a.x << " " << a.y << " " << a.z << " vs " << b.x << " " << b.y << " " << b.z;
}

TEST(I3dm, OneObjectPerInstancePlacedAfterTheYUpConversion) {
    TempDir dir;
    Sample s = threeInstances();
    LoadedModel m = loadModel(dir.file("t.i3dm", i3dm(s.ft, s.bin, {{"name", {"oak", "elm"}}}, boxGlb())).string());
    EXPECT_EQ(m.format, "i3dm");
    ASSERT_EQ(m.objectNames.size(), 3u);
    std::multiset<std::string> names(m.objectNames.begin(), m.objectNames.end());
    EXPECT_EQ(names, (std::multiset<std::string>{"oak", "oak", "elm"}));
    auto c = centres(m);
    ASSERT_EQ(c.size(), 3u);
    // The box after the Y-up conversion: x [0,1], y [-1,0], z [0,1], centre
    // (0.5, -0.5, 0.5). Instance rotation columns (right, up, right x up):
    // 0 and 1 (right +x, up +z, forward -y) map (x, y, z) to (x, -z, y),
    // instance 2 (right +y, up -x, forward +z) to (-y, x, z).
    expectNear(c["0"], glm::dvec3(0.5, -0.5, -0.5));
    expectNear(c["1"], glm::dvec3(10.5, -0.5, -0.5));
    expectNear(c["2"], glm::dvec3(0.5, 20.5, 0.5));
    for (size_t o = 0; o < 3; ++o) {
        const std::string inst(m.attributes.find(o, "instance"));
        EXPECT_EQ(m.attributes.find(o, "batch id"), inst == "1" ? "1" : "0");
        EXPECT_EQ(m.objectNames[o], inst == "1" ? "elm" : "oak");
    }
}

TEST(I3dm, RtcCenterAndScale) {
    TempDir dir;
    Sample s = threeInstances();
    const std::string base = i3dm(s.ft, s.bin, nullptr, boxGlb());
    s.ft["RTC_CENTER"] = {100.5, -200.25, 30.125};
    put<float>(s.bin, {2, 2, 2});  // SCALE at 112
    s.ft["SCALE"] = {{"byteOffset", 112}};
    LoadedModel a = loadModel(dir.file("a.i3dm", base).string());
    LoadedModel b = loadModel(dir.file("b.i3dm", i3dm(s.ft, s.bin, nullptr, boxGlb())).string());
    auto ca = centres(a), cb = centres(b);
    ASSERT_EQ(cb.size(), 3u);
    EXPECT_EQ(b.objectNames[0].rfind("instance ", 0), 0u) << b.objectNames[0];
    // Scaled twice about the instance position, then moved by RTC_CENTER.
    const glm::dvec3 rtc(100.5, -200.25, 30.125);
    const glm::dvec3 pos[3] = {{0, 0, 0}, {10, 0, 0}, {0, 20, 0}};
    for (int i = 0; i < 3; ++i) {
        const std::string k = std::to_string(i);
        expectNear(cb[k], rtc + pos[i] + 2.0 * (ca[k] - pos[i]));
    }
}

void expectError(const TempDir& dir, const std::string& bytes, const std::string& what, const std::string& label) {
    gltf_test::expectLoadError(dir, "bad.i3dm", bytes, what, label);
}

TEST(I3dm, BrokenFilesFailInOneLine) {
    TempDir dir;
    Sample s = threeInstances();
    const std::string good = i3dm(s.ft, s.bin, nullptr, boxGlb());
    ASSERT_NO_THROW(loadModel(dir.file("good.i3dm", good).string()));
    for (size_t n = 1; n < 32; ++n) expectError(dir, good.substr(0, n), "truncated i3dm", "cut at " + std::to_string(n));
    for (size_t n = 32; n < good.size(); n += 8) {
        std::string cut = good.substr(0, n);
        uint32_t len = uint32_t(n);
        std::memcpy(cut.data() + 8, &len, 4);
        expectError(dir, cut, "", "cut at " + std::to_string(n));
    }
    std::string badFormat = good;
    badFormat[28] = 2;
    expectError(dir, badFormat, "gltfFormat 2", "gltfFormat");
    json noPos = s.ft;
    noPos.erase("POSITION");
    expectError(dir, i3dm(noPos, s.bin, nullptr, boxGlb()), "no POSITION", "POSITION missing");
    json far = s.ft;
    far["POSITION"]["byteOffset"] = 100;
    expectError(dir, i3dm(far, s.bin, nullptr, boxGlb()), "run past the end of the binary body", "POSITION past the end");
    json none = s.ft;
    none["INSTANCES_LENGTH"] = 0;
    expectError(dir, i3dm(none, s.bin, nullptr, boxGlb()), "no instances", "no instances");
    expectError(dir, i3dm(s.ft, s.bin, nullptr, "missing.glb", 0), "missing.glb", "glTF URI missing");
}

TEST(I3dm, GltfByUri) {
    TempDir dir;
    Sample s = threeInstances();
    dir.file("box.glb", boxGlb());
    LoadedModel m = loadModel(dir.file("u.i3dm", i3dm(s.ft, s.bin, nullptr, "box.glb  ", 0)).string());
    EXPECT_EQ(m.objectNames.size(), 3u);
}

}  // namespace

namespace {

// The fuzz seeds are valid files (so fuzzing starts from inputs that load).
TEST(I3dm, FuzzSeedsOfBothContainersLoad) {
    int files = 0;
    for (const char* kind : {"b3dm", "i3dm"})
        for (const auto& e : fs::directory_iterator(fs::path(vedute::test::sourceDir()) / "tests/fuzz/seeds" / kind)) {
            SCOPED_TRACE(e.path().string());
            LoadedModel m = loadModel(e.path().string());
            EXPECT_GE(m.objectNames.size(), 2u);
            ++files;
        }
    EXPECT_EQ(files, 5);
}

}  // namespace
