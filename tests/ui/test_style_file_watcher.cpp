// ui::StyleFileWatcher: a changed file is reloaded; a broken one keeps the
// style as it was and leaves the parser's one-line error.
#include "test_support.hpp"
#include "style_compare.hpp"

#include "render/style_file.hpp"
#include "render/style_write.hpp"
#include "ui/style_file_watcher.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>

using namespace vedute;
namespace fs = std::filesystem;

namespace {

// Writes text and moves the file's time on, so the change shows whatever
// the file system's timestamp resolution.
void writeAt(const fs::path& p, const std::string& text, int secondsLater) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
    fs::last_write_time(p, fs::file_time_type::clock::now() + std::chrono::seconds(secondsLater));
}

TEST(StyleFileWatcher, ReloadsAChangedFileAndKeepsTheStyleOnABrokenOne) {
    const fs::path path = fs::temp_directory_path() / "vedute-test-watched-style.json";
    const render::Style ink = render::loadStyle("ink"), plan = render::loadStyle("plan");
    writeAt(path, render::writeStyle(ink), 0);
    render::Style style = render::loadStyle(path.string());
    ui::StyleFileWatcher watcher(path.string());
    EXPECT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Unchanged);

    writeAt(path, render::writeStyle(plan), 2);
    ASSERT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Reloaded);
    test::expectSameStyle(style, plan, "reloaded");
    EXPECT_EQ(watcher.error(), "");
    EXPECT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Unchanged) << "reloads once per change";

    writeAt(path, R"({"name": "broken", "tone": {"levels": 4}})", 4);
    ASSERT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Failed);
    test::expectSameStyle(style, plan, "kept after a broken file");
    EXPECT_EQ(watcher.error(), path.string() + ": /tone/levels: must be 2 or 3 (got 4)");

    writeAt(path, "{ not json", 6);
    ASSERT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Failed);
    EXPECT_NE(watcher.error().find("malformed JSON"), std::string::npos) << watcher.error();
    EXPECT_EQ(watcher.error().find('\n'), std::string::npos) << "one line";
    test::expectSameStyle(style, plan, "kept after malformed JSON");

    writeAt(path, render::writeStyle(ink), 8);
    ASSERT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Reloaded);
    test::expectSameStyle(style, ink, "reloaded after the fix");
    EXPECT_EQ(watcher.error(), "");

    fs::remove(path);  // an editor replacing the file: waited for, not an error
    EXPECT_EQ(watcher.poll(style), ui::StyleFileWatcher::Event::Unchanged);
    test::expectSameStyle(style, ink, "kept while the file is away");
}

}  // namespace
