// Inputs the fuzzers found that made a loader expand a small file into
// gigabytes: each now fails with one line or loads small. The failures are
// found before the output is built: their messages name the count the
// loader predicted (all the instances), not where building stopped.
#include "test_support.hpp"

#include "core/error.hpp"
#include "models/model.hpp"

#include <filesystem>

using namespace vedute;
namespace fs = std::filesystem;

namespace {

fs::path copyAs(const std::string& name, const std::string& ext) {
    fs::path src = fs::path(test::sourceDir()) / "tests/fuzz/crashes" / (name + ".bin");
    fs::path dst = fs::temp_directory_path() / ("vedute_fuzz_" + name + ext);
    fs::copy_file(src, dst, fs::copy_options::overwrite_existing);
    return dst;
}

TEST(FuzzRegressions, AmplifyingInputsAreBounded) {
    struct Case { const char* name; const char* ext; bool mayLoad; const char* predicted; };
    for (const Case& k : {Case{"gltf-instancing-oom", ".gltf", false, "(1048576 mesh instances)"},
                          // 500 instances of a 3042-triangle template, counted before any is placed
                          Case{"cityjson-instance-oom", ".json", false, "would make 1521000 triangles"},
                          Case{"osm-member-oom", ".osm", true, ""}}) {
        SCOPED_TRACE(k.name);
        fs::path f = copyAs(k.name, k.ext);
        try {
            models::LoadedModel m = models::loadModel(f.string());
            EXPECT_TRUE(k.mayLoad) << "expected an error";
            EXPECT_LT(m.mesh.indices.size() / 3, 100000u);  // small, not millions of triangles
        } catch (const Error& e) {
            EXPECT_FALSE(k.mayLoad) << e.what();
            EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("too"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(k.predicted), std::string::npos) << e.what();
        }
    }
}

}  // namespace
