#include "models/tileset_districts.hpp"

#include <glm/common.hpp>

#include <algorithm>

namespace vedute::models::tileset_export {

namespace {

struct Cell {
    Box area;               // union of its prisms' footprints
    double weighted = 0.0;  // sum of height x footprint area
    double weight = 0.0;
};

}  // namespace

std::vector<DistrictBox> districtBoxes(const std::vector<Box>& boxes, const std::vector<uint32_t>& prisms,
                                       glm::vec2 lo, float side, int grid) {
    std::vector<Cell> cells(size_t(grid) * size_t(grid));
    const float cellSide = side / float(grid);
    for (uint32_t p : prisms) {
        const Box& b = boxes[p];
        const glm::vec2 c = glm::vec2(b.centre()) - lo;
        const int cx = std::clamp(int(c.x / cellSide), 0, grid - 1), cy = std::clamp(int(c.y / cellSide), 0, grid - 1);
        Cell& cell = cells[size_t(cy) * size_t(grid) + size_t(cx)];
        cell.area.grow(b);
        // At least a square metre, so a sliver's height still counts.
        const double area = std::max(1.0, double(b.hi.x - b.lo.x) * double(b.hi.y - b.lo.y));
        cell.weighted += double(b.hi.z) * area;
        cell.weight += area;
    }
    std::vector<DistrictBox> out;
    for (int cy = 0; cy < grid; ++cy)
        for (int cx = 0; cx < grid; ++cx) {
            const Cell& cell = cells[size_t(cy) * size_t(grid) + size_t(cx)];
            if (cell.weight <= 0.0) continue;
            DistrictBox d;
            d.lo = glm::vec2(cell.area.lo);
            d.hi = glm::vec2(cell.area.hi);
            d.height = float(cell.weighted / cell.weight);
            if (d.hi.x > d.lo.x && d.hi.y > d.lo.y && d.height > 0.0f) out.push_back(d);
        }
    return out;
}

void meshDistricts(const std::vector<DistrictBox>& districts, city::CityMesh& out) {
    for (const DistrictBox& d : districts) {
        const std::vector<glm::vec2> ring = {d.lo, {d.hi.x, d.lo.y}, d.hi, {d.lo.x, d.hi.y}};  // counter-clockwise
        city::meshPatchPrism(ring, d.height, uint32_t(out.buildings.size()), city::kNoPatch, out);
    }
}

}  // namespace vedute::models::tileset_export
