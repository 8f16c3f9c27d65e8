// Ear clipping after the earcut algorithm (Mapbox, ISC licence; reimplemented
// here in double precision): the outer ring is a doubly linked list made
// counter-clockwise, holes are made clockwise and bridged to it left to right,
// then ears are cut (z-order hashed for larger rings). When no ear is left the
// ring is filtered of collinear points, small self-intersections are cured and,
// last, the remainder is split along a valid diagonal.
#include "city/earcut.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_map>

namespace vedute::city {
namespace {

struct Node {
    uint32_t i;  // index into the caller's points
    double x, y;
    Node* prev = nullptr;
    Node* next = nullptr;
    int32_t z = -1;  // z-order code (-1: not computed)
    Node* prevZ = nullptr;
    Node* nextZ = nullptr;
    bool steiner = false;
};

// Guards for pathological rings (split after split): recursion depth, and the
// node visits spent searching diagonals before the rest is left untriangulated.
constexpr int kMaxSplitDepth = 256;
constexpr size_t kWorkBudget = 200'000'000;

class Earcut {
public:
    Earcut(const std::vector<glm::dvec2>& pts, std::vector<uint32_t>& out) : pts_(pts), out_(out) {}

    void run(const std::vector<std::vector<uint32_t>>& rings) {
        if (rings.empty()) return;
        Node* outer = linkedList(rings[0], true);
        if (!outer || outer->next == outer->prev) return;
        size_t total = rings[0].size();
        if (rings.size() > 1) {
            std::vector<Node*> queue;
            for (size_t h = 1; h < rings.size(); ++h) {
                Node* list = linkedList(rings[h], false);
                if (!list) continue;
                total += rings[h].size();
                if (list == list->next) list->steiner = true;
                queue.push_back(leftmost(list));
            }
            std::sort(queue.begin(), queue.end(), [](const Node* a, const Node* b) {
                return a->x != b->x ? a->x < b->x : a->y < b->y;
            });
            for (Node* h : queue) outer = eliminateHole(h, outer);
        }
        if (total > 80) {
            double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
            for (uint32_t k : rings[0]) {
                x0 = std::min(x0, pts_[k].x);
                y0 = std::min(y0, pts_[k].y);
                x1 = std::max(x1, pts_[k].x);
                y1 = std::max(y1, pts_[k].y);
            }
            minX_ = x0;
            minY_ = y0;
            const double size = std::max(x1 - x0, y1 - y0);
            invSize_ = size > 0.0 ? 32767.0 / size : 0.0;
        }
        earcutLinked(outer, 0, 0);
    }

private:
    const std::vector<glm::dvec2>& pts_;
    std::vector<uint32_t>& out_;
    std::deque<Node> pool_;
    double minX_ = 0.0, minY_ = 0.0, invSize_ = 0.0;
    size_t work_ = 0;  // node visits of diagonal searches (the only super-quadratic step)

    // Positive for a left (counter-clockwise) turn p -> q -> r.
    static double cross(const Node* p, const Node* q, const Node* r) {
        return (q->x - p->x) * (r->y - q->y) - (q->y - p->y) * (r->x - q->x);
    }
    static bool equals(const Node* a, const Node* b) { return a->x == b->x && a->y == b->y; }
    static int sign(double v) { return (v > 0.0) - (v < 0.0); }

    Node* insertNode(uint32_t i, Node* last) {
        pool_.push_back(Node{i, pts_[i].x, pts_[i].y});
        Node* p = &pool_.back();
        if (!last) {
            p->prev = p;
            p->next = p;
        } else {
            p->next = last->next;
            p->prev = last;
            last->next->prev = p;
            last->next = p;
        }
        return p;
    }
    static void removeNode(Node* p) {
        p->next->prev = p->prev;
        p->prev->next = p->next;
        if (p->prevZ) p->prevZ->nextZ = p->nextZ;
        if (p->nextZ) p->nextZ->prevZ = p->prevZ;
    }

    Node* linkedList(const std::vector<uint32_t>& ring, bool ccw) {
        if (ring.empty()) return nullptr;
        double area = 0.0;
        for (size_t a = 0, b = ring.size() - 1; a < ring.size(); b = a++)
            area += (pts_[ring[b]].x - pts_[ring[a]].x) * (pts_[ring[a]].y + pts_[ring[b]].y);
        // area > 0 here for a counter-clockwise ring (y up).
        Node* last = nullptr;
        if (ccw == (area > 0.0))
            for (uint32_t k : ring) last = insertNode(k, last);
        else
            for (size_t k = ring.size(); k-- > 0;) last = insertNode(ring[k], last);
        if (last && equals(last, last->next)) {
            removeNode(last);
            last = last->next;
        }
        return last;
    }

    static Node* leftmost(Node* start) {
        Node* p = start;
        Node* best = start;
        do {
            if (p->x < best->x || (p->x == best->x && p->y < best->y)) best = p;
            p = p->next;
        } while (p != start);
        return best;
    }

    Node* filterPoints(Node* start, Node* end = nullptr) {
        if (!start) return start;
        if (!end) end = start;
        Node* p = start;
        bool again;
        do {
            again = false;
            if (!p->steiner && (equals(p, p->next) || cross(p->prev, p, p->next) == 0.0)) {
                removeNode(p);
                p = end = p->prev;
                if (p == p->next) break;
                again = true;
            } else {
                p = p->next;
            }
        } while (again || p != end);
        return end;
    }

    void emit(const Node* a, const Node* b, const Node* c) {
        out_.push_back(a->i);
        out_.push_back(b->i);
        out_.push_back(c->i);
    }

    void earcutLinked(Node* ear, int pass, int depth) {
        if (!ear) return;
        if (pass == 0 && invSize_ > 0.0) indexCurve(ear);
        Node* stop = ear;
        while (ear->prev != ear->next) {
            Node* prev = ear->prev;
            Node* next = ear->next;
            if (invSize_ > 0.0 ? isEarHashed(ear) : isEar(ear)) {
                emit(prev, ear, next);
                removeNode(ear);
                ear = next->next;  // skipping the next vertex leaves fewer slivers
                stop = next->next;
                continue;
            }
            ear = next;
            if (ear == stop) {
                if (pass == 0) {
                    earcutLinked(filterPoints(ear), 1, depth);
                } else if (pass == 1) {
                    ear = cureLocalIntersections(filterPoints(ear));
                    earcutLinked(ear, 2, depth);
                } else if (pass == 2 && depth < kMaxSplitDepth) {
                    splitEarcut(ear, depth + 1);
                }
                break;
            }
        }
    }

    static bool pointInTriangle(double ax, double ay, double bx, double by, double cx, double cy, double px,
                                double py) {
        return (cx - px) * (ay - py) >= (ax - px) * (cy - py) && (ax - px) * (by - py) >= (bx - px) * (ay - py) &&
               (bx - px) * (cy - py) >= (cx - px) * (by - py);
    }
    static bool pointInTriangleExceptFirst(double ax, double ay, double bx, double by, double cx, double cy,
                                           double px, double py) {
        return !(ax == px && ay == py) && pointInTriangle(ax, ay, bx, by, cx, cy, px, py);
    }

    bool isEar(Node* ear) const {
        const Node* a = ear->prev;
        const Node* b = ear;
        const Node* c = ear->next;
        if (cross(a, b, c) <= 0.0) return false;  // reflex or flat
        const double x0 = std::min({a->x, b->x, c->x}), y0 = std::min({a->y, b->y, c->y});
        const double x1 = std::max({a->x, b->x, c->x}), y1 = std::max({a->y, b->y, c->y});
        for (const Node* p = c->next; p != a; p = p->next) {
            if (p->x >= x0 && p->x <= x1 && p->y >= y0 && p->y <= y1 &&
                pointInTriangleExceptFirst(a->x, a->y, b->x, b->y, c->x, c->y, p->x, p->y) &&
                cross(p->prev, p, p->next) <= 0.0)
                return false;
        }
        return true;
    }

    int32_t zOrder(double px, double py) const {
        auto cell = [&](double v, double lo) {
            const double c = (v - lo) * invSize_;
            return static_cast<uint32_t>(std::clamp(c, 0.0, 32767.0));
        };
        uint32_t x = cell(px, minX_), y = cell(py, minY_);
        x = (x | (x << 8)) & 0x00FF00FFu;
        x = (x | (x << 4)) & 0x0F0F0F0Fu;
        x = (x | (x << 2)) & 0x33333333u;
        x = (x | (x << 1)) & 0x55555555u;
        y = (y | (y << 8)) & 0x00FF00FFu;
        y = (y | (y << 4)) & 0x0F0F0F0Fu;
        y = (y | (y << 2)) & 0x33333333u;
        y = (y | (y << 1)) & 0x55555555u;
        return static_cast<int32_t>(x | (y << 1));
    }

    bool isEarHashed(Node* ear) const {
        const Node* a = ear->prev;
        const Node* b = ear;
        const Node* c = ear->next;
        if (cross(a, b, c) <= 0.0) return false;
        const double x0 = std::min({a->x, b->x, c->x}), y0 = std::min({a->y, b->y, c->y});
        const double x1 = std::max({a->x, b->x, c->x}), y1 = std::max({a->y, b->y, c->y});
        const int32_t minZ = zOrder(x0, y0), maxZ = zOrder(x1, y1);
        auto blocks = [&](const Node* p) {
            return p->x >= x0 && p->x <= x1 && p->y >= y0 && p->y <= y1 && p != a && p != c &&
                   pointInTriangleExceptFirst(a->x, a->y, b->x, b->y, c->x, c->y, p->x, p->y) &&
                   cross(p->prev, p, p->next) <= 0.0;
        };
        const Node* p = ear->prevZ;
        const Node* n = ear->nextZ;
        while (p && p->z >= minZ && n && n->z <= maxZ) {
            if (blocks(p)) return false;
            p = p->prevZ;
            if (blocks(n)) return false;
            n = n->nextZ;
        }
        while (p && p->z >= minZ) {
            if (blocks(p)) return false;
            p = p->prevZ;
        }
        while (n && n->z <= maxZ) {
            if (blocks(n)) return false;
            n = n->nextZ;
        }
        return true;
    }

    static bool onSegment(const Node* p, const Node* q, const Node* r) {
        return q->x <= std::max(p->x, r->x) && q->x >= std::min(p->x, r->x) && q->y <= std::max(p->y, r->y) &&
               q->y >= std::min(p->y, r->y);
    }
    static bool intersects(const Node* p1, const Node* q1, const Node* p2, const Node* q2) {
        const int o1 = sign(cross(p1, q1, p2)), o2 = sign(cross(p1, q1, q2));
        const int o3 = sign(cross(p2, q2, p1)), o4 = sign(cross(p2, q2, q1));
        if (o1 != o2 && o3 != o4) return true;
        if (o1 == 0 && onSegment(p1, p2, q1)) return true;
        if (o2 == 0 && onSegment(p1, q2, q1)) return true;
        if (o3 == 0 && onSegment(p2, p1, q2)) return true;
        if (o4 == 0 && onSegment(p2, q1, q2)) return true;
        return false;
    }
    static bool intersectsPolygon(const Node* a, const Node* b) {
        const Node* p = a;
        do {
            if (p->i != a->i && p->next->i != a->i && p->i != b->i && p->next->i != b->i &&
                intersects(p, p->next, a, b))
                return true;
            p = p->next;
        } while (p != a);
        return false;
    }
    static bool locallyInside(const Node* a, const Node* b) {
        return cross(a->prev, a, a->next) > 0.0 ? cross(a, b, a->next) <= 0.0 && cross(a, a->prev, b) <= 0.0
                                                : cross(a, b, a->prev) > 0.0 || cross(a, a->next, b) > 0.0;
    }
    static bool middleInside(const Node* a, const Node* b) {
        const Node* p = a;
        bool inside = false;
        const double px = 0.5 * (a->x + b->x), py = 0.5 * (a->y + b->y);
        do {
            if ((p->y > py) != (p->next->y > py) && p->next->y != p->y &&
                px < (p->next->x - p->x) * (py - p->y) / (p->next->y - p->y) + p->x)
                inside = !inside;
            p = p->next;
        } while (p != a);
        return inside;
    }
    static bool isValidDiagonal(const Node* a, const Node* b) {
        return a->next->i != b->i && a->prev->i != b->i && !intersectsPolygon(a, b) &&
               ((locallyInside(a, b) && locallyInside(b, a) && middleInside(a, b) &&
                 (cross(a->prev, a, b->prev) != 0.0 || cross(a, b->prev, b) != 0.0)) ||
                (equals(a, b) && cross(a->prev, a, a->next) < 0.0 && cross(b->prev, b, b->next) < 0.0));
    }
    static bool sectorContainsSector(const Node* m, const Node* p) {
        return cross(m->prev, m, p->prev) > 0.0 && cross(p->next, m, m->next) > 0.0;
    }

    Node* cureLocalIntersections(Node* start) {
        Node* p = start;
        do {
            Node* a = p->prev;
            Node* b = p->next->next;
            if (!equals(a, b) && intersects(a, p, p->next, b) && locallyInside(a, b) && locallyInside(b, a)) {
                emit(a, p, b);
                removeNode(p);
                removeNode(p->next);
                p = start = b;
            }
            p = p->next;
        } while (p != start);
        return filterPoints(p);
    }

    // Links a and b with a diagonal, splitting one ring into two; returns the
    // copy of b that starts the second ring.
    Node* splitPolygon(Node* a, Node* b) {
        pool_.push_back(Node{a->i, a->x, a->y});
        Node* a2 = &pool_.back();
        pool_.push_back(Node{b->i, b->x, b->y});
        Node* b2 = &pool_.back();
        Node* an = a->next;
        Node* bp = b->prev;
        a->next = b;
        b->prev = a;
        a2->next = an;
        an->prev = a2;
        b2->next = a2;
        a2->prev = b2;
        bp->next = b2;
        b2->prev = bp;
        return b2;
    }

    void splitEarcut(Node* start, int depth) {
        size_t ring = 0;
        const Node* q = start;
        do {
            ++ring;
            q = q->next;
        } while (q != start);
        Node* a = start;
        do {
            Node* b = a->next->next;
            while (b != a->prev) {
                work_ += ring;  // each diagonal test walks the ring
                if (work_ > kWorkBudget) return;
                if (a->i != b->i && isValidDiagonal(a, b)) {
                    Node* c = splitPolygon(a, b);
                    a = filterPoints(a, a->next);
                    c = filterPoints(c, c->next);
                    earcutLinked(a, 0, depth);
                    earcutLinked(c, 0, depth);
                    return;
                }
                b = b->next;
            }
            a = a->next;
        } while (a != start);
    }

    Node* findHoleBridge(Node* hole, Node* outer) {
        Node* p = outer;
        const double hx = hole->x, hy = hole->y;
        double qx = -std::numeric_limits<double>::infinity();
        Node* m = nullptr;
        // A ray from the hole's leftmost point to the left: the nearest
        // outer edge it meets; its endpoint with the smaller x is a candidate.
        do {
            if (hy <= p->y && hy >= p->next->y && p->next->y != p->y) {
                const double x = p->x + (hy - p->y) * (p->next->x - p->x) / (p->next->y - p->y);
                if (x <= hx && x > qx) {
                    qx = x;
                    m = p->x < p->next->x ? p : p->next;
                    if (x == hx) return m;  // the hole touches the outer edge
                }
            }
            p = p->next;
        } while (p != outer);
        if (!m) return nullptr;
        // Points inside the triangle (hole point, hit point, candidate) would
        // block the bridge: take the one at the smallest angle to the ray.
        Node* stop = m;
        const double mx = m->x, my = m->y;
        double tanMin = std::numeric_limits<double>::infinity();
        p = m;
        do {
            if (hx >= p->x && p->x >= mx && hx != p->x &&
                pointInTriangle(hy < my ? hx : qx, hy, mx, my, hy < my ? qx : hx, hy, p->x, p->y)) {
                const double tan = std::abs(hy - p->y) / (hx - p->x);
                if (locallyInside(p, hole) &&
                    (tan < tanMin ||
                     (tan == tanMin && (p->x > m->x || (p->x == m->x && sectorContainsSector(m, p)))))) {
                    m = p;
                    tanMin = tan;
                }
            }
            p = p->next;
        } while (p != stop);
        return m;
    }

    Node* eliminateHole(Node* hole, Node* outer) {
        Node* bridge = findHoleBridge(hole, outer);
        if (!bridge) return outer;  // a hole outside the outer ring: ignored
        Node* bridgeReverse = splitPolygon(bridge, hole);
        filterPoints(bridgeReverse, bridgeReverse->next);
        return filterPoints(bridge, bridge->next);
    }

    void indexCurve(Node* start) {
        Node* p = start;
        do {
            if (p->z < 0) p->z = zOrder(p->x, p->y);
            p->prevZ = p->prev;
            p->nextZ = p->next;
            p = p->next;
        } while (p != start);
        p->prevZ->nextZ = nullptr;
        p->prevZ = nullptr;
        sortLinked(p);
    }

    // Simon Tatham's linked-list merge sort by z.
    static Node* sortLinked(Node* list) {
        int inSize = 1;
        int numMerges;
        do {
            Node* p = list;
            list = nullptr;
            Node* tail = nullptr;
            numMerges = 0;
            while (p) {
                ++numMerges;
                Node* q = p;
                int pSize = 0;
                for (int k = 0; k < inSize; ++k) {
                    ++pSize;
                    q = q->nextZ;
                    if (!q) break;
                }
                int qSize = inSize;
                while (pSize > 0 || (qSize > 0 && q)) {
                    Node* e;
                    if (pSize != 0 && (qSize == 0 || !q || p->z <= q->z)) {
                        e = p;
                        p = p->nextZ;
                        --pSize;
                    } else {
                        e = q;
                        q = q->nextZ;
                        --qSize;
                    }
                    if (tail)
                        tail->nextZ = e;
                    else
                        list = e;
                    e->prevZ = tail;
                    tail = e;
                }
                p = q;
            }
            if (tail) tail->nextZ = nullptr;
            inSize *= 2;
        } while (numMerges > 1);
        return list;
    }
};

}  // namespace

void earcut(const std::vector<glm::dvec2>& points, const std::vector<std::vector<uint32_t>>& rings,
            std::vector<uint32_t>& triangles) {
    Earcut(points, triangles).run(rings);
}

}  // namespace vedute::city
