// Target sensing (docs/model.md §4.4, paper Eq. 7): the actuation phase of a muscle voxel is the
// smallest angle between the outward normal of one of its exposed faces (world orientation) and the
// unit vector from the voxel's centre to the current target's centre; 0 if it has no exposed face,
// if no exposed face points toward the target (every dot product < 0), or if there is no target.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "physics/model.h"
#include "physics/state.h"
#include "physics/vec.h"

namespace evovox::task {

// A face whose normal makes a dot product of at least -kFacingTolerance with the unit direction to
// the target counts as pointing toward it (a perpendicular face gives pi/2 despite rounding).
inline constexpr double kFacingTolerance = 1e-9;

// The outward normal of a voxel face (physics::Face order: +x, -x, +y, -y, +z, -z), body frame.
physics::Vec3 face_normal(int face);

// The phase for the given outward unit normals (world frame) and the direction `to_target` (any
// length): acos of the largest dot product with the unit direction, or 0 if there is no normal, no
// normal points toward the target, or to_target is zero. In [0, pi/2].
double phase_from_normals(std::span<const physics::Vec3> normals, physics::Vec3 to_target);

// The actuated robot voxels (amplitude != 0) and their exposed faces, as compressed rows.
struct SensingFaces {
  std::vector<int32_t> voxel;       // model voxel indices, ascending
  std::vector<int32_t> face_begin;  // voxel.size() + 1 offsets into face_dir
  std::vector<uint8_t> face_dir;    // physics::Face of each exposed face
};

// `part` gives each model voxel's part (task::kRobotPart for the robot, see scene.h): only robot
// voxels sense. Exposed = no link on that face (a face touching a box is exposed).
SensingFaces sensing_faces(const physics::Model& model, const std::vector<int>& part);

// The phase of entry k of `faces` in the current state, the target's centre at `target` (physics
// frame, m).
double voxel_phase(const physics::State& state, const SensingFaces& faces, int k, physics::Vec3 target);

// Sets the phase of every sensing voxel: toward `target` (physics frame, m), or 0 if target is null.
void update_phases(const SensingFaces& faces, const physics::Vec3* target, physics::State& state);

}  // namespace evovox::task
