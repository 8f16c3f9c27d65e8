#include "plot_svg.hpp"

#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace vedute::bench {

namespace {

constexpr double kW = 760, kH = 460;
constexpr double kLeft = 80, kRight = 180, kTop = 50, kBottom = 70;
const char* const kColours[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#9c755f"};

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

std::string sizeName(double n) {
    char b[32];
    if (n >= 1e6) std::snprintf(b, sizeof b, "%gM", n / 1e6);
    else if (n >= 1e3) std::snprintf(b, sizeof b, "%gk", n / 1e3);
    else std::snprintf(b, sizeof b, "%g", n);
    return b;
}

// A round axis maximum and tick step above v.
void niceAxis(double v, double* top, double* step) {
    if (v <= 0) v = 1;
    double e = std::pow(10.0, std::floor(std::log10(v)));
    *top = 10.0 * e;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (m * e >= v) {
            *top = m * e;
            break;
        }
    }
    *step = *top / 5;
}

}  // namespace

std::vector<PlotPoint> plotPoints(const std::vector<RunRecord>& runs) {
    std::vector<std::string> order;  // passes in the order they ran
    for (const auto& run : runs)
        for (const auto& f : run.frames)
            for (const auto& p : f.stats.passes)
                if (std::find(order.begin(), order.end(), p.name) == order.end()) order.push_back(p.name);
    std::vector<PlotPoint> points;
    for (const auto& run : runs) {
        PlotPoint pt;
        pt.size = run.size;
        std::vector<double> wall;
        for (const auto& f : run.frames) wall.push_back(f.stats.wallMs);
        pt.frameMs = summarize(wall).median;
        for (const auto& name : order) {
            std::vector<double> ms;
            for (const auto& f : run.frames)
                for (const auto& p : f.stats.passes)
                    if (p.name == name) ms.push_back(p.ms);
            if (!ms.empty()) pt.passMs.emplace_back(name, summarize(ms).median);
        }
        points.push_back(pt);
    }
    return points;
}

namespace {

const char* colour(size_t i) { return kColours[i % (sizeof kColours / sizeof *kColours)]; }

// Where things go: the passes in stacking order, the axes' ranges and the
// plot area, with the mapping of sizes (log) and times to pixels.
struct Layout {
    std::vector<std::string> passes;
    double x0 = 0, x1 = 1, top = 1, step = 0.2;
    double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
    double bar = 0;

    explicit Layout(const std::vector<PlotPoint>& points) {
        double maxY = 0, lo = 1e300, hi = 0;
        for (const auto& p : points) {
            double sum = 0;
            for (const auto& [name, ms] : p.passMs) {
                sum += ms;
                if (std::find(passes.begin(), passes.end(), name) == passes.end()) passes.push_back(name);
            }
            maxY = std::max({maxY, sum, p.frameMs});
            lo = std::min(lo, double(std::max<uint64_t>(p.size, 1)));
            hi = std::max(hi, double(std::max<uint64_t>(p.size, 1)));
        }
        if (points.empty()) lo = hi = 1000;
        x0 = std::floor(std::log10(lo)) - 0.3;
        x1 = std::ceil(std::log10(hi)) + 0.3;
        if (x1 - x0 < 1) x1 = x0 + 1;
        niceAxis(maxY * 1.05, &top, &step);
        bar = std::min(36.0, pw / (x1 - x0) * 0.35);
    }
    double X(double n) const { return kLeft + (std::log10(std::max(n, 1.0)) - x0) / (x1 - x0) * pw; }
    double Y(double ms) const { return kTop + ph - ms / top * ph; }
};

void writeAxes(std::ostringstream& s, const Layout& l, const std::string& sizeLabel) {
    const double pw = l.pw, ph = l.ph;
    s << "<g class=\"axes\" stroke=\"#888\">\n";
    for (double v = 0; v <= l.top + 1e-9; v += l.step) {
        s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << num(l.Y(v)) << "\" y2=\"" << num(l.Y(v))
          << "\" stroke=\"#ddd\"/>\n";
        s << "<text x=\"" << kLeft - 6 << "\" y=\"" << num(l.Y(v) + 4) << "\" text-anchor=\"end\" stroke=\"none\">"
          << (l.step < 1 ? num(v) : std::to_string(int(std::lround(v)))) << "</text>\n";
    }
    for (double e = std::ceil(l.x0); e <= l.x1; e += 1) {
        double n = std::pow(10.0, e);
        s << "<line x1=\"" << num(l.X(n)) << "\" x2=\"" << num(l.X(n)) << "\" y1=\"" << kTop + ph << "\" y2=\"" << kTop + ph + 5
          << "\"/>\n<text x=\"" << num(l.X(n)) << "\" y=\"" << kTop + ph + 18 << "\" text-anchor=\"middle\" stroke=\"none\">"
          << sizeName(n) << "</text>\n";
    }
    s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft << "\" y1=\"" << kTop << "\" y2=\"" << kTop + ph << "\"/>\n";
    s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << kTop + ph << "\" y2=\"" << kTop + ph << "\"/>\n";
    s << "</g>\n";
    s << "<text x=\"" << kLeft + pw / 2 << "\" y=\"" << kH - 22 << "\" text-anchor=\"middle\">city size (" << esc(sizeLabel)
      << ", log scale)</text>\n";
    s << "<text transform=\"translate(22," << kTop + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">median frame time (ms)</text>\n";
}

// Stacked bars, one group per pass.
void writeBars(std::ostringstream& s, const Layout& l, const std::vector<PlotPoint>& points) {
    for (size_t i = 0; i < l.passes.size(); ++i) {
        s << "<g class=\"pass\" data-pass=\"" << esc(l.passes[i]) << "\" fill=\"" << colour(i) << "\">\n";
        for (const auto& p : points) {
            double below = 0, ms = 0;
            for (const auto& [name, v] : p.passMs) {
                if (name == l.passes[i]) {
                    ms = v;
                    break;
                }
                below += v;
            }
            if (ms <= 0) continue;
            s << "<rect x=\"" << num(l.X(double(p.size)) - l.bar / 2) << "\" y=\"" << num(l.Y(below + ms)) << "\" width=\""
              << num(l.bar) << "\" height=\"" << num(l.Y(below) - l.Y(below + ms)) << "\"><title>" << esc(l.passes[i]) << " "
              << sizeName(double(p.size)) << ": " << num(ms) << " ms</title></rect>\n";
        }
        s << "</g>\n";
    }
}

// The wall-clock frame time.
void writeFrameLine(std::ostringstream& s, const Layout& l, const std::vector<PlotPoint>& points) {
    s << "<g class=\"frame\" stroke=\"#222\" fill=\"none\">\n<polyline points=\"";
    for (const auto& p : points) s << num(l.X(double(p.size))) << "," << num(l.Y(p.frameMs)) << " ";
    s << "\"/>\n";
    for (const auto& p : points)
        s << "<circle cx=\"" << num(l.X(double(p.size))) << "\" cy=\"" << num(l.Y(p.frameMs)) << "\" r=\"3\" fill=\"#222\"><title>frame "
          << sizeName(double(p.size)) << ": " << num(p.frameMs) << " ms</title></circle>\n";
    s << "</g>\n";
}

void writeLegend(std::ostringstream& s, const Layout& l) {
    double ly = kTop + 10;
    const double lx = kLeft + l.pw + 20;
    s << "<g class=\"legend\">\n";
    s << "<line x1=\"" << lx << "\" x2=\"" << lx + 14 << "\" y1=\"" << ly << "\" y2=\"" << ly << "\" stroke=\"#222\"/>"
      << "<text x=\"" << lx + 20 << "\" y=\"" << ly + 4 << "\">frame (wall clock)</text>\n";
    for (size_t i = l.passes.size(); i-- > 0;) {  // top of the stack first
        ly += 20;
        s << "<rect x=\"" << lx << "\" y=\"" << ly - 6 << "\" width=\"14\" height=\"12\" fill=\"" << colour(i)
          << "\"/><text x=\"" << lx + 20 << "\" y=\"" << ly + 4 << "\">" << esc(l.passes[i]) << " (GPU)</text>\n";
    }
    s << "</g>\n";
}

}  // namespace

std::string plotSvg(const std::vector<PlotPoint>& points, const std::string& title, const std::string& sizeLabel) {
    const Layout layout(points);
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kW << "\" height=\"" << kH << "\" viewBox=\"0 0 " << kW
      << " " << kH << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << kW / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">" << esc(title) << "</text>\n";
    writeAxes(s, layout, sizeLabel);
    writeBars(s, layout, points);
    writeFrameLine(s, layout, points);
    writeLegend(s, layout);
    s << "</svg>\n";
    return s.str();
}

}  // namespace vedute::bench
