// The stages of one step, in the order step() calls them (docs/model.md §2.8). Each reads the Model
// and the State and writes its own State arrays; none allocates.
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>

#include "model.h"
#include "state.h"

namespace evovox::physics {

void stage_actuation(const Model& m, State& st);   // temperatures and rest sizes at time t
void stage_links(const Model& m, State& st);       // beam forces into the link force columns
void stage_fluid(const Model& m, State& st);       // buoyancy and drag (docs/model.md §2.7)
void stage_collisions(const Model& m, State& st);  // voxel-voxel contacts
void stage_voxels(const Model& m, State& st);      // per voxel: all forces, floor, integration

// The contact search's reach: surface voxels nearer than this are candidate pairs (but those of one
// body fewer than 6 hops apart); pairs beyond it cannot touch before some voxel moves by the margin.
double contact_candidate_cutoff(const Model& m);
// Whether voxels a and b of one body are fewer than 6 link hops apart, so that they never collide
// (docs/model.md §2.5): within kNearHops lattice steps, and not one of a's exceptions
// (Model::hop_exceptions, nearly always none).
inline bool near_in_body(const Model& m, int a, int b) {
  const std::array<int, 3>&ca = m.cell[a], &cb = m.cell[b];
  const int steps = std::abs(ca[0] - cb[0]) + std::abs(ca[1] - cb[1]) + std::abs(ca[2] - cb[2]);
  const int32_t first = m.hop_exception_begin[a], last = m.hop_exception_begin[a + 1];
  if (steps > kNearHops) return false;
  if (first == last) return true;
  const int32_t* const list = m.hop_exceptions.data();
  return std::find(list + first, list + last, b) == list + last;
}

// The bits of a 0/1 double or float, for flags ORed across a vectorised loop ("did any voxel
// ..."): GCC vectorises an integer OR reduction, not a floating max, and not an OR it has turned
// into a conditional (which it does to `flag |= cond`). The integer has the float's width, so
// that the reduction has as many lanes as the loop.
template <class T>
inline BitsOf<T> flag_bits(T zero_or_one) {
  return std::bit_cast<BitsOf<T>>(zero_or_one);  // bit_cast checks that the sizes match
}

// Records a diverged simulation (the first cause wins): the voxel or link, the value and the limit
// it broke (divergence.h). Nothing is formatted here; to_string() does that after the run.
void report_divergence(State& st, DivergenceCause cause, int index, double value, double limit);

}  // namespace evovox::physics
