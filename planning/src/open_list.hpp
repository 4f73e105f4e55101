#pragma once
// The A* open list: a binary min-heap of nodes keyed by (f, node), with decrease-key, so that a
// node is in it at most once. It pops nodes in exactly the order of the textbook lazy heap (push
// a new (f, node) pair at every improvement, skip the superseded pairs as they come out): the
// keys are totally ordered, and a node's superseded pairs all come after its best one. It does
// a fraction of the work, the superseded pairs never being sifted.
#include <utility>
#include <vector>

namespace tmprl::planning {

class OpenList {
 public:
  explicit OpenList(int nodes) : slot_(static_cast<std::size_t>(nodes), -1) {}

  bool empty() const { return heap_.empty(); }

  /// Inserts `node` with key f, or moves it to key f if it is already in.
  void push(double f, int node) {
    int i = slot_[node];
    if (i < 0) {
      i = static_cast<int>(heap_.size());
      heap_.push_back({f, node});
      slot_[node] = i;
    } else {
      heap_[i].f = f;
    }
    down(up(i));
  }

  /// Removes and returns the least (f, node).
  std::pair<double, int> pop() {
    const Item top = heap_.front();
    slot_[top.node] = -1;
    const Item last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      slot_[last.node] = 0;
      down(0);
    }
    return {top.f, top.node};
  }

 private:
  struct Item {
    double f;
    int node;
  };
  static bool less(const Item& a, const Item& b) { return a.f < b.f || (a.f == b.f && a.node < b.node); }

  void place(int i, const Item& item) {
    heap_[i] = item;
    slot_[item.node] = i;
  }
  int up(int i) {
    const Item item = heap_[i];
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!less(item, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, item);
    return i;
  }
  void down(int i) {
    const Item item = heap_[i];
    const int n = static_cast<int>(heap_.size());
    for (;;) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && less(heap_[child + 1], heap_[child])) ++child;
      if (!less(heap_[child], item)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, item);
  }

  std::vector<Item> heap_;
  std::vector<int> slot_;  // per node: its index in heap_, or -1
};

}  // namespace tmprl::planning
