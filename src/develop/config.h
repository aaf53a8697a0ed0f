// Every setting of development (docs/model.md §4.1–4.3, §4.5), with docs/model.md's defaults. The values
// marked [reading] are choices docs/model.md makes where the paper is silent; docs/develop.md lists them.
#pragma once
#include <array>

#include "base/name_table.h"
#include "develop/materials.h"

namespace evovox::develop {

// What a voxel does in one step, chosen by its (xadd, yadd, zadd) bits.
enum class Action : int { None, Remove, AddPosX, AddNegX, AddPosY, AddNegY, AddPosZ, AddNegZ };
inline constexpr NameTable<Action, 8> kActionNames{"action", {"none", "remove", "+x", "-x", "+y", "-y", "+z", "-z"}};

// Which surrounding cells the two morphogen inputs look at; each morphogen is a count of matching
// voxels divided by the number of cells in the neighbourhood.
enum class Neighbourhood : int {
  Moore26,  // the 26 cells sharing a face, edge or corner (default) [reading]
  Face6,    // the 6 face neighbours
};
inline constexpr NameTable<Neighbourhood, 2> kNeighbourhoodNames{"neighbourhood", {"moore26", "face6"}};

// What the morphogen counts are divided by (docs/model.md §4.1).
enum class MorphogenDivisor : int {
  Cells,     // the neighbourhood's cells, occupied or not: 26 (default) [reading]
  Occupied,  // the occupied cells among them (0 when none): the two shares add up to 1
};
inline constexpr NameTable<MorphogenDivisor, 2> kMorphogenDivisorNames{"morphogen divisor", {"cells", "occupied"}};

// When a voxel's material is set (docs/model.md §4.2).
enum class MaterialUpdate : int {
  EveryStep,  // a voxel takes the material its own outputs name, every step (default) [reading]
  WhenAdded,  // fixed when the voxel is added (its parent's outputs; the seed's own first output)
};
inline constexpr NameTable<MaterialUpdate, 2> kMaterialUpdateNames{"material update", {"every-step", "when-added"}};

// How the removals of one growth step are applied (docs/model.md §4.3).
enum class Removals : int {
  OneByOne,  // in ascending cell order, each skipped if it would split the body (default) [reading]
  Together,  // all at once; a body that splits ends its growth and is invalid (replaced, §4.5)
};
inline constexpr NameTable<Removals, 2> kRemovalsNames{"removals", {"one-by-one", "together"}};

// Which layers feed a bias unit (docs/model.md §4.1).
enum class BiasUnits : int {
  InputAndHidden,  // the hidden and the output units have a bias weight: 245 genes (default) [reading]
  Input,           // only the hidden units: 240 genes; the output units' bias weights are unused
};
inline constexpr NameTable<BiasUnits, 2> kBiasUnitsNames{"bias units", {"input-and-hidden", "input"}};

// How a cell coordinate i in 0..D-1 becomes a network input.
enum class PositionInput : int {
  Centred,  // (i - c) / c with c = (D - 1) / 2: in [-1, 1], 0 at the centre (default) [reading]
  Unit,     // i / (D - 1): in [0, 1]
};
inline constexpr NameTable<PositionInput, 2> kPositionInputNames{"position input", {"centred", "unit"}};

// How a genome becomes a body (docs/develop.md, "CPPN encoding").
enum class Encoding : int {
  Developmental,  // the paper's growth network (docs/model.md §4), 245 genes (default)
  Cppn,           // a fixed-topology CPPN painted over the design space (develop/cppn.h)
};
inline constexpr NameTable<Encoding, 2> kEncodingNames{"encoding", {"developmental", "cppn"}};

// The action table of docs/model.md §4.2, indexed by 4*xadd + 2*yadd + zadd.
inline constexpr std::array<Action, 8> kPaperActions = {
    Action::None,     // 000
    Action::AddPosZ,  // 001
    Action::AddPosY,  // 010
    Action::AddNegX,  // 011
    Action::AddPosX,  // 100
    Action::AddNegY,  // 101
    Action::AddNegZ,  // 110
    Action::Remove,   // 111
};

// Material chosen by 2*m1 + m2 (m1 = actuated, m2 = stiff): 00 fat, 01 bone, 10 soft, 11 hard.
inline constexpr std::array<int, 4> kPaperMaterialBits = {kFat, kBone, kSoftMuscle, kHardMuscle};

struct DevelopConfig {
  Encoding encoding = Encoding::Developmental;  // the settings below but design_size and
                                                // max_attempts are the growth's only
  int design_size = 11;                         // cells per side of the cubic design space; odd, seed at the centre
  int steps = 100;         // N_dev: synchronous development steps; input t = n / steps, n = 0..steps-1
  int max_voxels = 1331;   // cap: additions beyond it are skipped
  double threshold = 0.5;  // an output's bit is 1 if the output exceeds this [reading]
  Neighbourhood neighbourhood = Neighbourhood::Moore26;          // morphogen neighbourhood [reading]
  PositionInput position_input = PositionInput::Centred;         // x, y, z inputs [reading]
  MorphogenDivisor morphogen_divisor = MorphogenDivisor::Cells;  // [reading]
  MaterialUpdate materials = MaterialUpdate::EveryStep;          // [reading]
  Removals removals = Removals::OneByOne;                        // [reading]
  BiasUnits bias_units = BiasUnits::InputAndHidden;              // [reading]
  std::array<Action, 8> actions = kPaperActions;                 // action table [reading]
  std::array<int, 4> material_bits = kPaperMaterialBits;         // (m1, m2) -> material [reading]
  int max_attempts = 1000;  // §4.5: random genomes tried for a valid body before giving up
};

// Throws InputError naming the setting ("develop.<name>") when a value is out of range.
void validate(const DevelopConfig& config);

}  // namespace evovox::develop
