#include "scene_loader.hpp"

#include "core/error.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>

namespace vedute::view {

std::string requestName(const cli::CityOptions& city) {
    if (!city.model.empty()) return std::filesystem::path(city.model).filename().string();
    return std::to_string(city.buildings) + " buildings (seed " + std::to_string(city.seed) + ")";
}

void checkModelReadable(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path + ": no such file");
    if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a directory, not a model file");
    if (!std::ifstream(path, std::ios::binary)) throw Error(path + ": cannot open file");
}

SceneLoader::~SceneLoader() { cancel(); }

bool SceneLoader::cancel() {
    if (!running_) return false;
    cancel_ = true;
    join();
    const bool abandoned = result_ && !result_->scene && result_->error == "cancelled";
    result_.reset();
    running_.reset();
    return abandoned;
}

void SceneLoader::join() {
    if (thread_.joinable()) thread_.join();
}

void SceneLoader::start(LoadRequest request) {
    if (busy()) throw Error("internal: a scene load started while another runs");
    join();  // the previous one's thread has ended (its result was taken)
    running_ = request.name;
    fraction_ = 0.0f;
    done_ = false;
    cancel_ = false;
    thread_ = std::thread([this, r = std::move(request)] { load(r); });
}

// On the loading thread: everything, the GPU upload included.
void SceneLoader::load(const LoadRequest& request) {
    const auto t0 = std::chrono::steady_clock::now();
    LoadResult out;
    out.name = request.name;
    try {
        auto scene = std::make_unique<cli::LoadedScene>(
            cli::loadScene(request.city, program_.c_str(), quiet_, [this](float f) {
                if (cancel_) throw Cancelled{};
                fraction_ = f;
            }));
        out.boxes = render::objectBoxes(scene->mesh);
        if (cancel_) throw Cancelled{};
        const auto u0 = std::chrono::steady_clock::now();
        out.buffers = upload_(*scene);
        out.uploadSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - u0).count();
        out.scene = std::move(scene);
    } catch (const Cancelled&) {
        out.error = "cancelled";
    } catch (const std::bad_alloc&) {
        out.error = request.name + ": out of memory while loading";
    } catch (const std::exception& e) {
        out.error = e.what();
    } catch (...) {
        out.error = request.name + ": internal error while loading";
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard lock(mutex_);
    result_ = std::move(out);
    done_ = true;
}

std::optional<LoadStatus> SceneLoader::status() const {
    if (!running_) return std::nullopt;
    return LoadStatus{*running_, fraction_.load()};
}

std::optional<LoadResult> SceneLoader::take() {
    if (!running_ || !done_) return std::nullopt;
    join();
    std::lock_guard lock(mutex_);
    std::optional<LoadResult> out = std::move(result_);
    result_.reset();
    running_.reset();
    return out;
}

}  // namespace vedute::view
