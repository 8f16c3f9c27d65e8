// An SVG chart of median frame time against city size (log x axis), the
// GPU passes' median times stacked as bars and the median wall-clock frame
// time as a line, with axes, labels and a legend. One <g class="pass"> per
// pass.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::bench {

struct RunRecord;

struct PlotPoint {
    uint64_t size = 0;
    double frameMs = 0;                                    // median wall time
    std::vector<std::pair<std::string, double>> passMs;    // median per pass, in drawing order
};

// Per run: the median wall time and the passes' medians, stacked in the
// order the passes ran.
std::vector<PlotPoint> plotPoints(const std::vector<RunRecord>& runs);

// `sizeLabel`: what the sizes count ("buildings", "objects").
std::string plotSvg(const std::vector<PlotPoint>& points, const std::string& title, const std::string& sizeLabel);

}  // namespace vedute::bench
