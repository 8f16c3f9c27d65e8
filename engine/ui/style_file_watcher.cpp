#include "ui/style_file_watcher.hpp"

#include "core/file_read.hpp"
#include "render/style_file.hpp"

#include <exception>

namespace vedute::ui {

StyleFileWatcher::StyleFileWatcher(std::string path) : path_(std::move(path)) { markCurrent(); }

StyleFileWatcher::Stamp StyleFileWatcher::stampNow() const {
    std::error_code ec;
    Stamp s;
    s.time = std::filesystem::last_write_time(path_, ec);
    if (ec) return {};
    s.size = std::filesystem::file_size(path_, ec);
    if (ec) return {};
    s.exists = true;
    return s;
}

void StyleFileWatcher::markCurrent() {
    stamp_ = stampNow();
    error_.clear();
}

StyleFileWatcher::Event StyleFileWatcher::poll(render::Style& style) {
    const Stamp now = stampNow();
    // A file that went away (an editor replacing it) is waited for, not an error.
    if (!now.exists || now == stamp_) return Event::Unchanged;
    stamp_ = now;
    try {
        style = render::parseStyle(readSmallFile(path_, "style"), path_);
        error_.clear();
        return Event::Reloaded;
    } catch (const std::exception& e) {  // vedute::Error: one line naming the file and the key
        error_ = e.what();
        return Event::Failed;
    }
}

}  // namespace vedute::ui
