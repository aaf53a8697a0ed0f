// Running gnuplot on a generated script, and the quoting that such scripts need. Shared by the
// band figures (figures.h) and the top-view path figures (paths.h).
#pragma once
#include <string>
#include <vector>

namespace evovox::report {

// A gnuplot double-quoted string.
std::string gnuplot_quoted(const std::string& s);
// A number as gnuplot and the .dat readers read it back (%.10g).
std::string gnuplot_number(double v);

// The end of a figure's script: `body` (the plot commands) drawn once to NAME.png (pngcairo) and
// once to NAME.svg, both width x height pixels.
std::string gnuplot_outputs(const std::string& name, int width, int height, const std::string& body);

// One plot command of `parts` (each "DATA using ... with ..."), or a "no data" label for none.
std::string gnuplot_plot(const std::vector<std::string>& parts);

// Writes NAME.dat and NAME.gp into `dir` (atomically) and runs the script (run_gnuplot).
void draw_gnuplot(const std::string& dir, const std::string& name, const std::string& dat, const std::string& script);

// A string quoted for /bin/sh.
std::string shell_quoted(const std::string& s);

// Runs `gnuplot NAME.gp` in `dir`, which must write NAME.png and NAME.svg; throws
// std::runtime_error with gnuplot's message if it cannot be run, fails or writes neither.
void run_gnuplot(const std::string& dir, const std::string& name);

}  // namespace evovox::report
