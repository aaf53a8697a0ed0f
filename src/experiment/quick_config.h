// The quick experiment's config, built in so that `evovox evolve` with no arguments runs from any
// folder. It must equal configs/quick.toml byte for byte (a test checks); when that file exists in
// the working folder, it is read instead.
#pragma once

namespace evovox::experiment {

inline constexpr const char* kQuickConfigPath = "configs/quick.toml";

inline constexpr const char* kQuickConfig =
    R"toml(# The quick experiment: all three conditions of the paper, scaled down to finish in about five
# minutes on two cores (`evovox evolve` with no arguments runs it into results/quick). Every key not
# given here keeps the paper's value (docs/evolve.md lists them; `evovox evolve --print-config`
# prints them all). Scaled: runs, population, generations and the simulated time.

[experiment]
conditions = ["ground", "water", "both"]
runs = 2
seed = 1

[evolution]
population = 10
generations = 10

[task]
duration = 2.0
)toml";

}  // namespace evovox::experiment
