// Option values: counts and seconds that would wrap, truncate to "no limit" or mean nothing are
// refused with the reason.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "aip/support/option_values.hpp"

namespace aip::support {
namespace {

TEST(OptionValues, CountsAreDecimalDigitsWithinTheirRange) {
  std::string error;
  EXPECT_EQ(parse_count("5", 1, 10, error), 5U);
  EXPECT_EQ(parse_count("18446744073709551615", 0, std::numeric_limits<std::uint64_t>::max(), error),
            std::numeric_limits<std::uint64_t>::max());
  for (const char* bad : {"-5", "0", "11", "18446744073709551616", "", "+3", " 3", "3 ", "1e3", "0x10", "nan"}) {
    error.clear();
    EXPECT_FALSE(parse_count(bad, 1, 10, error)) << bad;
    EXPECT_EQ(error, std::string("expected a whole number from 1 to 10, found '") + bad + "'");
  }
}

TEST(OptionValues, TimeoutsAreFiniteAndNotBelowTheResolution) {
  std::string error;
  EXPECT_EQ(parse_timeout("0", error), std::chrono::milliseconds(0));
  EXPECT_EQ(parse_timeout("0.001", error), std::chrono::milliseconds(1));
  EXPECT_EQ(parse_timeout("2.5", error), std::chrono::milliseconds(2500));
  EXPECT_EQ(parse_timeout("1e9", error), std::chrono::milliseconds(1'000'000'000'000));
  EXPECT_FALSE(parse_timeout("0.0005", error));
  EXPECT_NE(error.find("below the resolution"), std::string::npos) << error;
  for (const char* bad : {"nan", "inf", "-1", "1e30", "", "5s", "1e9000"}) {
    error.clear();
    EXPECT_FALSE(parse_timeout(bad, error)) << bad;
    EXPECT_NE(error.find("expected seconds"), std::string::npos) << bad << ": " << error;
  }
}

}  // namespace
}  // namespace aip::support
