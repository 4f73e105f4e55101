// The A* open list with decrease-key against the textbook lazy heap it replaced: the same nodes
// come out in the same order, so searches (and every path, and every episode) are unchanged.
#include <gtest/gtest.h>

#include <functional>
#include <queue>

#include "open_list.hpp"
#include "tmprl/rng.hpp"

using tmprl::planning::OpenList;

namespace {

// A random search-like sequence: push nodes, lower some keys, pop, and never push a node that
// came out (as A* never reopens a closed node). Keys collide often, so the tie-break is tested.
void compareOnRandomSequence(std::uint64_t seed) {
  tmprl::Rng rng(seed);
  const int n = 200;
  OpenList ours(n);
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                      std::greater<std::pair<double, int>>>
      lazy;
  std::vector<double> key(n, 1e300);
  std::vector<char> closed(n, 0);
  auto lazy_pop = [&] {
    for (;;) {
      const auto top = lazy.top();
      lazy.pop();
      if (!closed[top.second]) return top;
    }
  };
  int popped = 0;
  for (int step = 0; step < 5000; ++step) {
    if (!ours.empty() && rng.below(3) == 0) {
      const auto a = ours.pop();
      const auto b = lazy_pop();
      ASSERT_EQ(a, b) << "seed " << seed << ", pop " << popped;
      closed[a.second] = 1;
      ++popped;
      continue;
    }
    const int node = static_cast<int>(rng.below(n));
    const double f = static_cast<double>(rng.below(50));  // whole numbers: many ties
    if (closed[node] || f >= key[node]) continue;         // only improvements, as in A*
    key[node] = f;
    ours.push(f, node);
    lazy.push({f, node});
  }
  while (!ours.empty()) {
    const auto a = ours.pop();
    ASSERT_EQ(a, lazy_pop()) << "seed " << seed;
    closed[a.second] = 1;
  }
  for (;;) {  // nothing left in the lazy heap but superseded pairs
    if (lazy.empty()) break;
    EXPECT_TRUE(closed[lazy.top().second]);
    lazy.pop();
  }
}

}  // namespace

TEST(OpenList, PopsInTheOrderOfTheLazyHeap) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) compareOnRandomSequence(seed);
}

TEST(OpenList, TiesGoToTheLowerNode) {
  OpenList list(4);
  list.push(1.0, 3);
  list.push(1.0, 1);
  list.push(2.0, 0);
  list.push(0.5, 2);
  list.push(1.0, 2);  // raised back to a tie
  EXPECT_EQ(list.pop(), std::make_pair(1.0, 1));
  EXPECT_EQ(list.pop(), std::make_pair(1.0, 2));
  EXPECT_EQ(list.pop(), std::make_pair(1.0, 3));
  EXPECT_EQ(list.pop(), std::make_pair(2.0, 0));
  EXPECT_TRUE(list.empty());
}
