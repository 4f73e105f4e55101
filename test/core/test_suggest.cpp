// Help for typos (tmprl/suggest.hpp): the edit distance, which names count as close, and the
// message that lists what is known.
#include <gtest/gtest.h>

#include "tmprl/suggest.hpp"

using namespace tmprl;

TEST(Suggest, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(editDistance("navigate", "navigate"), 0);
  EXPECT_EQ(editDistance("navigat", "navigate"), 1);     // one deleted
  EXPECT_EQ(editDistance("navvigate", "navigate"), 1);   // one inserted
  EXPECT_EQ(editDistance("navigete", "navigate"), 1);    // one substituted
  EXPECT_EQ(editDistance("nvaigate", "navigate"), 1);    // two neighbours swapped
  EXPECT_EQ(editDistance("Mail_Room", "mail_room"), 0);  // case does not count
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

TEST(Suggest, CloseNamesComeClosestFirstAndFarOnesNotAtAll) {
  const std::vector<std::string> known{"start_area", "printer", "mail_room", "kitchen"};
  EXPECT_EQ(closestNames("mail_rom", known), std::vector<std::string>{"mail_room"});
  EXPECT_EQ(closestNames("kitchn", known), std::vector<std::string>{"kitchen"});
  EXPECT_TRUE(closestNames("nowhere", known).empty());
  // A short word allows one edit only: "cxt" is one from "cat" and two from "cab".
  EXPECT_EQ(closestNames("cxt", {"cat", "cab", "dog"}), std::vector<std::string>{"cat"});
  // Six letters allow two edits, not three.
  EXPECT_EQ(closestNames("kitten", {"sittin"}), std::vector<std::string>{"sittin"});
  EXPECT_TRUE(closestNames("kitten", {"sitting"}).empty());
  // A prefix of at least three letters is close whatever its length.
  EXPECT_EQ(closestNames("print", known), std::vector<std::string>{"printer"});
  // Closest first.
  EXPECT_EQ(closestNames("door_ab", {"door_abc", "door_ab1x", "door_a"}).front(), "door_abc");
}

TEST(Suggest, TheMessageNamesTheClosestAndListsAShortList) {
  const std::vector<std::string> known{"start_area", "printer", "mail_room", "kitchen"};
  EXPECT_EQ(unknownName("landmark", "mail_rom", known),
            "unknown landmark 'mail_rom'; did you mean 'mail_room'? (known: start_area, printer, mail_room, "
            "kitchen)");
  EXPECT_EQ(unknownName("landmark", "nowhere", known),
            "unknown landmark 'nowhere' (known: start_area, printer, mail_room, kitchen)");
  // A long list is not printed, but the closest still is.
  EXPECT_EQ(unknownName("option", "--seeed", {"--seed", "--out", "--json"}, 0),
            "unknown option '--seeed'; did you mean '--seed'?");
  EXPECT_EQ(unknownName("door", "d", {}), "unknown door 'd' (there are no doors)");
}
