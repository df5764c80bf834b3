#include "dxf_chains.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>

namespace haulpath::dxf {

namespace {

// The free ends, in square cells of the snapping tolerance (a millimetre at
// the least), so that the ends near a point are found among nine cells.
class EndIndex {
public:
    EndIndex(const std::vector<ChainPiece>& pieces, double snap_m)
        : pieces_(pieces), snap_m_(snap_m), cell_m_(std::max(snap_m, 1e-3)) {
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            cells_[key(end_of(i, 0))].push_back(2 * i);
            cells_[key(end_of(i, 1))].push_back(2 * i + 1);
        }
    }

    Vec2 end_of(std::size_t piece, int end) const {
        return end == 0 ? pieces_[piece].points.front() : pieces_[piece].points.back();
    }

    // The nearest end within the tolerance of `p` of a piece not used, as
    // 2 * piece + end; of those equally near, the first met. The ends of
    // pieces used are dropped from their cells as they are met (each once),
    // an end at the very point ends the search, and no more than kMostLooked
    // free ends are weighed: so that a drawing of many lines drawn over one
    // another is joined in bounded work.
    bool nearest(Vec2 p, const std::vector<char>& used, std::size_t& found, double& distance_m) {
        constexpr std::size_t kMostLooked = 256;
        const long cx = cell(p.x_m), cy = cell(p.y_m);
        bool any = false;
        std::size_t looked = 0;
        for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy) {
                const auto at = cells_.find(pack(cx + dx, cy + dy));
                if (at == cells_.end()) continue;
                std::vector<std::size_t>& ends = at->second;
                for (std::size_t i = 0; i < ends.size();) {
                    const std::size_t e = ends[i];
                    if (used[e / 2]) {
                        ends[i] = ends.back();
                        ends.pop_back();
                        continue;
                    }
                    ++i;
                    const double d_m = norm(end_of(e / 2, static_cast<int>(e % 2)) - p);
                    if (d_m <= snap_m_ && (!any || d_m < distance_m)) {
                        found = e;
                        distance_m = d_m;
                        any = true;
                    }
                    if ((any && distance_m == 0.0) || ++looked >= kMostLooked) return any;
                }
            }
        return any;
    }

private:
    // Coordinates are within the grid's range, so that a cell's number fits.
    long cell(double v_m) const { return static_cast<long>(std::floor(std::clamp(v_m / cell_m_, -1e15, 1e15))); }
    // Two cells' numbers as one key (their low 32 bits each: cells that far
    // apart share a key, and the distance test tells them apart).
    static std::uint64_t pack(long x, long y) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
               static_cast<std::uint64_t>(static_cast<std::uint32_t>(y));
    }
    std::uint64_t key(Vec2 p) const { return pack(cell(p.x_m), cell(p.y_m)); }

    const std::vector<ChainPiece>& pieces_;
    double snap_m_;
    double cell_m_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// A piece's points as walked in the chain.
std::vector<Vec2> walked(const ChainPiece& piece, bool reversed) {
    std::vector<Vec2> points = piece.points;
    if (reversed) std::reverse(points.begin(), points.end());
    return points;
}

}  // namespace

std::vector<Chain> join_pieces(const std::vector<ChainPiece>& pieces, double snap_m) {
    std::vector<Chain> chains;
    EndIndex index(pieces, snap_m);
    std::vector<char> used(pieces.size(), 0);
    struct Link {
        std::size_t piece;
        bool reversed;
    };
    for (std::size_t first = 0; first < pieces.size(); ++first) {
        if (used[first]) continue;
        used[first] = 1;
        // Grown at both ends: a deque, so that a chain grown backwards is not
        // moved up at every piece.
        std::deque<Link> links{{first, false}};
        std::deque<double> gaps_m;  // between each link and the next
        Vec2 head = pieces[first].points.front(), tail = pieces[first].points.back();
        bool closed = false;
        double closing_gap_m = 0.0;
        // On from the tail, then back from the head; the chain closes when its
        // own other end is the nearest free end (a single piece too, drawn
        // nearly closed).
        for (int side = 0; side < 2 && !closed; ++side) {
            while (true) {
                const Vec2 at = side == 0 ? tail : head;
                const Vec2 other = side == 0 ? head : tail;
                std::size_t end = 0;
                double d_m = 0.0;
                const bool found = index.nearest(at, used, end, d_m);
                const double own_m = norm(other - at);
                const bool can_close = !(links.size() == 1 && pieces[first].points.size() < 3 && own_m == 0.0) &&
                                       own_m <= snap_m;
                if (can_close && (!found || own_m <= d_m)) {
                    closed = true;
                    closing_gap_m = own_m;
                    break;
                }
                if (!found) break;
                const std::size_t piece = end / 2;
                used[piece] = 1;
                const bool at_its_start = end % 2 == 0;
                if (side == 0) {
                    // Onwards: walked from the end that touches.
                    links.push_back({piece, !at_its_start});
                    gaps_m.push_back(d_m);
                    tail = at_its_start ? pieces[piece].points.back() : pieces[piece].points.front();
                } else {
                    // Backwards: walked towards the end that touches.
                    links.push_front({piece, at_its_start});
                    gaps_m.push_front(d_m);
                    head = at_its_start ? pieces[piece].points.back() : pieces[piece].points.front();
                }
            }
        }
        Chain chain;
        chain.closed = closed;
        for (const Link& link : links) {
            chain.pieces.push_back(link.piece);
            chain.reversed.push_back(link.reversed ? 1 : 0);
        }
        const auto note_gap = [&](double g_m) {
            if (g_m <= kSameEndM) return;
            ++chain.ends_snapped;
            chain.largest_snap_m = std::max(chain.largest_snap_m, g_m);
        };
        for (const double g_m : gaps_m) note_gap(g_m);
        if (!closed) {
            chain.gap_m = norm(tail - head);
            chains.push_back(std::move(chain));
            continue;
        }
        note_gap(closing_gap_m);
        // Joints: ends apart meet half-way; one point where they are the same.
        std::vector<Vec2>& out = chain.points;
        for (std::size_t k = 0; k < links.size(); ++k) {
            const std::vector<Vec2> points = walked(pieces[links[k].piece], links[k].reversed);
            std::size_t from = 0;
            if (k > 0) {
                out.back() = 0.5 * (out.back() + points.front());
                from = 1;
            }
            out.insert(out.end(), points.begin() + static_cast<std::ptrdiff_t>(from), points.end());
        }
        // The closing joint: the last point meets the first.
        if (out.size() >= 2) {
            out.front() = 0.5 * (out.front() + out.back());
            out.pop_back();
        }
        // A point repeated at once draws nothing.
        out.erase(std::unique(out.begin(), out.end()), out.end());
        while (out.size() >= 2 && out.front() == out.back()) out.pop_back();
        chains.push_back(std::move(chain));
    }
    return chains;
}

}  // namespace haulpath::dxf
