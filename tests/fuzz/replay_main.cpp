// Replays a fuzz target's inputs without libFuzzer: the same
// LLVMFuzzerTestOneInput, built by the main build (GCC) and, in the
// sanitizer build, under ASan and UBSan, fed every file named on the command
// line (folders: every file inside, recursively). ctest runs it over the
// hand-written seeds and the kept findings (tests/fuzz/crashes/), so every
// CI run replays them; coverage-guided fuzzing is scripts/fuzz.sh (clang).
// A finding aborts inside the target; an input that cannot be read, or no
// input at all, fails here.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

bool replay(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in.is_open()) {
        std::fprintf(stderr, "fuzz replay: %s: cannot open\n", file.c_str());
        return false;
    }
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        std::fprintf(stderr, "fuzz replay: %s: cannot read\n", file.c_str());
        return false;
    }
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        std::error_code ec;
        if (fs::is_directory(argv[i], ec)) {
            for (const auto& e : fs::recursive_directory_iterator(argv[i], ec))
                if (e.is_regular_file()) files.push_back(e.path());
        } else {
            files.emplace_back(argv[i]);
        }
        if (ec) {
            std::fprintf(stderr, "fuzz replay: %s: %s\n", argv[i], ec.message().c_str());
            return 1;
        }
    }
    if (files.empty()) {
        std::fprintf(stderr, "fuzz replay: no inputs given\n");
        return 1;
    }
    for (const fs::path& f : files)
        if (!replay(f)) return 1;
    std::printf("fuzz replay: %zu inputs, no finding\n", files.size());
    return 0;
}
