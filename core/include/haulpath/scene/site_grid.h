#pragma once
// Positions in the site's survey grid and in the scene (Site::origin): the
// scene holds every position less the origin, so that a site in a projected
// grid (eastings in the hundreds of thousands of metres, northings in the
// millions) is worked near zero; what a user types, reads, imports or exports
// is in the grid.
#include <optional>
#include <string>
#include <vector>

#include "haulpath/scene/limits.h"
#include "haulpath/scene/scene.h"
#include "haulpath/scene/solution.h"

namespace haulpath {

// Positions farther than this from zero are a survey grid's: a site whose
// file states no origin is then worked from one near it.
constexpr double kGridOriginAfterM = 1e5;
// An origin chosen for a site is a whole number of these, so that a grid
// position within a factor of two of it (any position of a site of a few
// kilometres) less the origin is exact (Sterbenz's lemma), and adding the
// origin back gives the position as it was.
constexpr double kGridOriginStepM = 1000.0;

inline Vec2 grid_from_site(const Site& site, Vec2 at_m) { return at_m + site.origin; }
inline Vec2 site_from_grid(const Site& site, Vec2 grid_m) { return grid_m - site.origin; }

// The origin to work grid positions from, axis by axis: the centre of their
// box in whole kGridOriginStepM when some lie farther than kGridOriginAfterM
// from zero and every one lies within a factor of two of that centre (so
// that each comes back exactly as it was read); else zero.
Vec2 origin_for(const std::vector<Vec2>& grid_positions_m);

// A grid position as messages show it, to the millimetre: "(652341.500, 7483120.250)".
std::string grid_text(Vec2 grid_m);

// The grid positions a site's coordinate may take along one axis: within
// kCoordinateM of its origin's `origin_m` (and within kGridCoordinateM).
ValueRange grid_range(double origin_m);

// How far from its origin a site's positions may lie: "1000000 m".
std::string within_text();

// Every position of the scene (pairs, dumps, waypoints, pinned reverse points,
// barriers and boundary) moved by `by_m`; false when one then lies beyond
// kCoordinateM (the scene is moved all the same).
bool translate_positions(Scene& scene, Vec2 by_m);

// What files and reports write: the scene (the solution) with its positions
// as the grid has them and no origin; the image's origin pixel is then the
// pixel at the grid's zero.
Scene scene_in_grid(const Scene& scene);
Solution solution_in_grid(const Solution& solution);

// The same layout worked from another origin (in the grid): every position
// the scene holds moves by the old origin less the new, and the image's origin
// pixel with them, so that nothing moves in the grid. The problem, and no
// change, when a position would then be more than kCoordinateM from it.
std::optional<std::string> set_site_origin(Scene& scene, Vec2 origin_m);

// Georeferencing by one known point: the point the scene holds at `at_m` is
// at `grid_m` in the site's grid (its survey coordinates). Nothing moves on
// the image or against anything else; every grid coordinate a user reads
// shifts by the same amount. The site is then worked from whole
// kGridOriginStepM near the new grid (from zero for a local one), as a file
// in that grid would be. The problem, and no change, when the grid position
// is out of range or a position would lie beyond kCoordinateM of the origin.
std::optional<std::string> place_in_grid(Scene& scene, Vec2 at_m, Vec2 grid_m);

}  // namespace haulpath
