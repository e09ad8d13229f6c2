// "Did you mean": the edit distance and the nearness threshold.
//
// Reference: the optimal-string-alignment distance (Damerau-Levenshtein restricted to one edit
// per substring), worked by hand for each pair below; it counts whole edits, so == is exact.
#include <gtest/gtest.h>

#include "loader/suggest.h"

namespace ascent::loader {
namespace {

TEST(Suggest, EditDistance) {
  EXPECT_EQ(edit_distance("duration", "duration"), 0u);
  EXPECT_EQ(edit_distance("durration", "duration"), 1u);  // one insertion
  EXPECT_EQ(edit_distance("durtaion", "duration"), 1u);   // one transposition
  EXPECT_EQ(edit_distance("duraton", "duration"), 1u);    // one deletion
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // OSA: no edit of a transposed pair
}

TEST(Suggest, NearestWithinAThirdOfTheWord) {
  const std::vector<std::string> keys = {"id", "duration", "initial_mass", "mass_flow", "tilt"};
  EXPECT_EQ(nearest("durration", keys), "duration");
  EXPECT_EQ(nearest("massflow", keys), "mass_flow");
  EXPECT_EQ(nearest("tilts", keys), "tilt");
  EXPECT_FALSE(nearest("xy", keys).has_value());
  EXPECT_FALSE(nearest("weight", keys).has_value());
  EXPECT_FALSE(nearest(std::string(100000, 'd'), keys).has_value());
}

}  // namespace
}  // namespace ascent::loader
