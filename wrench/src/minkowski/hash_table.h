#pragma once

// Open-addressing hash tables that keep their memory when cleared, for the
// walk's facets, ridges and summand faces.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace actpoly::internal::minkowski {

/**
 * Numbered entries by hash, in open addressing: linear probing from the
 * hash's top bits, at most half full, so that adding an entry allocates only
 * when the table grows. The storage of InternTable and of the walk's ridge
 * table.
 */
class HashSlots {
 public:
  void Put(std::uint64_t h, int id) {
    entries_.push_back({h, id});
    if (2 * entries_.size() > slots_.size()) {
      Grow();
    } else {
      Place(entries_.back());
    }
  }

  /** Calls visit(id) for each entry hashed h (and only those), from h's home
   * slot to the first free one, until visit returns true. */
  template <typename Visit>
  void Probe(std::uint64_t h, const Visit& visit) const {
    if (slots_.empty()) return;
    for (size_t s = static_cast<size_t>(h >> shift_); slots_[s].id >= 0; s = (s + 1) & (slots_.size() - 1)) {
      if (slots_[s].hash == h && visit(slots_[s].id)) return;
    }
  }

  /** Forgets every entry and keeps the memory, in time proportional to the
   * number of entries: each entry's slot is found from its home slot (slots
   * freed before it may lie on the way). */
  void Clear() {
    const size_t mask = slots_.size() - 1;
    for (const Slot& entry : entries_) {
      size_t s = static_cast<size_t>(entry.hash >> shift_);
      while (slots_[s].hash != entry.hash || slots_[s].id != entry.id) s = (s + 1) & mask;
      slots_[s].id = -1;
    }
    entries_.clear();
  }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    int id = -1;
  };

  void Place(const Slot& entry) {
    size_t s = static_cast<size_t>(entry.hash >> shift_);
    while (slots_[s].id >= 0) s = (s + 1) & (slots_.size() - 1);
    slots_[s] = entry;
  }

  void Grow() {
    const size_t size = std::max<size_t>(64, 2 * slots_.size());
    shift_ = 64 - std::countr_zero(size);
    slots_.assign(size, Slot{});
    for (const Slot& entry : entries_) Place(entry);
  }

  std::vector<Slot> slots_, entries_;
  int shift_ = 64;
};

/** Numbers distinct keys 0, 1, 2, … in the order they are first inserted. */
template <typename Key, typename Hash>
class InternTable {
 public:
  /** The key's number, and whether it is new. */
  std::pair<int, bool> Insert(const Key& key) {
    const std::uint64_t h = Hash{}(key);
    if (const int id = Find(key, h); id >= 0) return {id, false};
    slots_.Put(h, static_cast<int>(keys_.size()));
    keys_.push_back(key);
    return {static_cast<int>(keys_.size()) - 1, true};
  }

  /** The key's number, or −1. */
  int Find(const Key& key) const { return Find(key, Hash{}(key)); }

  const Key& key(int id) const { return keys_[id]; }
  int size() const { return static_cast<int>(keys_.size()); }

  /** Forgets every key and keeps the memory. */
  void Clear() {
    slots_.Clear();
    keys_.clear();
  }

 private:
  int Find(const Key& key, std::uint64_t h) const {
    int found = -1;
    slots_.Probe(h, [&](int id) {
      if (!(keys_[id] == key)) return false;
      found = id;
      return true;
    });
    return found;
  }

  std::vector<Key> keys_;
  HashSlots slots_;
};

}  // namespace actpoly::internal::minkowski
