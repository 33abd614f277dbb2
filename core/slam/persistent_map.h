#pragma once
// An immutable ordered map with structural sharing (a persistent treap with path copying), the
// landmark store of FastSLAM (Montemerlo et al.'s log(N) FastSLAM, cited by the paper, section
// 4): copying a map is O(1) (it shares the root), and insert / assign / erase copy only the
// O(log n) nodes on the path to the key, so resampling never copies whole maps and a particle's
// update costs O(log landmarks).
//
// Thread-safety: a map value is not synchronised, but nodes are never mutated once built, so
// different threads may read maps that share nodes while another thread builds new versions
// (shared_ptr reference counts are atomic).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <unordered_set>
#include <utility>
#include <vector>

namespace parkmap {

// K: totally ordered with operator<, and `uint64_t treap_priority(const K&)` found by ADL (a
// deterministic hash, so the tree shape and hence every run are reproducible). V: copyable.
template <class K, class V>
class PersistentMap {
  struct Node;
  using NodePtr = std::shared_ptr<const Node>;
  struct Node {
    K key;
    uint64_t priority;
    V value;
    NodePtr left, right;
  };

 public:
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  // The value at `key`, or nullptr. The pointer stays valid while any map shares the node.
  const V* find(const K& key) const {
    const Node* n = root_.get();
    while (n) {
      if (key < n->key) {
        n = n->left.get();
      } else if (n->key < key) {
        n = n->right.get();
      } else {
        return &n->value;
      }
    }
    return nullptr;
  }

  // Inserts or replaces the value at `key`.
  void assign(const K& key, V value) {
    if (find(key)) {
      root_ = replace_rec(root_, key, std::move(value));
    } else {
      root_ = insert_rec(root_, key, treap_priority(key), std::move(value));
      ++size_;
    }
  }

  // Removes `key`; returns whether it was present.
  bool erase(const K& key) {
    if (!find(key)) return false;
    root_ = erase_rec(root_, key);
    --size_;
    return true;
  }

  // Calls f(key, value) for every entry in key order.
  template <class F>
  void for_each(F&& f) const {
    walk(root_.get(), f);
  }

  // Calls f(key, value) for every entry with lo <= key <= hi, in key order; O(log n + hits).
  template <class F>
  void for_each_in(const K& lo, const K& hi, F&& f) const {
    walk_range(root_.get(), lo, hi, f);
  }

  // Whether both maps are the same version (O(1)); used by tests and to share work.
  bool same_version(const PersistentMap& o) const { return root_ == o.root_; }
  // Identity of the version, e.g. to group particles whose maps are identical.
  const void* version_id() const { return root_.get(); }

  // Longest root-to-leaf path (expected O(log n) for a treap); O(n), for tests and reports.
  size_t height() const { return height_rec(root_.get()); }

  // Number of distinct nodes held by all `maps` together: how much memory the versions really
  // take (n each if nothing were shared). O(total nodes), for tests and reports.
  static size_t distinct_nodes(const std::vector<const PersistentMap*>& maps) {
    std::unordered_set<const Node*> seen;
    std::vector<const Node*> stack;
    for (const PersistentMap* m : maps) {
      if (m->root_) stack.push_back(m->root_.get());
      while (!stack.empty()) {
        const Node* n = stack.back();
        stack.pop_back();
        if (!seen.insert(n).second) continue;  // a shared subtree is counted once
        if (n->left) stack.push_back(n->left.get());
        if (n->right) stack.push_back(n->right.get());
      }
    }
    return seen.size();
  }

 private:
  static NodePtr make(const K& key, uint64_t prio, V value, NodePtr l, NodePtr r) {
    return std::make_shared<const Node>(
        Node{key, prio, std::move(value), std::move(l), std::move(r)});
  }

  // Splits `t` into keys < key and keys > key (key itself is known to be absent).
  static std::pair<NodePtr, NodePtr> split(const NodePtr& t, const K& key) {
    if (!t) return {nullptr, nullptr};
    if (t->key < key) {
      auto [l, r] = split(t->right, key);
      return {make(t->key, t->priority, t->value, t->left, std::move(l)), std::move(r)};
    }
    auto [l, r] = split(t->left, key);
    return {std::move(l), make(t->key, t->priority, t->value, std::move(r), t->right)};
  }

  // Joins two treaps whose keys are all ordered a < b.
  static NodePtr merge(const NodePtr& a, const NodePtr& b) {
    if (!a) return b;
    if (!b) return a;
    if (a->priority > b->priority)
      return make(a->key, a->priority, a->value, a->left, merge(a->right, b));
    return make(b->key, b->priority, b->value, merge(a, b->left), b->right);
  }

  // Copies the path to the present `key` and replaces its value (the shape is unchanged).
  static NodePtr replace_rec(const NodePtr& t, const K& key, V&& value) {
    if (key < t->key) {
      return make(t->key, t->priority, t->value, replace_rec(t->left, key, std::move(value)),
                  t->right);
    }
    if (t->key < key) {
      return make(t->key, t->priority, t->value, t->left,
                  replace_rec(t->right, key, std::move(value)));
    }
    return make(t->key, t->priority, std::move(value), t->left, t->right);
  }

  // Inserts the absent `key`: it goes down while its priority is below the nodes' (heap order)
  // and, where it is higher, becomes the root of that subtree split around it.
  static NodePtr insert_rec(const NodePtr& t, const K& key, uint64_t prio, V&& value) {
    if (!t) return make(key, prio, std::move(value), nullptr, nullptr);
    if (prio > t->priority) {
      auto [l, r] = split(t, key);
      return make(key, prio, std::move(value), std::move(l), std::move(r));
    }
    if (key < t->key) {
      return make(t->key, t->priority, t->value, insert_rec(t->left, key, prio, std::move(value)),
                  t->right);
    }
    return make(t->key, t->priority, t->value, t->left,
                insert_rec(t->right, key, prio, std::move(value)));
  }

  static NodePtr erase_rec(const NodePtr& t, const K& key) {
    if (key < t->key) return make(t->key, t->priority, t->value, erase_rec(t->left, key), t->right);
    if (t->key < key) return make(t->key, t->priority, t->value, t->left, erase_rec(t->right, key));
    return merge(t->left, t->right);
  }

  static size_t height_rec(const Node* n) {
    return n ? 1 + std::max(height_rec(n->left.get()), height_rec(n->right.get())) : 0;
  }

  template <class F>
  static void walk(const Node* n, F& f) {
    while (n) {
      walk(n->left.get(), f);
      f(n->key, n->value);
      n = n->right.get();
    }
  }

  template <class F>
  static void walk_range(const Node* n, const K& lo, const K& hi, F& f) {
    while (n) {
      if (n->key < lo) {
        n = n->right.get();
      } else if (hi < n->key) {
        n = n->left.get();
      } else {
        walk_range(n->left.get(), lo, hi, f);
        f(n->key, n->value);
        n = n->right.get();
      }
    }
  }

  NodePtr root_;
  size_t size_ = 0;
};

}  // namespace parkmap
