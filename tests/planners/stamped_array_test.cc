#include "riskplan/planners/internal/stamped_array.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "riskplan/planners/internal/lazy_records.h"
#include "riskplan/planners/search_state.h"

namespace riskplan::internal {
namespace {

struct Record {
  double value;
  std::uint32_t stamp;
  static void Init(Record& r) { r.value = -1.0; }
};

TEST(StampedArray, NewStorageIsZeroedAndStartsAtGenerationOne) {
  StampedArray<Record> a;
  a.Begin(5);
  EXPECT_EQ(a.size(), 5u);
  EXPECT_EQ(a.generation(), 1u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].stamp, 0u);
    EXPECT_EQ(a[i].value, 0.0);
  }
  a[2].stamp = a.generation();
  a.Begin(5);  // same size: the storage stays, the generation moves on
  EXPECT_EQ(a.generation(), 2u);
  EXPECT_EQ(a[2].stamp, 1u);
  a.Begin(7);  // a new size: fresh zeroed storage
  EXPECT_EQ(a.generation(), 1u);
  EXPECT_EQ(a[2].stamp, 0u);
}

// After the last generation every stamp is cleared, so no record stamped before the wrap can read
// as stamped in the new generation 1.
TEST(StampedArray, WrapClearsEveryStampOnce) {
  StampedArray<std::uint32_t, 3> a;
  a.Begin(4);
  a[1] = a.generation();  // stamped in generation 1
  a.Begin(4);
  a.Begin(4);
  ASSERT_EQ(a.generation(), 3u);
  a[0] = a.generation();
  a.Begin(4);
  EXPECT_EQ(a.generation(), 1u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], 0u) << i;
}

TEST(LazyRecords, TouchInitialisesOncePerGeneration) {
  LazyRecords<Record> r;
  r.Begin(3);
  EXPECT_FALSE(r.Touched(1));
  EXPECT_EQ(r.Find(1), nullptr);
  r.Touch(1).value = 4.0;
  EXPECT_TRUE(r.Touched(1));
  EXPECT_EQ(r.Touch(1).value, 4.0);  // not initialised again
  r.Begin(3);
  EXPECT_FALSE(r.Touched(1));
  EXPECT_EQ(r.Touch(1).value, -1.0);  // Init ran for the new generation
}

TEST(EpochSet, InsertReportsNewMembersAndClearEmptiesTheSet) {
  EpochSet s;
  s.Clear(4);
  EXPECT_TRUE(s.Insert(2));
  EXPECT_FALSE(s.Insert(2));
  EXPECT_TRUE(s.Contains(2));
  EXPECT_FALSE(s.Contains(3));
  s.Clear(4);
  EXPECT_FALSE(s.Contains(2));
  EXPECT_TRUE(s.Insert(2));
}

TEST(SearchState, ClosedAndSeenBelongToTheCurrentSearchOnly) {
  SearchState st;
  st.Begin(3);
  bool fresh = false;
  SearchNode& n = st.Touch(0, &fresh);
  EXPECT_TRUE(fresh);
  EXPECT_EQ(n.g, std::numeric_limits<double>::infinity());
  n.g = 2.5;
  st.Close(0);
  EXPECT_TRUE(st.Seen(0));
  EXPECT_TRUE(st.Closed(0));
  EXPECT_EQ(st.G(0), 2.5);
  st.Reopen(0);
  EXPECT_FALSE(st.Closed(0));
  st.Begin(3);
  EXPECT_FALSE(st.Seen(0));
  EXPECT_FALSE(st.Closed(0));
  EXPECT_EQ(st.G(0), std::numeric_limits<double>::infinity());
  st.Touch(0, &fresh);
  EXPECT_TRUE(fresh);
}

}  // namespace
}  // namespace riskplan::internal
