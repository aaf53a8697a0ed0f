// Durations as people write them on a command line ("2h30m", "90m", "600s", "1.5h", "45"): for
// `evovox evolve --stop-after` and Python's evolve(stop_after=...), and the same form printed back
// (progress ETAs, summaries).
#pragma once
#include <string>

namespace evovox {

// Seconds in `text`: one or more <number><unit> parts, unit h, m or s (a bare number is seconds),
// e.g. "2h30m" = 9000. Throws std::invalid_argument naming what was expected when the text is
// empty, has another unit, a part that is not a finite non-negative number, or adds up to no time.
double parse_duration(const std::string& text);
// `seconds` if finite and > 0, else std::invalid_argument as parse_duration's, quoting `shown`:
// a number of seconds given as a number (Python's stop_after=1e-05) rather than as text.
double duration_seconds(double seconds, const std::string& shown);

// "2h05m", "4m07s", "12s" (whole seconds, rounded), under half a second "0.001s" (2 digits); "?"
// for a negative or non-finite value.
std::string format_duration(double seconds);

}  // namespace evovox
