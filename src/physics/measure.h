// Read-only measurements of a state: centres of mass and energies.
#pragma once
#include <vector>

#include "model.h"
#include "state.h"

namespace evovox::physics {

// Mass-weighted centre of mass of each body (index = Model::body id).
std::vector<Vec3> body_centres(const Model& m, const State& st);
Vec3 centre_of_mass(const Model& m, const State& st);  // of all voxels

double kinetic_energy(const Model& m, const State& st);  // translational + rotational
double gravity_energy(const Model& m, const State& st);  // -m g . x (m |g| z on a level floor)
double elastic_energy(const Model& m, const State& st);  // the beams' strain energy
double floor_energy(const Model& m, const State& st);    // the floor springs' energy

}  // namespace evovox::physics
