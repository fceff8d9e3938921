#include "common/printable.h"

#include <gtest/gtest.h>

namespace phongc {
namespace {

TEST(Printable, EscapesControlAndInvalidBytes) {
  EXPECT_EQ(printable("plain é ✓ 😀"), "plain é ✓ 😀");
  EXPECT_EQ(printable("a\nb\tc\x1b"), "a\\nb\\tc\\x1B");
  EXPECT_EQ(printable("\xFF\xC3"), "\\xFF\\xC3");
  EXPECT_EQ(printable("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // An encoded surrogate.
  EXPECT_EQ(printable("\xC0\xAF"), "\\xC0\\xAF");           // Overlong.
  EXPECT_EQ(printable("\r\x7f\x01"), "\\r\\x7F\\x01");
  // C1 controls (CSI, NEL), a line separator, a right-to-left override.
  EXPECT_EQ(printable("a\xC2\x9B"
                      "2J\xC2\x85\xE2\x80\xA8\xE2\x80\xAE"),
            "a\\u009B2J\\u0085\\u2028\\u202E");
  EXPECT_EQ(printable("\xC2\xA0\xE2\x80\x94"), "\xC2\xA0\xE2\x80\x94");  // No-break space and a dash stay.
}

// A name with a newline cannot start a line of its own, and escaping twice
// changes nothing (a message may pass through it again).
TEST(Printable, OneLineAndIdempotent) {
  const std::string forged = "a.json\nPASS b.json: forged\n\x1b[2J";
  const std::string once = printable(forged);
  EXPECT_EQ(once.find_first_of("\n\r\x1b"), std::string::npos) << once;
  EXPECT_EQ(printable(once), once);
}

}  // namespace
}  // namespace phongc
