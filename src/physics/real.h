// The floating type of the link stage: its per-link Model constants, the State's link history,
// forces and strains, and the arithmetic of the beams (docs/engine.md, "Precision").
// EVOVOX_PRECISION=float (CMake) builds it in float; double gives the all-double engine. The
// integration state (positions, orientations, momenta), simulated time and every sum over
// voxels stay double in both.
#pragma once
#include <bit>
#include <cstdint>
#include <type_traits>

namespace evovox::physics {

#if defined(EVOVOX_PRECISION_FLOAT)
using Real = float;
#else
using Real = double;
#endif

// The unsigned integer of a float type's width, for the OR-reduced flags of vectorised loops; and
// Real's, unsigned and signed.
template <class T>
using BitsOf = std::conditional_t<sizeof(T) == 8, uint64_t, uint32_t>;
using RealBits = BitsOf<Real>;
using RealSignedBits = std::make_signed_t<RealBits>;

}  // namespace evovox::physics
