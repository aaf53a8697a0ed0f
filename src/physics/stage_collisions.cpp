// Voxel-voxel contacts (docs/model.md §2.5): penalty spheres between surface voxels. Candidate pairs
// come from a sorted spatial grid and are re-found only after some voxel has moved further than
// the margin since the last search, so the candidates always include every touching pair.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "stages.h"

namespace evovox::physics {
namespace {

constexpr double kRadiusFactor = 0.625;  // contact radius per unit rest size
constexpr int64_t kCellBias = int64_t{1} << 20;

uint64_t cell_key(int64_t cx, int64_t cy, int64_t cz) {
  return static_cast<uint64_t>((cx + kCellBias) | ((cy + kCellBias) << 21) | ((cz + kCellBias) << 42));
}

bool near_in_body(const Model& m, int a, int b) {
  const int32_t* first = m.near_voxels.data() + m.near_begin[a];
  const int32_t* last = m.near_voxels.data() + m.near_begin[a + 1];
  return std::binary_search(first, last, b);
}

// Any pair not found here is at least 2 * max radius apart until some voxel moves by the margin.
double candidate_cutoff(const Model& m) {
  return 2.0 * kRadiusFactor * m.max_rest_size + 2.0 * m.settings.collision_margin * m.s;
}

// Whether some surface voxel moved further than the margin since the last search. Every voxel is
// compared, in a loop that vectorises (an early exit or an index list would not): the others'
// reference positions are NaN, and a comparison with NaN is false.
bool needs_rebuild(const Model& m, const State& st) {
  if (!st.contacts_valid) return true;
  const double margin = m.settings.collision_margin * m.s, margin2 = margin * margin;
  const double *__restrict x = st.position.x(), *__restrict y = st.position.y(), *__restrict z = st.position.z();
  const Vec3Columns& ref = st.position_at_rebuild;
  const double *__restrict rx = ref.x(), *__restrict ry = ref.y(), *__restrict rz = ref.z();
  uint64_t moved = 0;  // flag_bits ORed
  for (int i = 0; i < m.n_voxels; ++i) {
    const double dx = x[i] - rx[i], dy = y[i] - ry[i], dz = z[i] - rz[i];
    moved |= flag_bits(dx * dx + dy * dy + dz * dz > margin2 ? 1.0 : 0.0);
  }
  return moved != 0;
}

void find_candidates(const Model& m, State& st) {
  const double cutoff = candidate_cutoff(m), cutoff2 = cutoff * cutoff, inv_cell = 1.0 / cutoff;
  auto cell = [&](double c) { const double f = std::floor(c * inv_cell); return std::isfinite(f) ? static_cast<int64_t>(std::clamp(f, -1e15, 1e15)) : int64_t{0}; };  // a non-finite position (divergence, reported later) must not overflow cx - 1
  const int ns = static_cast<int>(m.surface_voxels.size());
  for (int k = 0; k < ns; ++k) {
    const int v = m.surface_voxels[k];
    const Vec3 x = st.position[v];
    st.grid[k] = {cell_key(cell(x.x), cell(x.y), cell(x.z)), v};
    st.position_at_rebuild[v] = x;
  }
  auto less = [](const State::GridEntry& a, const State::GridEntry& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.voxel < b.voxel;
  };
  std::sort(st.grid.begin(), st.grid.end(), less);

  const int capacity = static_cast<int>(st.pair_a.size());
  int n = 0;
  for (int k = 0; k < ns; ++k) {
    const int a = st.grid[k].voxel;
    const Vec3 xa = st.position[a];
    const int64_t cx = cell(xa.x), cy = cell(xa.y), cz = cell(xa.z);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        // Cells cx-1, cx, cx+1 have consecutive keys: one search, then one run through all three
        // (the same entries in the same order as three searches).
        const uint64_t first_key = cell_key(cx - 1, cy + dy, cz + dz), last_key = first_key + 2;
        auto it = std::lower_bound(st.grid.begin(), st.grid.end(), State::GridEntry{first_key, -1}, less);
        for (; it != st.grid.end() && it->cell <= last_key; ++it) {
          const int b = it->voxel;
          if (b <= a) continue;  // each pair once
          const Vec3 d = Vec3(st.position[b]) - xa;
          if (dot(d, d) >= cutoff2) continue;  // before the binary search: most pairs end here
          if (m.body[a] == m.body[b] && near_in_body(m, a, b)) continue;
          if (n == capacity) {
            report_divergence(st, DivergenceCause::ContactCandidates, a, 0.0, capacity);
            st.n_pairs = n;
            return;
          }
          const double ka = m.floor_stiffness[a], kb = m.floor_stiffness[b];  // 2 E s each
          st.pair_a[n] = a;
          st.pair_b[n] = b;
          st.pair_k[n] = 2.0 * ka * kb / (ka + kb);
          st.pair_c[n] = 0.5 * (m.contact_damping[a] + m.contact_damping[b]);
          ++n;
        }
      }
  }
  st.n_pairs = n;
  st.contacts_valid = true;
  ++st.contact_rebuilds;
}

}  // namespace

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
