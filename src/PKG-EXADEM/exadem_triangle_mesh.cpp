/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: a triangle mesh as a wall surface
------------------------------------------------------------------------- */

#include "exadem_triangle_mesh.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <unordered_map>

using namespace ExaDEM;

namespace {

double length(Vec3 a) { return std::sqrt(dot(a, a)); }

// Corners are welded when their coordinates are equal, bit for bit (the writers of
// STL files repeat a shared corner's numbers).
struct CoordinateHash {
  size_t operator()(const Vec3 &v) const
  {
    uint64_t h = 1469598103934665603ULL;
    const double c[3] = {v.x + 0.0, v.y + 0.0, v.z + 0.0};    // (-0 and 0 alike)
    for (double x : c) {
      uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 1099511628211ULL;
    }
    return (size_t) (h ^ (h >> 29));
  }
};
struct CoordinateEqual {
  bool operator()(const Vec3 &a, const Vec3 &b) const { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

// The per-key lists of pairs (key, value) as offsets start[key] into values.
void to_lists(int nkeys, const std::vector<std::pair<int, int>> &pairs, std::vector<int> &start,
              std::vector<int> &values)
{
  start.assign(nkeys + 1, 0);
  for (const auto &p : pairs) start[p.first + 1]++;
  for (int k = 0; k < nkeys; k++) start[k + 1] += start[k];
  values.resize(pairs.size());
  std::vector<int> at(start.begin(), start.end() - 1);
  for (const auto &p : pairs) values[at[p.first]++] = p.second;
}

}    // namespace

void TriangleMesh::build(const std::vector<double> &xyz, double smooth_angle)
{
  const int nfile = (int) (xyz.size() / 9);
  std::unordered_map<Vec3, int, CoordinateHash, CoordinateEqual> index_of;
  vertex.clear();
  corners.clear();
  normal.clear();
  extent.clear();
  file_index.clear();
  dropped = 0;
  longest = 0.0;
  for (int t = 0; t < nfile; t++) {
    const double *c = &xyz[9 * t];
    const Vec3 a = {c[0], c[1], c[2]}, b = {c[3], c[4], c[5]}, d = {c[6], c[7], c[8]};
    const Vec3 area = cross(b - a, d - a);
    const double side = std::max({length(b - a), length(d - b), length(a - d)});
    // zero area, to round-off of its longest side
    if (!(length(area) > 1e-12 * side * side)) {
      dropped++;
      continue;
    }
    for (const Vec3 &p : {a, b, d}) {
      const auto it = index_of.emplace(p, (int) vertex.size());
      if (it.second) vertex.push_back(p);
      corners.push_back(it.first->second);
    }
    // (divided, not multiplied by the inverse: a normal along an axis comes out exact)
    const double size = length(area);
    normal.push_back({area.x / size, area.y / size, area.z / size});
    extent.push_back(side);
    file_index.push_back(t);
    longest = std::max(longest, side);
  }
  const int nt = ntri();

  // edges: a pair of vertices; the triangles around each edge and each vertex
  std::unordered_map<uint64_t, int> edge_of;
  side_edge.assign(3 * nt, -1);
  edge_ends.clear();
  std::vector<std::pair<int, int>> edge_pairs, vertex_pairs;
  for (int t = 0; t < nt; t++)
    for (int k = 0; k < 3; k++) {
      const int v = corners[3 * t + k], w = corners[3 * t + (k + 1) % 3];
      const uint64_t key = (uint64_t) std::min(v, w) << 32 | (uint64_t) std::max(v, w);
      const auto it = edge_of.emplace(key, (int) edge_of.size());
      if (it.second) {
        edge_ends.push_back(v);
        edge_ends.push_back(w);
      }
      side_edge[3 * t + k] = it.first->second;
      edge_pairs.emplace_back(it.first->second, t);
      vertex_pairs.emplace_back(v, t);
    }
  to_lists((int) edge_of.size(), edge_pairs, edge_start, edge_tri);
  to_lists(nvertices(), vertex_pairs, vertex_start, vertex_tri);

  // smooth sides: an edge of two triangles whose planes meet at less than smooth_angle
  // (their normals compared as if the two were wound alike: a file's winding may
  // differ from one triangle to the next)
  smooth_across.assign(3 * nt, -1);
  flat_edge.assign(nedges(), 0);
  flat_vertex.assign(nvertices(), 1);
  nsmooth = 0;
  const double least_cosine = std::cos(smooth_angle);
  for (int e = 0; e < nedges(); e++) {
    if (edge_start[e + 1] - edge_start[e] != 2) {
      flat_vertex[edge_ends[2 * e]] = flat_vertex[edge_ends[2 * e + 1]] = 0;
      continue;
    }
    const int t = edge_tri[edge_start[e]], u = edge_tri[edge_start[e] + 1];
    int kt = 0, ku = 0;
    while (side_edge[3 * t + kt] != e) kt++;
    while (side_edge[3 * u + ku] != e) ku++;
    // wound alike, the two run along their shared edge in opposite directions
    const bool alike = corners[3 * t + kt] != corners[3 * u + ku];
    const double cosine = (alike ? 1.0 : -1.0) * dot(normal[t], normal[u]);
    flat_edge[e] = cosine >= 1.0 - 1e-12;
    if (!flat_edge[e]) flat_vertex[edge_ends[2 * e]] = flat_vertex[edge_ends[2 * e + 1]] = 0;
    if (!(cosine >= least_cosine)) continue;
    smooth_across[3 * t + kt] = u;
    smooth_across[3 * u + ku] = t;
    nsmooth++;
  }

  lo = hi = vertex.empty() ? Vec3{0, 0, 0} : vertex[0];
  for (const Vec3 &v : vertex) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  bin_start.clear();
  seen.assign(nt, 0);
  slot_of.assign(nt, -1);
}

/* ----------------------------------------------------------------------
   bins: a regular grid over the mesh's bounding box, each triangle listed in
   the bins it meets (whose circumscribed sphere it meets). Cells as wide as
   asked (a query's reach), wider where that would make too many.
------------------------------------------------------------------------- */

void TriangleMesh::bin(double width)
{
  const int nt = ntri();
  if (!(width > 0.0)) {    // (no width asked: the typical triangle's)
    std::vector<double> sizes(extent);
    std::nth_element(sizes.begin(), sizes.begin() + nt / 2, sizes.end());
    width = sizes[nt / 2];
  }
  cell = width;
  // wider cells while there would be too many of them, or too many triangles listed
  // (counting each in every bin of its bounding box, a bound)
  const Vec3 span = hi - lo;
  const double most_cells = 8.0 * nt + 65536.0, most_entries = 64.0 * nt + 1e6;
  while (true) {
    double cells = 1.0;
    const double s[3] = {span.x, span.y, span.z};
    for (int k = 0; k < 3; k++) {
      dims[k] = std::max(1, (int) std::ceil(s[k] / cell));
      cells *= dims[k];
    }
    double entries = 0.0;
    for (int t = 0; t < nt && entries <= most_entries; t++) {
      const Vec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
      entries += (std::ceil((std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x})) / cell) + 1) *
          (std::ceil((std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y})) / cell) + 1) *
          (std::ceil((std::max({a.z, b.z, c.z}) - std::min({a.z, b.z, c.z})) / cell) + 1);
    }
    if (cells <= most_cells && entries <= most_entries) break;
    cell *= 1.25;
  }
  std::vector<std::pair<int, int>> pairs;
  for (int t = 0; t < nt; t++) {
    const Vec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
    int range[6];
    bin_range({std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})},
              {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})},
              range);
    // the bins of the box that the triangle meets (a long slanted triangle's box is
    // mostly empty space, where the queries of many atoms would find it)
    for (int i = range[0]; i <= range[1]; i++)
      for (int j = range[2]; j <= range[3]; j++)
        for (int k = range[4]; k <= range[5]; k++) {
          const Vec3 middle = lo + Vec3{(i + 0.5) * cell, (j + 0.5) * cell, (k + 0.5) * cell};
          const Vec3 d = middle - closest(middle, t).q;
          if (dot(d, d) <= 0.75 * cell * cell * (1.0 + 1e-12))
            pairs.emplace_back((i * dims[1] + j) * dims[2] + k, t);
        }
  }
  to_lists(dims[0] * dims[1] * dims[2], pairs, bin_start, bin_tri);
}

// The bins (lowest and highest index per dimension) that the box a-b meets, clamped
// to the grid.
void TriangleMesh::bin_range(Vec3 a, Vec3 b, int range[6]) const
{
  const double from[3] = {a.x - lo.x, a.y - lo.y, a.z - lo.z};
  const double to[3] = {b.x - lo.x, b.y - lo.y, b.z - lo.z};
  for (int k = 0; k < 3; k++) {
    const double first = std::floor(from[k] / cell), last = std::floor(to[k] / cell);
    range[2 * k] = (int) std::min(std::max(first, 0.0), (double) dims[k] - 1);
    range[2 * k + 1] = (int) std::min(std::max(last, 0.0), (double) dims[k] - 1);
  }
}

void TriangleMesh::triangles_near(Vec3 p, double reach, std::vector<int> &out,
                                  std::vector<double> *distances) const
{
  // a point farther than reach from the bounding box has no triangle near
  const Vec3 a = p - Vec3{reach, reach, reach}, b = p + Vec3{reach, reach, reach};
  if (b.x < lo.x || b.y < lo.y || b.z < lo.z || a.x > hi.x || a.y > hi.y || a.z > hi.z) return;
  if (++mark == 0) {    // (the marks wrapped around)
    std::fill(seen.begin(), seen.end(), 0u);
    mark = 1;
  }
  int range[6];
  bin_range(a, b, range);
  for (int i = range[0]; i <= range[1]; i++)
    for (int j = range[2]; j <= range[3]; j++)
      for (int k = range[4]; k <= range[5]; k++) {
        const int bin = (i * dims[1] + j) * dims[2] + k;
        for (int m = bin_start[bin]; m < bin_start[bin + 1]; m++) {
          const int t = bin_tri[m];
          if (seen[t] == mark) continue;
          seen[t] = mark;
          // (most triangles of a bin near a point have their planes beyond its reach)
          if (std::fabs(dot(p - corner(t, 0), normal[t])) > reach) continue;
          const Vec3 d = p - closest(p, t).q;
          if (!(dot(d, d) <= reach * reach)) continue;
          out.push_back(t);
          if (distances) distances->push_back(std::sqrt(dot(d, d)));
        }
      }
}

double TriangleMesh::distance(Vec3 p, const int *tris, int n) const
{
  double best = INFINITY;
  for (int m = 0; m < n; m++) best = std::min(best, length(p - closest(p, tris[m]).q));
  return best;
}

// (the candidates' scratch as long as the candidates: no query runs out of room)
int TriangleMesh::ball_contacts(Vec3 p, double reach, const int *tris, int n, MeshContact *out,
                                int most) const
{
  found.resize(n);
  order.resize(n);
  patch.resize(n);
  const MeshQueryScratch scratch = {found.data(), patch.data(), order.data(), n, slot_of.data()};
  return mesh_ball_contacts(arrays(), p, reach, tris, n, out, most, scratch);
}

MeshArrays TriangleMesh::arrays() const
{
  return {vertex.data(), normal.data(), corners.data(), side_edge.data(), smooth_across.data(),
          edge_ends.data(), edge_start.data(), edge_tri.data(), vertex_start.data(),
          vertex_tri.data(), extent.data()};
}
