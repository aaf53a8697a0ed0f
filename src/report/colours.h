// The colours of names, from one table: each condition's and environment's line, bar and legend in
// the figures (figures.h), and whether a render draws an environment as under water.
#pragma once
#include <string>
#include <vector>

namespace evovox::report {

// The colour ("#rrggbb") of `name` among `names` (every name drawn together): the paper's
// conditions and the presets keep theirs; any other name takes the next spare colour in `names`'
// order (after the spares, they repeat; the series' line styles still tell them apart).
std::string name_colour(const std::string& name, const std::vector<std::string>& names);

// Whether an environment is drawn as water (a bluish floor and sky): a liquid medium, of
// `fluid_density` kg/m^3 as the recording says, or (NaN: an older recording) a preset's.
bool drawn_as_water(const std::string& env, double fluid_density);

}  // namespace evovox::report
