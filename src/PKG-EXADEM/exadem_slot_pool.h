/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: contact values kept per contact, not per possible contact.

   A pool of slots of a fixed number of values, each slot with a key (which
   contact of its owner it is) and the next slot of the same owner. An owner
   (an atom's contacts with a wall, a neighbor pair's contacts in the contact
   history fix) holds the index of its first slot, -1 for none, so an owner
   without contacts costs one int. Freed slots are reused.
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_SLOT_POOL_H
#define LMP_EXADEM_SLOT_POOL_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ExaDEM {

class SlotPool {
 public:
  // Values per slot; set while the pool is empty.
  void set_width(int w) { width = w; }
  double *values(int s) { return vals.data() + (size_t) s * width; }
  const double *values(int s) const { return vals.data() + (size_t) s * width; }
  int key(int s) const { return keys[s]; }
  int next(int s) const { return nexts[s]; }

  // The slot of the chain starting at head with key, or -1.
  int find(int head, int key) const
  {
    for (int s = head; s >= 0; s = nexts[s])
      if (keys[s] == key) return s;
    return -1;
  }

  // A zeroed slot for key at the front of the chain (the values may move: take
  // values() again after it).
  int open(int &head, int key)
  {
    const int s = open_unlinked();
    keys[s] = key;
    nexts[s] = head;
    head = s;
    return s;
  }

  // Slot s out of the chain starting at head, and free.
  void close(int &head, int s)
  {
    int *link = &head;
    while (*link != s) link = &nexts[*link];
    *link = nexts[s];
    free_slots.push_back(s);
  }

  // Every slot of the chain freed; head becomes -1.
  void release(int &head)
  {
    for (int s = head; s >= 0; s = nexts[s]) free_slots.push_back(s);
    head = -1;
  }

  // For owners that keep their chains themselves (the contact history fix, whose
  // contacts carry their keys among their values): a zeroed slot of key 0 in no
  // chain, the link after slot s, a slot that is in no chain any more freed, and
  // every slot freed with the room kept.
  int open_unlinked()
  {
    int s;
    if (!free_slots.empty()) {
      s = free_slots.back();
      free_slots.pop_back();
    } else {
      s = (int) keys.size();
      // a quarter more room at a time, kept when cleared: the pool follows the contact
      // count up without doubling, and reallocating it as the count crept up would
      // leave the freed copies in the heap
      if (keys.size() == keys.capacity()) {
        const size_t room = keys.size() + keys.size() / 4 + 64;
        keys.reserve(room);
        nexts.reserve(room);
        vals.reserve(room * width);
      }
      keys.push_back(0);
      nexts.push_back(-1);
      vals.resize(vals.size() + width);
    }
    std::fill_n(values(s), width, 0.0);
    keys[s] = 0;
    nexts[s] = -1;
    return s;
  }
  int &link(int s) { return nexts[s]; }
  void free_unlinked(int s) { free_slots.push_back(s); }
  void clear()
  {
    vals.clear();
    keys.clear();
    nexts.clear();
    free_slots.clear();
  }

  double memory_usage() const
  {
    return (double) vals.capacity() * sizeof(double) +
        (double) (keys.capacity() + nexts.capacity() + free_slots.capacity()) * sizeof(int);
  }

 private:
  int width = 0;
  std::vector<double> vals;
  std::vector<int> keys, nexts, free_slots;
};

}    // namespace ExaDEM

#endif
