// contour.hpp — the input: a stack of parallel slices, each holding closed
// planar contours; and its validation (the paper's precondition "closed,
// simple, pairwise non-crossing Jordan curves").
//
// A Contour is a Ring plus, optionally, the source line of each vertex (for
// error messages). Slices have strictly increasing z; an empty slice is
// legal. Orientation in the input means nothing: solids and holes come from
// nesting (forest.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cmbg/polygon.hpp"
#include "cmbg/status.hpp"

namespace cmbg {

struct Contour {
    Ring points;                      ///< closing vertex not repeated
    std::vector<std::uint32_t> lines; ///< 1-based source line per vertex; empty if unknown
    std::uint32_t line = 0;           ///< line where the contour starts (0 if unknown)
};

struct Slice {
    double z = 0.0;
    std::vector<Contour> contours;
    std::uint32_t line = 0;  ///< line of the slice header (0 if unknown)
};

struct Stack {
    std::vector<Slice> slices;
    std::string file;  ///< where it was read from, for messages (may be empty)
};

[[nodiscard]] std::size_t vertex_count(const Slice& s);
[[nodiscard]] std::size_t vertex_count(const Stack& s);

/// Location of vertex v of contour c of slice s, with its source line.
[[nodiscard]] Location locate_vertex(const Stack& stack, int s, int c, int v);

/// A change made to the input on the user's behalf; always reported.
struct Repair {
    enum class Kind {
        DuplicateVertex,   ///< a vertex equal to its predecessor was removed
        ClosingVertex,     ///< a last vertex repeating the first was removed
        Reoriented,        ///< a contour's vertex order was reversed to match its nesting
        // Touching-contour repairs (repair.hpp, opt-in: --repair):
        TouchRewritten,    ///< touching contours of a slice were re-traced as simple loops
        TouchSeparated,    ///< loops meeting at one point were moved apart there by a tiny shift
        ChannelRemoved,    ///< coincident edge pieces (zero-width channel, keyhole cut, spike) removed
    };
    Kind kind;
    Location where;
    std::string message;
};

struct ValidationReport {
    std::vector<Repair> repairs;
    Error error;  ///< the first problem found; ok() when the stack is valid
};

/// Removes consecutive duplicate vertices and repeated closing vertices (each
/// removal reported), then checks every rule: finite coordinates, at least 3
/// distinct vertices, nonzero area, no self-intersection or self-touching,
/// no two contours of a slice crossing or touching, z strictly increasing.
/// O(n log n) in the number of vertices (sweep-line intersection test).
[[nodiscard]] ValidationReport normalize_and_validate(Stack& stack);

/// The checks of one slice only (no repairs, no z order), O(n log n): z
/// finite; per contour in index order: finite coordinates, >= 3 distinct
/// vertices, not all collinear, no zero-length edge, no collinear spike;
/// then no vertex shared by two places and no edge touching or crossing any
/// edge other than its two neighbours at their common vertices (one exact
/// Shamos–Hoey sweep over all contours together, stopping at the first).
/// Error locations carry the contours' source lines but no file name.
[[nodiscard]] Error validate_slice(const Slice& slice, int slice_index);

}  // namespace cmbg
