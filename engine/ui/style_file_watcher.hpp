// Reloads a style file when it changes on disk (its modification time or
// size), for the viewer: edit the JSON in any editor and the view follows.
// A file that does not parse keeps the style as it was and leaves the
// parser's one-line error for the panel to show.
#pragma once

#include "render/style.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace vedute::ui {

class StyleFileWatcher {
public:
    // Takes the file as it is now as already loaded (the caller loaded it).
    explicit StyleFileWatcher(std::string path);

    enum class Event { Unchanged, Reloaded, Failed };
    // Looks at the file once (a stat): when it changed, parses it into
    // `style` (Reloaded) or keeps `style` and sets error() (Failed).
    Event poll(render::Style& style);

    const std::string& path() const { return path_; }
    const std::string& error() const { return error_; }  // "" after a good load
    // The file as it is now counts as loaded (after saving it ourselves).
    void markCurrent();

private:
    struct Stamp {
        std::filesystem::file_time_type time{};
        uintmax_t size = 0;
        bool exists = false;
        bool operator==(const Stamp&) const = default;
    };
    Stamp stampNow() const;

    std::string path_;
    Stamp stamp_;
    std::string error_;
};

}  // namespace vedute::ui
