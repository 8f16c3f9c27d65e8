// --stream and its budgets (issue 15), shared by vedute-capture,
// vedute-bench and vedute-view: a tileset streamed tile by tile within a
// GPU and a host memory budget instead of loaded whole.
#pragma once

#include "common/cli.hpp"

#include "stream/tile_streamer.hpp"

#include <string>

namespace vedute::cli {

struct StreamOptions {
    bool enabled = false;
    stream::StreamBudgets budgets;
};

void addStreamOptions(Parser& p);
// Throws vedute::Error (one line) for budgets out of range, or --stream
// with a model that is not a tileset (`model` empty: the synthetic city).
StreamOptions readStreamOptions(const Parser& p, const std::string& model);

}  // namespace vedute::cli
