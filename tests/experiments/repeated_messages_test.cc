#include "riskplan/framework/repeated_messages.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace riskplan::experiments {
namespace {

// OctoMap's form of an out-of-bounds report (octomap_types.h OCTOMAP_WARNING_STR).
void OctoMapStyleWarning(std::ostream& out, double x) {
  out << "WARNING: "
      << "coordinates ( " << x << " 0 0 ) out of bounds in computeKey" << std::endl;
}

TEST(RepeatedMessageLimit, ShowsEachKindThreeTimesThenCountsTheRest) {
  std::ostringstream out;
  {
    RepeatedMessageLimit limit(out);
    for (int i = 0; i < 1000; ++i) OctoMapStyleWarning(out, 1e9 + i);
    EXPECT_EQ(limit.suppressed(), 997u);
  }
  const std::string text = out.str();
  EXPECT_EQ(text,
            "WARNING: coordinates ( 1e+09 0 0 ) out of bounds in computeKey\n"
            "WARNING: coordinates ( 1e+09 0 0 ) out of bounds in computeKey\n"
            "WARNING: coordinates ( 1e+09 0 0 ) out of bounds in computeKey\n"
            "riskplan: further messages like the one above are counted, not shown\n"
            "riskplan: 997 repeated library messages were not shown\n");
}

TEST(RepeatedMessageLimit, OtherLinesPassThroughUnchangedAndInOrder) {
  std::ostringstream out;
  {
    RepeatedMessageLimit limit(out, {.shown_per_kind = 1, .max_kinds = 64});
    out << "riskplan: map.bt:3: bad header" << std::endl;
    out << "WARN about nothing\n";
    out << "goal 1/3\rgoal 2/3\r" << std::flush;
    out << "ERROR: Raycasting in direction (0,0,0) is not possible!\n";
    out << "ERROR: Raycasting in direction (0,0,0) is not possible!\n";
    out << "WARNING: Voxel out of bounds\n";
    out << "done\n";
  }
  EXPECT_EQ(out.str(),
            "riskplan: map.bt:3: bad header\n"
            "WARN about nothing\n"
            "goal 1/3\rgoal 2/3\r"
            "ERROR: Raycasting in direction (0,0,0) is not possible!\n"
            "riskplan: further messages like the one above are counted, not shown\n"
            "WARNING: Voxel out of bounds\n"
            "riskplan: further messages like the one above are counted, not shown\n"
            "done\n"
            "riskplan: 1 repeated library message was not shown\n");
}

TEST(RepeatedMessageLimit, KindsBeyondTheLimitShareOneCount) {
  std::ostringstream out;
  {
    RepeatedMessageLimit limit(out, {.shown_per_kind = 2, .max_kinds = 1});
    for (const char* word : {"alpha", "beta", "gamma", "delta"}) {
      out << "WARNING: " << word << "\n";
    }
    // alpha is the one tracked kind; beta and gamma are the shared kind's two shown lines.
    EXPECT_EQ(limit.suppressed(), 1u);
  }
  EXPECT_NE(out.str().find("WARNING: gamma\n"), std::string::npos);
  EXPECT_EQ(out.str().find("WARNING: delta"), std::string::npos);
}

TEST(RepeatedMessageLimit, GivesTheStreamItsBufferBackAndAddsNothingWhenNothingWasHeldBack) {
  std::ostringstream out;
  std::ostream& stream = out;  // std::ostringstream::rdbuf() always names its own buffer
  std::streambuf* own = stream.rdbuf();
  {
    RepeatedMessageLimit limit(out);
    EXPECT_NE(stream.rdbuf(), own);
    out << "WARNING: once\n"
        << "partial line without an end";
  }
  EXPECT_EQ(stream.rdbuf(), own);
  EXPECT_EQ(out.str(), "WARNING: once\npartial line without an end");
}

TEST(RepeatedMessageLimitOptions, NamesTheInvalidField) {
  std::string error;
  EXPECT_FALSE((RepeatedMessageLimitOptions{.shown_per_kind = 0}).IsValid(&error));
  EXPECT_EQ(error, "shown_per_kind = 0 must be >= 1");
  EXPECT_FALSE((RepeatedMessageLimitOptions{.max_kinds = 0}).IsValid(&error));
  EXPECT_EQ(error, "max_kinds = 0 must be >= 1");
  EXPECT_TRUE(RepeatedMessageLimitOptions{}.IsValid(&error));
}

}  // namespace
}  // namespace riskplan::experiments
