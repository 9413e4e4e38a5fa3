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

   The slots are one array (the sphere pair style reads a slot at the
   array's start plus its offset), grown by realloc: a large array is then
   moved by remapping its pages, where a copy into a new array would hold
   the old and the new at once (at the first step of a packing, when every
   contact is new, that was the peak of the run's memory).
------------------------------------------------------------------------- */


#ifndef LMP_EXADEM_SLOT_POOL_H
#define LMP_EXADEM_SLOT_POOL_H

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace ExaDEM {

class SlotPool {
 public:
  SlotPool() = default;
  SlotPool(const SlotPool &) = delete;
  SlotPool &operator=(const SlotPool &) = delete;
  ~SlotPool() { give_back(); }

  // Values per slot, and whether slots have keys (an owner that keeps its keys among
  // the values needs none: key(), find() and open() are for keyed pools); set while
  // the pool is empty.
  void set_width(int w, bool with_keys = true)
  {
    width = w;
    keyed = with_keys;
  }
  double *values(int s) { return vals + (size_t) s * width; }
  const double *values(int s) const { return vals + (size_t) s * width; }
  int key(int s) const { return keys[s]; }
  int next(int s) const { return nexts[s]; }
  int &link(int s) { return nexts[s]; }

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
    int *at = &head;
    while (*at != s) at = &nexts[*at];
    *at = nexts[s];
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
  // chain, a slot that is in no chain any more freed, and every slot freed with
  // the room kept.
  int open_unlinked()
  {
    int s;
    if (!free_slots.empty()) {
      s = free_slots.back();
      free_slots.pop_back();
    } else {
      // a quarter more room at a time, kept when cleared: the pool follows the contact
      // count up without doubling
      if (used == room) grow(used + used / 4 + 64);
      s = (int) used++;
    }
    std::fill_n(values(s), width, 0.0);
    if (keyed) keys[s] = 0;
    nexts[s] = -1;
    return s;
  }
  void free_unlinked(int s) { free_slots.push_back(s); }
  void clear()
  {
    used = 0;
    free_slots.clear();
  }
  // slots given out so far (free ones among them)
  int size() const { return (int) used; }
  // every slot free but those in use (in_use[s] != 0, for the size() slots)
  void free_all_but(const std::vector<char> &in_use)
  {
    free_slots.clear();
    for (int s = (int) used - 1; s >= 0; s--)
      if (!in_use[s]) free_slots.push_back(s);
  }
  // empty, its memory given back
  void give_back()
  {
    clear();
    std::free(vals);
    std::free(keys);
    std::free(nexts);
    vals = nullptr;
    keys = nexts = nullptr;
    room = 0;
    std::vector<int>().swap(free_slots);
  }

  double memory_usage() const
  {
    return (double) room * (width * sizeof(double) + (keyed ? 2 : 1) * sizeof(int)) +
        (double) free_slots.capacity() * sizeof(int);
  }

 private:
  int width = 0;
  bool keyed = true;
  double *vals = nullptr;
  int *keys = nullptr, *nexts = nullptr;
  size_t used = 0;    // slots given out at least once
  size_t room = 0;    // slots the arrays hold
  std::vector<int> free_slots;

  void grow(size_t n)
  {
    vals = static_cast<double *>(grown(vals, n * width * sizeof(double)));
    if (keyed) keys = static_cast<int *>(grown(keys, n * sizeof(int)));
    nexts = static_cast<int *>(grown(nexts, n * sizeof(int)));
    room = n;
  }
  static void *grown(void *p, size_t bytes)
  {
    void *q = std::realloc(p, bytes ? bytes : 1);
    if (!q) throw std::bad_alloc();
    return q;
  }
};

}    // namespace ExaDEM

#endif
