#pragma once
// Verlet neighbour list built from a cell grid, with a skin.
//
// Pairs closer than contact distance + skin are listed once each (a half
// list, CSR: partners of slot i are partner[first[i] .. first[i+1])). The
// list stays valid until some particle has moved more than skin/2 since the
// build. Each listed pair carries its tangential spring displacement
// (`history`) and its last normal force (`normal_force`), which survive
// rebuilds: they are keyed by the particles' ids.
// A rebuild also re-sorts the particles into cell order, so a particle's
// neighbours sit near it in memory.

#include <cstdint>
#include <vector>

#include "particles.hpp"
#include "state_archive.hpp"

namespace pneumap {

class NeighbourList {
 public:
  // contact_distance: centre distance at first touch (2R); skin: extra reach.
  void configure(double length, double width, double contact_distance, double skin, bool periodic);
  // How far beyond the wall a contact with it can reach (m): 0 for a flat
  // wall; a rough one's held element can carry a particle that much higher
  // (engine/contact/wall_roughness.hpp), and it must stay a candidate.
  void set_wall_reach_beyond(double extra) { wall_reach_beyond_ = extra; }

  void rebuild(Particles& p);
  bool needs_rebuild(const Particles& p) const;

  // The list as built (pairs, their history, the wall candidates, the
  // positions it was built at, the rebuild count), for a checkpoint.
  // configure() comes first; the threads' lists are made anew on reading.
  void checkpoint(StateArchive& a);

  std::size_t pair_count() const { return partner.size(); }
  long rebuilds() const { return rebuilds_; }
  double skin() const { return skin_; }

  std::vector<std::int32_t> first;    // size N + 1
  std::vector<std::int32_t> partner;  // size pair_count
  std::vector<std::int32_t> row;      // size pair_count: the slot whose row lists the pair (i of partner[k])
  std::vector<double> history;        // tangential spring displacement, m
  std::vector<double> normal_force;   // N, at the last step; 0: not in contact then
  std::vector<double> tangential_force;  // N, along t, at the last step (the central tangential dashpot)
  // Slots of the particles that may touch a wall before the next rebuild
  // (within R + skin of one): the wall loop visits only these.
  std::vector<std::int32_t> wall_candidates;
  // Beside each candidate, the walls it may reach (bit w: wall w, 0 y = 0,
  // 1 y = width, 2 x = 0, 3 x = length, the end walls only when closed):
  // a wall it was farther than R + skin from at the build it cannot touch
  // before the next, and it kept no history there (it would have been
  // within reach), so the loop leaves that wall out.
  std::vector<std::uint8_t> wall_reach;

  // The list read by partner (kept with threads > 1): the pairs in which slot
  // j is the partner, in_pair[in_first[j] .. in_first[j+1]), each with the
  // slot whose row lists it (in_row), in ascending row order. A threaded
  // contact loop adds the pairs crossing between threads from these, in
  // the order the one-thread loop adds them (kernels_impl.hpp).
  // Threads of needs_rebuild's pass; with more than one the list also
  // keeps in_* below, for the threaded contact loop.
  void set_threads(int n);
  std::vector<std::int32_t> in_first, in_pair, in_row;

  // Per listed pair, what the contact loop computed this step before
  // adding it up (kernels_impl.hpp): the force on the row's particle (N;
  // the partner takes the opposite), the torque and rolling torque on
  // both (N m), and which of them the pair gave (0 none, 1 force, 2 force
  // and torques). The loop for sparse lists stores only the pairs that
  // cross between two threads' runs of rows; the one for dense lists
  // stores every pair, and flags those it left to the one-pair loop (an
  // onset or a release within the step). touching: the pairs in contact
  // at the last step, which picks the loop.
  // And the threads' plan for this list: run r of rows
  // [bounds[r], bounds[r+1]), its rows with a crossing pair, and its
  // particles that a crossing pair reaches.
  struct PairForces {
    std::vector<double> fx, fy, torque, rolling;
    std::vector<std::uint8_t> kind;
    std::vector<std::int32_t> special;
    long touching = 0;
    long list = -1;  // rebuilds() when the plan was made
    int runs = 0;
    std::vector<int> bounds;
    std::vector<std::vector<std::int32_t>> crossing_rows, reached;
    // The threaded wall loop's force of the walls on each candidate (N),
    // summed afterwards in the candidates' order.
    std::vector<double> wall_fx, wall_fy;
  } pair_forces;

 private:
  void sort_into_cells(Particles& p);
  void build_pairs(const Particles& p);
  void save_history(const Particles& p);
  void restore_history(const Particles& p);
  void find_wall_candidates(const Particles& p);
  void build_incoming();
  int cell_x(double x) const;
  int cell_y(double y) const;

  double length_ = 1, width_ = 1, cutoff_ = 1, skin_ = 0, wall_reach_beyond_ = 0;
  bool periodic_ = false;
  int threads_ = 1;
  int nx_ = 1, ny_ = 1;
  double inv_hx_ = 1, inv_hy_ = 1;
  long rebuilds_ = 0;

  // Work arrays, kept between rebuilds so that a rebuild allocates nothing
  // once the sizes have settled.
  std::vector<double> x_built_, y_built_;
  std::vector<std::int32_t> cell_of_, cell_start_, cell_cursor_, order_;
  std::vector<double> scratch_;
  std::vector<std::int32_t> scratch_id_;
  // Saved history by the lower id of each pair: other id and values.
  std::vector<std::int32_t> saved_first_, saved_other_;
  std::vector<double> saved_value_, saved_force_, saved_tangential_;
};

}  // namespace pneumap
