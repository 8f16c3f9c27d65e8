// The executables do not carry OpenImageIO: PNG is written in-process and
// every other format loads libvedute_image_oiio.so only when asked for.
//
// Two kinds of evidence, neither needing ldd or readelf: the DT_NEEDED
// entries of the built executables, read straight from their ELF dynamic
// section (what the dynamic loader itself reads, so nothing links OpenImageIO
// at start-up), and /proc/self/maps of a fresh child process that writes
// and reads PNGs (so nothing dlopens it later either) and then a TIFF (so
// the check sees a module when one is loaded).
#include "test_support.hpp"
#include "app_run.hpp"

#include "image/image_io.hpp"
#include "image/image_reader.hpp"

#include <elf.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace {

// The DT_NEEDED names of a 64-bit ELF file; empty when it is not one.
std::vector<std::string> neededLibraries(const std::string& file) {
    std::ifstream f(file, std::ios::binary);
    const std::string b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    Elf64_Ehdr eh;
    if (b.size() < sizeof eh) return {};
    std::memcpy(&eh, b.data(), sizeof eh);
    if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64) return {};
    auto section = [&](size_t i) {
        Elf64_Shdr sh{};
        const size_t at = size_t(eh.e_shoff) + i * eh.e_shentsize;
        if (at + sizeof sh <= b.size()) std::memcpy(&sh, b.data() + at, sizeof sh);
        return sh;
    };
    std::vector<std::string> out;
    for (size_t i = 0; i < eh.e_shnum; ++i) {
        const Elf64_Shdr dyn = section(i);
        if (dyn.sh_type != SHT_DYNAMIC) continue;
        const Elf64_Shdr strtab = section(dyn.sh_link);
        for (size_t off = 0; off + sizeof(Elf64_Dyn) <= dyn.sh_size; off += sizeof(Elf64_Dyn)) {
            Elf64_Dyn d;
            if (dyn.sh_offset + off + sizeof d > b.size()) break;
            std::memcpy(&d, b.data() + dyn.sh_offset + off, sizeof d);
            if (d.d_tag == DT_NULL) break;
            const size_t name = size_t(strtab.sh_offset + d.d_un.d_val);
            if (d.d_tag == DT_NEEDED && name < b.size()) out.emplace_back(b.c_str() + name);
        }
    }
    return out;
}

bool mentions(const std::vector<std::string>& libs, const std::string& part) {
    for (const std::string& l : libs)
        if (l.find(part) != std::string::npos) return true;
    return false;
}

TEST(ImageDeps, ExecutablesDoNotLinkOpenImageIo) {
    for (const char* exe : {VEDUTE_CAPTURE_EXE, VEDUTE_BENCH_EXE}) {
        SCOPED_TRACE(exe);
        const std::vector<std::string> needed = neededLibraries(exe);
        // The parse works: the libraries the executables do link are there.
        EXPECT_TRUE(mentions(needed, "libvulkan")) << needed.size() << " DT_NEEDED entries";
        EXPECT_TRUE(mentions(needed, "libpng"));
        EXPECT_FALSE(mentions(needed, "OpenImageIO"));
        EXPECT_FALSE(mentions(needed, "vedute_image_oiio"));
        EXPECT_LT(needed.size(), 20u) << "OpenImageIO alone brought about 250";
    }
}

std::string mappedFiles() {
    std::ifstream maps("/proc/self/maps");
    return std::string((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
}

bool oiioMapped() {
    const std::string m = mappedFiles();
    return m.find("OpenImageIO") != std::string::npos || m.find("vedute_image_oiio") != std::string::npos;
}

// Runs in a fresh child process (a death test re-executes this binary), so
// nothing an earlier test did in this process can have loaded the module.
int pngOnlyThenTiff() {
    if (oiioMapped()) return std::cerr << "OpenImageIO mapped before any image I/O\n", 10;
    const fs::path dir = fs::temp_directory_path() / ("vedute_deps_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const vedute::image::ImageRGBA img{4, 3, std::vector<float>(4 * 3 * 4, 0.5f)};
    vedute::image::writeImage((dir / "a.png").string(), img);
    const vedute::image::Image8 back = vedute::image::readImage8((dir / "a.png").string());
    vedute::image::ImageReader reader((dir / "a.png").string());
    if (back.width != 4 || !reader.ok()) return std::cerr << "PNG did not read back\n", 11;
    if (oiioMapped()) return std::cerr << "writing and reading PNG mapped OpenImageIO\n", 12;
    vedute::image::writeImage((dir / "a.tif").string(), img);
    if (!oiioMapped()) return std::cerr << "a TIFF was written, but the maps show no module\n", 13;
    fs::remove_all(dir);
    return 0;
}

TEST(ImageDeps, PngNeverMapsOpenImageIoAndTiffLoadsIt) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(std::exit(pngOnlyThenTiff()), ::testing::ExitedWithCode(0), "");
}

using vedute::test::CliResult;

CliResult capture(const std::string& env, const std::string& args) {
    return vedute::test::runCommand(env + " " + VEDUTE_CAPTURE_EXE + " " + args);
}

TEST(ImageDeps, WithoutTheModuleExrIsOneLineAndPngStillWorks) {
    const fs::path dir = fs::temp_directory_path() / ("vedute_deps_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string noModule = "VEDUTE_IMAGE_OIIO_MODULE=" + (dir / "missing" / "libvedute_image_oiio.so").string();
    const std::string small = "--buildings 4 --width 48 --height 32 --msaa 1 --quiet --out ";
    const fs::path exr = dir / "x.exr";
    CliResult r = capture(noModule, small + exr.string());
    EXPECT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find(exr.string() + ": cannot write EXR: OpenImageIO support is missing ("), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("No such file"), std::string::npos) << "dlerror's reason: " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(exr));

    const fs::path png = dir / "x.png";
    r = capture(noModule, small + png.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(vedute::image::readImage8(png.string()).width, 48u);
    fs::remove_all(dir);
}

}  // namespace
