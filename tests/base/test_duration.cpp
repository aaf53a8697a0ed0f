// Durations as written on a command line (base/duration.h): --stop-after and Python's stop_after.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "base/duration.h"

namespace evovox {
namespace {

TEST(Duration, HoursMinutesAndSecondsAddUp) {
  EXPECT_EQ(parse_duration("2h30m"), 9000.0);
  EXPECT_EQ(parse_duration("90m"), 5400.0);
  EXPECT_EQ(parse_duration("600s"), 600.0);
  EXPECT_EQ(parse_duration("1h2m3s"), 3723.0);
  EXPECT_EQ(parse_duration("1.5h"), 5400.0);
  EXPECT_EQ(parse_duration("45"), 45.0);  // a bare number is seconds
  EXPECT_EQ(parse_duration("0.25s"), 0.25);
  EXPECT_EQ(parse_duration("1m30"), 90.0);  // a last part without a unit is seconds
}

TEST(Duration, AnythingElseIsRefusedWithWhatWasExpected) {
  for (const char* bad :
       {"", "abc", "10x", "h", "5hm", "1e3s", "inf", "nan", "-5m", "0", "0s", "0h0m", "1.2.3s", ".s", " 5m", "5m "}) {
    try {
      parse_duration(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected a duration such as 2h30m, 90m, 600s"), std::string::npos)
          << e.what();
    }
  }
}

TEST(Duration, IsPrintedInWholeSecondsMinutesOrHours) {
  EXPECT_EQ(format_duration(12.4), "12s");
  EXPECT_EQ(format_duration(0.001), "0.001s");  // not "0s"
  EXPECT_EQ(format_duration(0.25), "0.25s");
  EXPECT_EQ(format_duration(0), "0s");
  EXPECT_EQ(format_duration(247), "4m07s");
  EXPECT_EQ(format_duration(7500), "2h05m");
  EXPECT_EQ(format_duration(-1), "?");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "?");
}

}  // namespace
}  // namespace evovox
