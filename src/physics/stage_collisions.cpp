// Voxel-voxel contacts (docs/model.md §2.5): penalty spheres between surface voxels. Candidate pairs
// come from a sorted spatial grid and are re-found only after some voxel has moved further than
// the margin since the last search, so the candidates always include every touching pair.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "stages.h"

namespace evovox::physics {
namespace {

constexpr double kRadiusFactor = 0.625;  // contact radius per unit rest size
constexpr int64_t kCellBias = int64_t{1} << 20;

uint64_t cell_key(int64_t cx, int64_t cy, int64_t cz) {
  return static_cast<uint64_t>((cx + kCellBias) | ((cy + kCellBias) << 21) | ((cz + kCellBias) << 42));
}

// Whether some surface voxel moved further than the margin since the last search. Every voxel is
// compared, in a loop that vectorises (an early exit or an index list would not): the others'
// reference positions are NaN, and a comparison with NaN is false.
bool needs_rebuild(const Model& m, const State& st) {
  if (!st.contacts_valid) return true;
  const double margin = m.settings.collision_margin * m.s, margin2 = margin * margin;
  const double* __restrict x = st.position.x(), * __restrict y = st.position.y(), * __restrict z = st.position.z();
  const Vec3Columns& ref = st.position_at_rebuild;
  const double* __restrict rx = ref.x(), * __restrict ry = ref.y(), * __restrict rz = ref.z();
  uint64_t moved = 0;  // flag_bits ORed
  for (int i = 0; i < m.n_voxels; ++i) {
    const double dx = x[i] - rx[i], dy = y[i] - ry[i], dz = z[i] - rz[i];
    moved |= flag_bits(dx * dx + dy * dy + dz * dz > margin2 ? 1.0 : 0.0);
  }
  return moved != 0;
}

// The grid cell of a coordinate. A non-finite position (divergence, reported later) must not
// overflow cx - 1: its cell is clamped, not cast.
int64_t cell_of(double c, double inv_cell) {
  const double f = std::floor(c * inv_cell);
  return std::isfinite(f) ? static_cast<int64_t>(std::clamp(f, -1e15, 1e15)) : int64_t{0};
}
uint64_t cell_key_of(Vec3 x, double inv_cell) {
  return cell_key(cell_of(x.x, inv_cell), cell_of(x.y, inv_cell), cell_of(x.z, inv_cell));
}

// The surface voxels sorted by cell (then by index), into the grid's columns; their positions
// are kept as the reference for needs_rebuild.
void sort_grid(const Model& m, State& st, double inv_cell) {
  const int ns = static_cast<int>(m.surface_voxels.size());
  for (int k = 0; k < ns; ++k) {
    const int v = m.surface_voxels[k];
    const Vec3 x = st.position[v];
    st.grid[k] = {cell_key_of(x, inv_cell), v};
    st.position_at_rebuild[v] = x;
  }
  std::sort(st.grid.begin(), st.grid.end(), [](const State::GridEntry& a, const State::GridEntry& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.voxel < b.voxel;
  });
  for (int k = 0; k < ns; ++k) {
    st.grid_cell[k] = st.grid[k].cell;
    st.grid_voxel[k] = st.grid[k].voxel;
    st.grid_position[k] = st.position[st.grid[k].voxel];
  }
}

// The first entry whose cell key is at least `key`, from the previous answer (std::lower_bound's
// result). The voxels are searched in sorted order, so a row's first key rises with theirs and the
// cursor only moves forward, a step or two; it also moves back, for keys that do not rise (cells
// beyond 2^20, only in a diverged state).
int row_start(const std::vector<uint64_t>& cell, int cursor, uint64_t key) {
  while (cursor > 0 && cell[cursor - 1] >= key) --cursor;
  while (cursor < static_cast<int>(cell.size()) && cell[cursor] < key) ++cursor;
  return cursor;
}

// The voxels after a (by index) among the entries from `begin` with keys up to last_key that are
// not beyond the cutoff from xa, in order, into grid_hits; returns how many. Branch-free: each
// entry's voxel is written and kept only when it passes (the tests mispredicted half the time).
int scan_row(State& st, int begin, uint64_t last_key, int a, Vec3 xa, double cutoff2) {
  const uint64_t* __restrict cell = st.grid_cell.data();
  const int32_t* __restrict voxel = st.grid_voxel.data();
  const Vec3Pointers<const double> x = std::as_const(st.grid_position).pointers();
  int32_t* __restrict hits = st.grid_hits.data();
  const int ns = static_cast<int>(st.grid_cell.size());
  int n = 0;
  for (int j = begin; j < ns && cell[j] <= last_key; ++j) {
    const Vec3 d = x[j] - xa;
    hits[n] = voxel[j];
    n += (voxel[j] > a) & !(dot(d, d) >= cutoff2);  // a NaN distance is kept, as by the pair test
  }
  return n;
}

// Appends the pair (a, b) with its contact constants; false, and the divergence reported, when
// the State's pair lists are full.
bool add_pair(const Model& m, State& st, int a, int b) {
  const int n = st.n_pairs;
  if (n == static_cast<int>(st.pair_a.size())) {
    report_divergence(st, DivergenceCause::ContactCandidates, a, 0.0, static_cast<double>(n));
    return false;
  }
  const double ka = m.floor_stiffness[a], kb = m.floor_stiffness[b];  // 2 E s each
  st.pair_a[n] = a;
  st.pair_b[n] = b;
  st.pair_k[n] = 2.0 * ka * kb / (ka + kb);
  st.pair_c[n] = 0.5 * (m.contact_damping[a] + m.contact_damping[b]);
  st.n_pairs = n + 1;
  return true;
}

// Every pair of surface voxels nearer than the cutoff, but those of one body fewer than 6 hops
// apart: for each voxel in sorted order, the 3x3 rows of three cells around its own.
void find_candidates(const Model& m, State& st) {
  const double cutoff = contact_candidate_cutoff(m), cutoff2 = cutoff * cutoff, inv_cell = 1.0 / cutoff;
  sort_grid(m, st, inv_cell);
  st.n_pairs = 0;
  int cursor[9] = {};
  for (int k = 0; k < static_cast<int>(st.grid_voxel.size()); ++k) {
    const int a = st.grid_voxel[k];
    const Vec3 xa = st.grid_position[k];  // its position, copied by sort_grid
    const int64_t cx = cell_of(xa.x, inv_cell), cy = cell_of(xa.y, inv_cell), cz = cell_of(xa.z, inv_cell);
    for (int r = 0; r < 9; ++r) {
      // Cells cx-1, cx, cx+1 of row (dy, dz) have consecutive keys: one run through all three.
      const uint64_t first_key = cell_key(cx - 1, cy + r % 3 - 1, cz + r / 3 - 1);
      cursor[r] = row_start(st.grid_cell, cursor[r], first_key);
      const int hits = scan_row(st, cursor[r], first_key + 2, a, xa, cutoff2);
      for (int h = 0; h < hits; ++h) {
        const int b = st.grid_hits[h];
        if (m.body[a] == m.body[b] && near_in_body(m, a, b)) continue;
        if (!add_pair(m, st, a, b)) return;
      }
    }
  }
  st.contacts_valid = true;
  ++st.contact_rebuilds;
}

}  // namespace

// Any pair not found by the search is at least 2 * max radius apart until some voxel moves by the
// margin.
double contact_candidate_cutoff(const Model& m) {
  return 2.0 * kRadiusFactor * m.max_rest_size + 2.0 * m.settings.collision_margin * m.s;
}

void stage_collisions(const Model& m, State& st) {
  if (!m.settings.collisions) return;
  if (needs_rebuild(m, st)) find_candidates(m, st);
  for (int k = 0; k < st.n_pairs; ++k) {
    const int a = st.pair_a[k], b = st.pair_b[k];
    const Vec3 d = Vec3(st.position[b]) - Vec3(st.position[a]);
    const double dist2 = dot(d, d);
    const double reach = kRadiusFactor * (st.rest_size[a] + st.rest_size[b]);
    if (dist2 >= reach * reach || dist2 == 0.0) continue;
    const double dist = std::sqrt(dist2);
    const Vec3 u = (1.0 / dist) * d;
    const Vec3 va = m.inv_mass[a] * Vec3(st.lin_mom[a]), vb = m.inv_mass[b] * Vec3(st.lin_mom[b]);
    const Vec3 f = (st.pair_k[k] * (reach - dist) + st.pair_c[k] * dot(va - vb, u)) * u;
    st.force[a] -= f;
    st.force[b] += f;
  }
}

}  // namespace evovox::physics
