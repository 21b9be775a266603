#include "core/base/suggest.hpp"

#include <gtest/gtest.h>

namespace knot::core {
namespace {

TEST(Suggest, EditDistanceIgnoresCase) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("ORBIT", "orbit"), 0u);
  // A swap of two neighbours is one edit.
  EXPECT_EQ(editDistance("--szie", "--size"), 1u);
  EXPECT_EQ(editDistance("inof", "info"), 1u);
  EXPECT_EQ(editDistance("ab", "ba"), 1u);
  EXPECT_EQ(editDistance("abc", "ca"), 3u);  // optimal string alignment: no edit of a swapped pair
}

TEST(Suggest, ClosestMatchSuggestsCloseNamesOnly) {
  const std::vector<std::string> names = {"render", "rope", "radius", "elevation", "orbit"};
  EXPECT_EQ(closestMatch("rendr", names), "render");
  EXPECT_EQ(closestMatch("radus", names), "radius");
  EXPECT_EQ(closestMatch("elev", names), "elevation");  // a prefix counts as one edit
  EXPECT_EQ(closestMatch("ORBIT", names), "orbit");
  EXPECT_EQ(closestMatch("zzzzzz", names), "");
  EXPECT_EQ(closestMatch("inof", {"info", "identify"}), "info");
  // One edit per three letters: "rx" may be one edit off, "rxyz" (4 letters) not three.
  EXPECT_EQ(closestMatch("ropx", names), "rope");
  EXPECT_EQ(closestMatch("rxyz", names), "");
  EXPECT_EQ(didYouMean("rop", names), " (did you mean 'rope'?)");
  EXPECT_EQ(didYouMean("banana", names), "");
}

TEST(Suggest, NearestNameKeepsTheFirstOfEquals) {
  NearestName n("cat", 1);
  n.consider("bat");
  n.consider("cap");  // also one edit: the first stays
  EXPECT_EQ(n.best(), "bat");
  n.consider("cat");
  EXPECT_EQ(n.best(), "cat");
}

TEST(Suggest, NearestNameHonoursTheBound) {
  NearestName n("ovrehnad", 2);
  n.consider("figure-eight");
  EXPECT_EQ(n.best(), "");
  n.consider("overhand");  // two swaps: two edits
  EXPECT_EQ(n.best(), "overhand");
  NearestName tight("ovrehnad", 1);
  tight.consider("overhand");
  EXPECT_EQ(tight.best(), "");
  // Without `prefixes`, a prefix is just as far as its missing letters.
  NearestName noPrefix("elev", 2);
  noPrefix.consider("elevation");
  EXPECT_EQ(noPrefix.best(), "");
}

TEST(Suggest, LongWordsAreSkippedByLength) {
  // A word of thousands of letters is not near any short name, and costs no comparison.
  const std::string huge(5000, 'x');
  NearestName n(huge, 2);
  n.consider("overhand");
  EXPECT_EQ(n.best(), "");
  EXPECT_EQ(closestMatch(huge, {"render"}), "");
}

}  // namespace
}  // namespace knot::core
