#include "neighbour_list.hpp"

#include "parallel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pneumap {

void NeighbourList::configure(double length, double width, double contact_distance, double skin, bool periodic) {
  length_ = length;
  width_ = width;
  skin_ = skin;
  cutoff_ = contact_distance + skin;
  periodic_ = periodic;
  nx_ = std::max(1, static_cast<int>(std::floor(length / cutoff_)));
  ny_ = std::max(1, static_cast<int>(std::floor(width / cutoff_)));
  // The forward stencil visits the cell at cx + 1; with fewer than three
  // cells around a periodic axis that cell is also cx - 1 and pairs would
  // be listed twice.
  if (periodic_ && nx_ < 3)
    throw std::invalid_argument("periodic pipe shorter than three neighbour cells");
  inv_hx_ = nx_ / length;
  inv_hy_ = ny_ / width;
  x_built_.clear();
}

int NeighbourList::cell_x(double x) const {
  return std::clamp(static_cast<int>(x * inv_hx_), 0, nx_ - 1);
}
int NeighbourList::cell_y(double y) const {
  return std::clamp(static_cast<int>(y * inv_hy_), 0, ny_ - 1);
}

namespace {

// How many of the particles [lo, hi) have moved more than sqrt(limit2)
// since the list was built (x, y against xb, yb; Periodic: the shorter
// way round a pipe of this length). A count, not the largest move: it
// needs no order, and the loop's locals (no lambda's captures, which the
// vectoriser reads as memory each pass) let it run in vector registers.
template <bool Periodic>
double count_moved(const double* __restrict x, const double* __restrict y, const double* __restrict xb,
                   const double* __restrict yb, long lo, long hi, double limit2, double length) {
  const double half_length = 0.5 * length;
  double count = 0;
#pragma omp simd reduction(+ : count)
  for (long i = lo; i < hi; ++i) {
    double dx = x[i] - xb[i];
    if constexpr (Periodic) dx -= (dx > half_length) * length - (dx < -half_length) * length;
    const double dy = y[i] - yb[i];
    count += dx * dx + dy * dy > limit2 ? 1.0 : 0.0;
  }
  return count;
}

}  // namespace

bool NeighbourList::needs_rebuild(const Particles& p) const {
  const std::size_t n = p.size();
  if (x_built_.size() != n) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const double *x = p.x.data(), *y = p.y.data(), *xb = x_built_.data(), *yb = y_built_.data();
  // The most of any block: the same on any number of threads. (Written
  // as a max over particles inside a lambda it was one scalar chain, a
  // vmaxsd's latency a particle: 1.2 ns a particle-step, 10 % of
  // settle-2000's first 0.1 s.)
  const double moved = parallel_blocks_max(threads_, static_cast<long>(n), 0.0, [&](long lo, long hi) {
    return periodic_ ? count_moved<true>(x, y, xb, yb, lo, hi, limit2, length_)
                     : count_moved<false>(x, y, xb, yb, lo, hi, limit2, length_);
  });
  return moved > 0;
}

void NeighbourList::save_history(const Particles& p) {
  const std::size_t n = p.size();
  saved_first_.assign(n + 1, 0);
  if (first.size() != n + 1) {  // no list yet (first build) or a new particle set
    saved_other_.clear();
    saved_value_.clear();
    saved_force_.clear();
    saved_tangential_.clear();
    return;
  }
  const auto remembered = [&](int k) { return history[k] != 0.0 || normal_force[k] != 0.0; };
  for (std::size_t i = 0; i < n; ++i)
    for (int k = first[i]; k < first[i + 1]; ++k)
      if (remembered(k)) ++saved_first_[std::min(p.id[i], p.id[partner[k]]) + 1];
  for (std::size_t a = 0; a < n; ++a) saved_first_[a + 1] += saved_first_[a];
  saved_other_.resize(saved_first_[n]);
  saved_value_.resize(saved_first_[n]);
  saved_force_.resize(saved_first_[n]);
  saved_tangential_.resize(saved_first_[n]);
  std::vector<std::int32_t>& fill = cell_cursor_;
  fill.assign(saved_first_.begin(), saved_first_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = first[i]; k < first[i + 1]; ++k)
      if (remembered(k)) {
        const int a = p.id[i], b = p.id[partner[k]];
        const int slot = fill[std::min(a, b)]++;
        saved_other_[slot] = std::max(a, b);
        saved_value_[slot] = history[k];
        saved_force_[slot] = normal_force[k];
        saved_tangential_[slot] = tangential_force.empty() ? 0.0 : tangential_force[k];
      }
}

void NeighbourList::sort_into_cells(Particles& p) {
  const std::size_t n = p.size();
  const int cells = nx_ * ny_;
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    // x-major cell numbers: the pipe is long in x, so neighbouring cells
    // across it are numerically close.
    cell_of_[i] = cell_x(p.x[i]) * ny_ + cell_y(p.y[i]);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (int c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  cell_cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[cell_cursor_[cell_of_[i]]++] = static_cast<std::int32_t>(i);

  scratch_.resize(n);
  for (auto* a : p.arrays()) {
    if (a->size() != n) continue;  // the gas arrays of a scene without gas
    for (std::size_t k = 0; k < n; ++k) scratch_[k] = (*a)[order_[k]];
    a->swap(scratch_);
  }
  scratch_id_.resize(n);
  for (std::size_t k = 0; k < n; ++k) scratch_id_[k] = p.id[order_[k]];
  p.id.swap(scratch_id_);
}

void NeighbourList::build_pairs(const Particles& p) {
  const std::size_t n = p.size();
  const double cut2 = cutoff_ * cutoff_;
  const double half_length = 0.5 * length_;
  first.resize(n + 1);
  partner.clear();
  row.clear();
  // Forward half stencil: the own cell (later slots only) and four of the
  // eight neighbours, so each pair is met once.
  static constexpr int stencil[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
  for (int cx = 0; cx < nx_; ++cx) {
    for (int cy = 0; cy < ny_; ++cy) {
      const int c = cx * ny_ + cy;
      for (int i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
        first[i] = static_cast<std::int32_t>(partner.size());
        const double xi = p.x[i], yi = p.y[i];
        auto visit = [&](int j) {
          double dx = p.x[j] - xi;
          if (periodic_) dx -= (dx > half_length) * length_ - (dx < -half_length) * length_;
          const double dy = p.y[j] - yi;
          if (dx * dx + dy * dy < cut2) {
            partner.push_back(j);
            row.push_back(i);
          }
        };
        for (int j = i + 1; j < cell_start_[c + 1]; ++j) visit(j);
        for (const auto& s : stencil) {
          int ox = cx + s[0];
          const int oy = cy + s[1];
          if (oy < 0 || oy >= ny_) continue;
          if (ox >= nx_) {
            if (!periodic_) continue;
            ox -= nx_;
          }
          const int o = ox * ny_ + oy;
          for (int j = cell_start_[o]; j < cell_start_[o + 1]; ++j) visit(j);
        }
      }
    }
  }
  first[n] = static_cast<std::int32_t>(partner.size());
}

void NeighbourList::restore_history(const Particles& p) {
  // resize grows the buffer geometrically (assign would allocate exactly),
  // so a list that keeps growing a little reallocates rarely.
  history.resize(partner.size());
  std::fill(history.begin(), history.end(), 0.0);
  normal_force.resize(partner.size());
  std::fill(normal_force.begin(), normal_force.end(), 0.0);
  tangential_force.resize(partner.size());
  std::fill(tangential_force.begin(), tangential_force.end(), 0.0);
  if (saved_other_.empty()) return;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const int a = p.id[i], b = p.id[partner[k]];
      const int lo = std::min(a, b), hi = std::max(a, b);
      for (int s = saved_first_[lo]; s < saved_first_[lo + 1]; ++s)
        if (saved_other_[s] == hi) {
          history[k] = saved_value_[s];
          normal_force[k] = saved_force_[s];
          tangential_force[k] = saved_tangential_[s];
          break;
        }
    }
}

void NeighbourList::find_wall_candidates(const Particles& p) {
  // A particle moves less than skin/2 before the next rebuild, so one
  // farther than R + skin from every wall cannot reach one.
  const double reach = 0.5 * (cutoff_ - skin_) + skin_;
  const double side_reach = reach + wall_reach_beyond_;
  wall_candidates.clear();
  wall_reach.clear();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const unsigned walls = (p.y[i] < side_reach ? 1u : 0u) | (p.y[i] > width_ - side_reach ? 2u : 0u) |
                           (!periodic_ && p.x[i] < reach ? 4u : 0u) | (!periodic_ && p.x[i] > length_ - reach ? 8u : 0u);
    if (walls == 0) continue;
    wall_candidates.push_back(static_cast<std::int32_t>(i));
    wall_reach.push_back(static_cast<std::uint8_t>(walls));
  }
}

void NeighbourList::set_threads(int n) {
  threads_ = n;
  if (threads_ > 1 && !first.empty()) build_incoming();
}

void NeighbourList::build_incoming() {
  const std::size_t n = first.size() - 1;
  in_first.assign(n + 1, 0);
  for (const std::int32_t j : partner) ++in_first[j + 1];
  for (std::size_t j = 0; j < n; ++j) in_first[j + 1] += in_first[j];
  in_pair.resize(partner.size());
  in_row.resize(partner.size());
  std::vector<std::int32_t>& fill = cell_cursor_;
  fill.assign(in_first.begin(), in_first.end() - 1);
  for (std::size_t i = 0; i < n; ++i)  // rows in ascending order, so each partner's entries are too
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const int slot = fill[partner[k]]++;
      in_pair[slot] = k;
      in_row[slot] = static_cast<std::int32_t>(i);
    }
}

void NeighbourList::checkpoint(StateArchive& a) {
  a.section("neighbours");
  a.io(first), a.io(partner), a.io(history), a.io(normal_force), a.io(tangential_force), a.io(wall_candidates), a.io(wall_reach);
  a.io(x_built_), a.io(y_built_), a.io(rebuilds_);
  a.io(pair_forces.touching);  // it picks the contact loop (kernels_impl.hpp)
  if (a.loading()) {
    row.resize(partner.size());
    for (std::size_t i = 0; i + 1 < first.size(); ++i)
      std::fill(row.begin() + first[i], row.begin() + first[i + 1], static_cast<std::int32_t>(i));
    pair_forces.list = -1;  // the threaded loop plans this list again
    if (threads_ > 1 && !first.empty()) build_incoming();
  }
}

void NeighbourList::rebuild(Particles& p) {
  save_history(p);
  sort_into_cells(p);
  build_pairs(p);
  restore_history(p);
  find_wall_candidates(p);
  if (threads_ > 1) build_incoming();
  x_built_ = p.x;
  y_built_ = p.y;
  ++rebuilds_;
}

}  // namespace pneumap
