// Per-ray mailboxes (Amanatides & Woo 1987; Arnaldi et al.): skip a primitive already tested
// by this ray. The hashed mailbox lives on the query's stack, so it is correct with any number
// of threads; a collision only forgets an entry (a repeated test), never skips a new primitive.
#pragma once

#include <algorithm>
#include <cstdint>
#include <iterator>

#include "core/ray.hpp"

namespace cb {

struct NoMailbox {
  static constexpr bool enabled = false;
  bool seen(uint32_t) { return false; }
};

class HashMailbox {
 public:
  static constexpr bool enabled = true;
  HashMailbox() { std::fill(std::begin(slot_), std::end(slot_), kNoPrim); }
  // True when `id` was tested already; records it otherwise.
  bool seen(uint32_t id) {
    uint32_t& s = slot_[id & (kSlots - 1)];
    if (s == id) return true;
    s = id;
    return false;
  }

 private:
  static constexpr uint32_t kSlots = 64;  // direct-mapped; 64 consecutive ids never collide
  uint32_t slot_[kSlots];
};

}  // namespace cb
