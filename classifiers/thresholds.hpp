#pragma once
// Every number the regime classifiers decide with, in one place, each with
// its physical reason. Lengths are in particle diameters d or pipe
// diameters D, shares are of all particles in a frame; none is fitted to a
// particular case.

namespace pneumap::thresholds {

// --- Measuring concentration -------------------------------------------

// Cells of the concentration grid are about two particle diameters: big
// enough that one particle alone fills under a fifth of a cell (pi/16), so
// a dense cell needs several particles together.
inline constexpr double cell_size_diameters = 2.0;

// A cell is dense above this disc-area fraction: half of hexagonal close
// packing (0.907), where particles are in lasting contact, not in flight.
inline constexpr double dense_area_fraction = 0.45;

// A dense region holds at least this many particles: more than the group
// a few collisions bring together in a dilute flow.
inline constexpr int min_region_particles = 10;

// Two particles whose centres are closer than (1 + this) d are touching:
// a tenth of a diameter covers frames' rounding and soft-sphere overlap.
inline constexpr double contact_gap_diameters = 0.1;

// A region's height is that of its thickest stretch half a pipe diameter
// long: a heap is broad, a lone cell standing out of a layer is not.
inline constexpr double height_window_pipe_diameters = 0.5;

// Axial profile bins are one pipe diameter long: the length over which a
// pipe flow's cross-section mixes.
inline constexpr double axial_bin_pipe_diameters = 1.0;

// --- Deciding the regime ------------------------------------------------

// Fewer particles than the smallest dense region: no pattern to see.
inline constexpr int min_particles = min_region_particles;

// A plug or slug carries the majority of the solids in one structure
// across the pipe ("a single large cluster", the paper).
inline constexpr double plug_min_share = 0.5;

// Dense structures are real only if most of their particles are still in
// one a frame later: a lasting cluster, not a passing crowd.
inline constexpr double min_persistence = 0.5;

// A heap on the lower wall is taller than four particle layers; a thin
// layer is a few particles deep (the paper's stratified flow).
inline constexpr double heap_min_height_diameters = 4.0;

// Heaps hold at least a fifth of the solids: dunes are a main way the
// solids move, not a stray clump. (Between dunes and a stratified layer,
// whichever of heaps and layer carries more of the solids decides.)
inline constexpr double dunes_min_heap_share = 0.2;

// Separate dunes leave gaps: their bases cover less than three quarters of
// the pipe, where one continuous bed would cover it all.
inline constexpr double dunes_max_cover = 0.75;

// "A large portion of the particles is still transported in suspension
// above these moving clusters": at least a fifth in suspension.
inline constexpr double dunes_min_suspended_share = 0.2;

// A stratified layer carries at least a fifth of the solids along the
// lower wall (a uniform suspension puts d/(D-d), 7 % in the paper's pipe,
// within one diameter of it).
inline constexpr double layer_min_share = 0.2;

// ... and lies along most of the wall: its particles' bases cover at least
// half the pipe's length.
inline constexpr double layer_min_cover = 0.5;

// The suspension above a layer thins upwards: its centroid lies below the
// middle of the free height (0.5 for a uniform suspension).
inline constexpr double layer_max_suspension_centroid = 0.5;

// A stratified layer need not touch: saltating particles within about two
// diameters of the lower wall are the paper's "thin layer ... along the
// lower wall" whether or not they are in contact. The band is that deep
// (centres up to 2 d above where they would rest on the wall) ...
inline constexpr double wall_band_diameters = 2.0;

// ... and holds a layer when it carries at least twice what a uniform
// suspension puts there (band / free height, 15 % in the paper's pipe): a
// concentration gradient towards the wall, not scatter. With
// layer_min_share, layer_min_cover (its particles in half the pipe's
// axial bins) and the rest thinning upwards above it
// (layer_max_suspension_centroid), it is stratified.
inline constexpr double wall_band_min_excess = 2.0;

// ... and is a layer, a step in the transverse profile, not the smooth
// thinning of a suspension under gravity: the band holds at least twice
// what the next band as deep above it holds. A suspension whose
// concentration falls as exp(-y / H) changes by exp(2 d / H) between the
// two, under 2 unless it e-folds within 2 d / ln 2 = 2.9 d (0.2 D here),
// when it is a layer in all but name.
inline constexpr double wall_band_min_step = 2.0;

// Homogeneous (horizontal) and dispersed (vertical) flow: nearly all the
// solids in suspension ...
inline constexpr double suspension_min_share = 0.8;

// ... and spread along the pipe: the axial profile's coefficient of
// variation beyond Poisson scatter stays under that of solids filling half
// the pipe and leaving the other half empty (1). Clusters and streamers of
// a suspension stay below it; a plug or a crowd in one stretch does not.
inline constexpr double spread_max_axial_cv_excess = 1.0;

// The window label needs at least half of its frames to agree with it.
inline constexpr double min_agreement = 0.5;

}  // namespace pneumap::thresholds
