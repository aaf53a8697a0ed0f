// Running gnuplot on a generated script, and the quoting that such scripts need. Shared by the
// band figures (figures.h) and the top-view path figures (paths.h).
#pragma once
#include <string>

namespace evovox::report {

// A gnuplot double-quoted string.
std::string gnuplot_quoted(const std::string& s);
// A number as gnuplot and the .dat readers read it back (%.10g).
std::string gnuplot_number(double v);

// Runs `gnuplot NAME.gp` in `dir`, which must write NAME.png and NAME.svg; throws
// std::runtime_error with gnuplot's message if it cannot be run, fails or writes neither.
void run_gnuplot(const std::string& dir, const std::string& name);

}  // namespace evovox::report
