/* -*- c++ -*- ----------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: candidate feature pairs kept from step to step, with the motion
   account that says when a pair's list no longer holds.

   Each atom (local or ghost) has an orientation q0 it is counted from: the
   points of its core have turned by at most turned = 2 r |q - q0| since (r its
   farthest vertex: a rotation by an angle a moves a point at r by
   2 r sin(a/2) <= 2 r |q - q0|, taking the sign of q0 nearer q; q0 is kept
   in floats: any fixed q0 bounds the turn between two poses by the triangle
   inequality, be it a pose's orientation or not). When turned passes a quarter
   of the margin, q0 becomes the orientation now and turned is added to the
   atom's spent turn. A pair's list keeps the pair's separation x_i - x_j and
   its base: both atoms' spent turns less turned_i + turned_j when it was made.
   It holds while the change of the separation, plus both turns now, plus both
   spent turns now, less the base, stays within the margin: by the triangle
   inequality through the q0s in between, the candidates' distances have then
   changed by less than the margin. (A renewed q0 leaves the lists made before
   it valid, with the same bound; those made after start from it. Making an
   atom's lists again at each renewal made a third more lists in the octahedra
   drum, and renewing at half the margin 7 times as many.) The spent turns start
   from 0 at each neighbor list build, the bases of the lists carried taking
   off what their atoms had spent: the bases stay within a margin of 0, where
   floats hold them finely.

   At each neighbor list build the atoms' and pairs' indices change: the
   orientations and the lists of pairs that are still listed the same way round
   (the same atoms i and j) are carried over to their new indices by atom ID, the
   rest is listed afresh (and so are lists that no longer hold). Each run's setup
   starts with nothing.

   Layout: per pair of the neighbor list an int, the place of its list among
   16-bit words (-1: none yet); there an 18-byte header (the base, j's index,
   the separation in steps of reach / 32767, reach bounding the separation of
   any pair listed, the count of candidates and the room for them) and the
   candidates. (The steps' rounding, at most 2.6e-5 of reach, is counted in
   the base; the margin, a tenth of the neighbor skin by default, is far
   larger.) The words lie in blocks of 64k that are never given back nor
   moved (one growing array, reallocated, held twice the memory in freed
   copies); a list lies in one block. A list made again takes its old place when
   the room suffices; words no candidate uses (lists gone, room left by shorter
   lists) are squeezed out at a neighbor list build when they pass an eighth of
   those in use. (Rooms kept at their largest held twice the candidates once a
   settled bed, with 20 candidates a list, began to flow with 7.)
------------------------------------------------------------------------- */

#ifndef LMP_EXADEM_CANDIDATE_CACHE_H
#define LMP_EXADEM_CANDIDATE_CACHE_H

#include "exadem_feature_candidates.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <cstring>
#include <vector>

namespace ExaDEM {

class CandidateCache {
 public:
  // At a neighbor list build (carry) or a run's setup (!carry): the atoms' orientations
  // and the pairs' lists carried over by atom ID from the last list (all fresh without
  // carry). The pairs: those of the neighbor list (inum, ilist, numneigh, firstneigh,
  // the neighbor indices masked by mask), index first_pair(ii) + jj from now on; reach:
  // the farthest a pair asked for may be apart (the neighbor cutoff).
  template <class Tag>
  void open(double margin_in, double reach, bool carry, int nall, const Tag *tag, double **quat,
            int inum, const int *ilist, const int *numneigh, int *const *firstneigh, int mask)
  {
    margin = margin_in;
    const double unit_in = std::max(reach, 1e-300) / SEP_STEPS;
    carry = carry && unit_in == unit;    // (the separations kept are in the old steps)
    unit = unit_in;
    index_by_tag(carry);
    // (this build's arrays made anew, those of the last one given back at the end: the
    // memory between builds holds one build's)
    q0_last.swap(q0);
    spent_last.swap(spent);
    pairs_last.swap(pairs_of);
    npairs_last.swap(npairs_of);
    place_last.swap(place);

    q0.resize(4 * (size_t) nall);
    turned.assign(nall, 0.0);
    spent.resize(nall);
    carried_atom.assign(nall, 0);
    pairs_of.assign(nall, -1);
    npairs_of.assign(nall, 0);
    for (int i = 0; i < nall; i++) {
      const int o = last_index(tag[i]);
      for (int k = 0; k < 4; k++) q0[4 * (size_t) i + k] = o >= 0 ? q0_last[4 * (size_t) o + k] : (float) quat[i][k];
      spent[i] = 0.0;
      carried_atom[i] = o >= 0;
    }
    first.resize(inum + 1);
    first[0] = 0;
    for (int ii = 0; ii < inum; ii++) {
      first[ii + 1] = first[ii] + numneigh[ilist[ii]];
      pairs_of[ilist[ii]] = first[ii];
      npairs_of[ilist[ii]] = numneigh[ilist[ii]];
    }
    place.assign(first[inum], -1);
    if (!carry) used = 0;
    // a list carried stays where it is; its header takes the new index of j, and its
    // base the spent turns that start afresh
    size_t live = 0;
    for (int ii = 0; carry && ii < inum; ii++) {
      const int i = ilist[ii];
      const int o = last_index(tag[i]);
      if (o < 0 || pairs_last[o] < 0) continue;
      const int from = pairs_last[o], to = from + npairs_last[o];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int j = firstneigh[i][jj] & mask;
        if (!carried_atom[j]) continue;    // (counted afresh: no list made before holds)
        for (int q = from; q < to; q++) {
          if (place_last[q] < 0) continue;
          Head h = head_at(place_last[q]);
          if (tags[h.j] != (long long) tag[j]) continue;
          h.base = rounded_down((double) h.base - spent_last[o] - spent_last[h.j]);
          if (h.base >= -margin) {    // (else it holds no longer)
            place[first[ii] + jj] = place_last[q];
            h.j = j;
            set_head(place_last[q], h);
            live += HEADER + candidates(h);
            carried++;
          }
          place_last[q] = -1;    // (taken: two images of j next to i share no list)
          break;
        }
      }
    }
    tags.assign(tag, tag + nall);
    if (used > live + live / 8 + squeeze_slack) compact();
    std::vector<float>().swap(q0_last);
    std::vector<double>().swap(spent_last);
    std::vector<int>().swap(pairs_last);
    std::vector<int>().swap(npairs_last);
    std::vector<int>().swap(place_last);
    std::vector<TagAt>().swap(by_tag);
  }

  int first_pair(int ii) const { return first[ii]; }
  int atoms() const { return (int) tags.size(); }

  // once per step before the pairs: each atom's turn; one beyond a quarter of the
  // margin is counted afresh. core_radius: per atom type, times the atom's scale
  // (null: 1).
  void account(int nall, double **quat, const int *type, const double *core_radius,
               const double *scale = nullptr)
  {
    for (int i = 0; i < nall; i++) account_atom(i, quat, type, core_radius, scale);
  }
  // (atom i's part of it: threads may take different atoms at once)
  void account_atom(int i, double **quat, const int *type, const double *core_radius,
                    const double *scale)
  {
    const double reach = core_radius[type[i]] * (scale ? scale[i] : 1.0);
    const double *q = quat[i];
    float *q0i = &q0[4 * (size_t) i];
    double minus = 0.0, plus = 0.0;
    for (int k = 0; k < 4; k++) {
      minus += (q[k] - q0i[k]) * (q[k] - q0i[k]);
      plus += (q[k] + q0i[k]) * (q[k] + q0i[k]);
    }
    turned[i] = 2.0 * reach * std::sqrt(minus < plus ? minus : plus);
    if (turned[i] > 0.25 * margin) {
      const double before = turned[i];
      for (int k = 0; k < 4; k++) q0i[k] = (float) q[k];
      turned[i] = 2.0 * reach * distance_to(q, q0i);    // (the floats' rounding)
      spent[i] += before + turned[i];    // (the old q0 to the new one, at most)
    }
  }

  // pair p's candidates (count of them; -1: the pair is to be tested in full), listed
  // again by list_pair(out), into scratch, when they no longer hold. sep: x_i - x_j.
  // Threads may ask for different pairs at once (after reserve_for_threads()).
  template <class List>
  const FeatureCandidate *of_pair(int p, int i, int j, Vec3 sep, List &&list_pair, int &count,
                                  std::vector<FeatureCandidate> &scratch)
  {
    const double turn = turned[i] + turned[j];
    int at = place[p];
    Head h;
    bool holds = at >= 0;
    if (holds) {
      h = head_at(at);
      const Vec3 d = sep - listed_sep(h);
      holds = std::sqrt(dot(d, d)) + turn + spent[i] + spent[j] - h.base <= margin;
    }
    if (!holds) {
      scratch.clear();
      const int n = list_pair([&](FeatureCandidate c) { scratch.push_back(c); });
      // in the list's old place if it has room, else at the end (the old place is
      // left to the next squeeze)
      if (at < 0 || (int) scratch.size() > h.room) {
        std::lock_guard<std::mutex> taking(taker);
        at = place[p] = take(HEADER + (int) scratch.size());
        h.room = (unsigned short) scratch.size();
      }
      // the separation in steps, their rounding counted in
      const double to_steps[3] = {sep.x / unit, sep.y / unit, sep.z / unit};
      for (int k = 0; k < 3; k++)
        h.sep[k] = (short) std::lround(std::min(std::max(to_steps[k], -SEP_STEPS), SEP_STEPS));
      const Vec3 d = sep - listed_sep(h);
      h.base = rounded_down(spent[i] + spent[j] - (turn + std::sqrt(dot(d, d))));
      h.j = j;
      h.count = n < 0 ? FULL : (unsigned short) n;
      set_head(at, h);
      std::copy(scratch.begin(), scratch.end(), word(at) + HEADER);
      listed++;
    }
    count = h.count == FULL ? -1 : h.count;
    return word(at) + HEADER;
  }

  double memory_usage() const
  {
    return (double) (q0.capacity() + q0_last.capacity()) * sizeof(float) +
        (double) turned.capacity() * sizeof(double) +
        (double) tags.capacity() * sizeof(long long) +
        (double) (spent.capacity() + spent_last.capacity()) * sizeof(double) +
        (double) carried_atom.capacity() +
        (double) (pairs_of.capacity() + npairs_of.capacity() + first.capacity() +
                  pairs_last.capacity() + npairs_last.capacity() +
                  place.capacity() + place_last.capacity()) * sizeof(int) +
        (double) by_tag.capacity() * sizeof(TagAt) +
        (double) (blocks.size() * (size_t) BLOCK) * sizeof(FeatureCandidate) +
        (double) blocks.capacity() * sizeof(blocks[0]);
  }

  // Room for every block a list can lie in (an int addresses its words), so that
  // blocks taken by one thread never move those another reads.
  void reserve_for_threads() { blocks.reserve(((size_t) 1 << 31) >> BLOCK_BITS); }

  std::atomic<long long> listed{0};    // pair lists made
  long long carried = 0;    // pair lists made, carried over a neighbor list build
  long long squeezed = 0;               // compactions
  size_t squeeze_slack = 1 << 16;       // words beyond an eighth unused before one (a block)

 private:
  // (packed, and copied whole: a header put together field by field and then copied
  // whole stalled the load of the copy, 4% of the settled octahedra bed's time)
  struct __attribute__((packed)) Head {
    float base;              // spent turns less both turns and the separation's rounding then
    int j;                   // j's index
    short sep[3];            // x_i - x_j when listed, in steps of unit
    unsigned short count;    // candidates (FULL: the pair is tested in full)
    unsigned short room;     // candidates its place holds
  };
  static int candidates(const Head &h) { return h.count == FULL ? 0 : h.count; }
  static_assert(sizeof(Head) == 18, "a list's header is 18 bytes");
  static constexpr int HEADER = sizeof(Head) / sizeof(FeatureCandidate);
  static constexpr double SEP_STEPS = 32767.0;
  double unit = 0.0;    // the separation's step
  Vec3 listed_sep(const Head &h) const { return {h.sep[0] * unit, h.sep[1] * unit, h.sep[2] * unit}; }
  static constexpr int BLOCK_BITS = 16, BLOCK = 1 << BLOCK_BITS;
  static constexpr unsigned short FULL = 0xFFFF;
  struct TagAt {
    long long tag;
    int at;    // the atom's index in the last build (-1: none to carry from)
  };

  double margin = 0.0;
  // per atom: ID, q0 (4), turn since q0, turns spent before q0, first pair and count
  // of pairs (as atom i; -1 and 0: none)
  std::vector<long long> tags;
  std::vector<float> q0;
  std::vector<double> turned;
  std::vector<double> spent;
  std::vector<char> carried_atom;    // whether its state came from the last build
  std::vector<int> pairs_of, npairs_of;
  std::vector<int> first;    // per listed atom ii: its first pair
  std::vector<int> place;    // per pair: its list (block << BLOCK_BITS | offset; -1: none)
  std::vector<std::vector<FeatureCandidate>> blocks;
  size_t used = 0;           // words taken: blocks before the last one whole, and its start
  std::mutex taker;          // (of used and blocks, while threads list pairs)
  // the last build's arrays, while the new ones are made
  std::vector<float> q0_last;
  std::vector<double> spent_last;
  std::vector<int> pairs_last, npairs_last, place_last;
  std::vector<TagAt> by_tag;    // the last build's atoms by ID

  Head head_at(int at) const
  {
    Head h;
    std::memcpy(&h, word(at), sizeof h);
    return h;
  }
  void set_head(int at, const Head &h) { std::memcpy(word(at), &h, sizeof h); }

  FeatureCandidate *word(int at) { return blocks[at >> BLOCK_BITS].data() + (at & (BLOCK - 1)); }
  const FeatureCandidate *word(int at) const
  {
    return blocks[at >> BLOCK_BITS].data() + (at & (BLOCK - 1));
  }
  // n words after those taken, in the next block when the last has no room for them
  int take(int n)
  {
    size_t at = used;
    if ((at & (BLOCK - 1)) + n > BLOCK) at = (at | (BLOCK - 1)) + 1;
    used = at + n;
    while (blocks.size() <= (used - 1) >> BLOCK_BITS) blocks.emplace_back(BLOCK);
    return (int) at;
  }

  static double distance_to(const double *q, const float *q0)
  {
    double minus = 0.0, plus = 0.0;
    for (int k = 0; k < 4; k++) {
      minus += (q[k] - q0[k]) * (q[k] - q0[k]);
      plus += (q[k] + q0[k]) * (q[k] + q0[k]);
    }
    return std::sqrt(minus < plus ? minus : plus);
  }

  // The last build's atoms by ID, those with pairs (the atoms i) ahead of their images.
  // The images of one ID take its q0 by ID when they appear and turn alike, so they
  // agree; should they not (q0 and spent turn), the ID carries nothing (-1): a list
  // holds only against the turns it was made with.
  void index_by_tag(bool carry)
  {
    by_tag.clear();
    for (size_t o = 0; carry && o < tags.size(); o++) by_tag.push_back({tags[o], (int) o});
    std::sort(by_tag.begin(), by_tag.end(), [&](const TagAt &a, const TagAt &b) {
      return a.tag != b.tag ? a.tag < b.tag : (pairs_of[a.at] >= 0) > (pairs_of[b.at] >= 0);
    });
    size_t kept = 0;
    for (size_t k = 0; k < by_tag.size(); k++) {
      if (kept > 0 && by_tag[kept - 1].tag == by_tag[k].tag) {
        int &o = by_tag[kept - 1].at;
        if (o >= 0 && (spent[o] != spent[by_tag[k].at] ||
                       std::memcmp(&q0[4 * (size_t) o], &q0[4 * (size_t) by_tag[k].at], 4 * sizeof(float))))
          o = -1;
      } else {
        by_tag[kept++] = by_tag[k];
      }
    }
    by_tag.resize(kept);
  }
  int last_index(long long tag) const
  {
    const auto k = std::lower_bound(by_tag.begin(), by_tag.end(), tag,
                                    [](const TagAt &a, long long t) { return a.tag < t; });
    return k != by_tag.end() && k->tag == tag ? k->at : -1;
  }

  // the lists moved down over the words no candidate uses, in their order, with room
  // for their candidates only (a list lands no later than it was: the places are
  // filled by the same rule, over fewer words)
  void compact()
  {
    squeezed++;
    std::vector<int> &order = place_last;    // (free once the lists are carried)
    order.clear();
    for (size_t p = 0; p < place.size(); p++)
      if (place[p] >= 0) order.push_back((int) p);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return place[a] < place[b]; });
    used = 0;
    for (int p : order) {
      Head h = head_at(place[p]);
      h.room = (unsigned short) candidates(h);
      const int to = take(HEADER + h.room);
      const FeatureCandidate *from = word(place[p]);
      std::copy(from + HEADER, from + HEADER + h.room, word(to) + HEADER);    // (to <= from: forward copy)
      set_head(to, h);
      place[p] = to;
    }
  }

  static float rounded_down(double m)
  {
    const float f = (float) m;
    return (double) f <= m ? f : std::nextafter(f, -INFINITY);
  }
};

}    // namespace ExaDEM

#endif
