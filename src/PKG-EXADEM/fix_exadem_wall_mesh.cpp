/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/wall/mesh
------------------------------------------------------------------------- */

#include "fix_exadem_wall_mesh.h"

#include "exadem_checks.h"
#include "exadem_stl.h"
#include "exadem_wall_contact.h"
#ifndef EXADEM_SPHERES_ONLY
#include "atom_vec_polyhedron.h"
#include "exadem_polyhedron_geometry.h"
#include "exadem_shape.h"
#endif

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "input.h"
#include "math_extra.h"
#include "neighbor.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ExaDEM::Vec3;

namespace {
constexpr int K = FixExaDEMWallMesh::CONTACTS_PER_BALL;
const double NO_HISTORY[16] = {};    // a contact not kept
}    // namespace

FixExaDEMWallMesh::FixExaDEMWallMesh(LAMMPS *lmp, int narg, char **arg) :
    FixExaDEMWall(lmp, narg, arg), mesh_radius(0.0), smooth_degrees(10.0), checksum(0.0), turning(false),
    spin(0.0), next_spin(0.0), started(false), spin_ivar(-1), reach_from_axis(0.0)
{
  double scale = 1.0;
  Vec3 move = {0.0, 0.0, 0.0};
  velocity = next_velocity = listed_shift = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; k++) velocity_ivar[k] = -1;
  double v[3] = {0.0, 0.0, 0.0};
  int iarg = 3;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "file") {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'file' expects a file name", where);
      file = arg[iarg + 1];
      iarg += 2;
    } else if (word == "scale") {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'scale' expects a value", where);
      scale = ExaDEM::finite_number(lmp, where, "scale", arg[iarg + 1]);
      if (!(scale > 0.0)) error->all(FLERR, "{}: scale must be > 0, got {}", where, arg[iarg + 1]);
      iarg += 2;
    } else if (word == "move") {
      move = parse_vec3(narg, arg, iarg);
      iarg += 4;
    } else if (word == "smooth") {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'smooth' expects an angle", where);
      smooth_degrees = ExaDEM::finite_number(lmp, where, "smooth", arg[iarg + 1]);
      if (!(smooth_degrees >= 0.0 && smooth_degrees < 90.0))
        error->all(FLERR, "{}: smooth must be an angle in degrees from 0 to less than 90, got {}",
                   where, arg[iarg + 1]);
      iarg += 2;
    } else if (word == "radius") {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword 'radius' expects a value", where);
      mesh_radius = ExaDEM::finite_number(lmp, where, "radius", arg[iarg + 1]);
      if (!(mesh_radius >= 0.0))
        error->all(FLERR, "{}: radius must be >= 0, got {}", where, arg[iarg + 1]);
      iarg += 2;
    } else if (word == "velocity") {
      if (iarg + 3 >= narg) error->all(FLERR, "{}: keyword 'velocity' expects 3 values", where);
      for (int k = 0; k < 3; k++)
        parse_motion_value("velocity", arg[iarg + 1 + k], v[k], velocity_var[k]);
      iarg += 4;
    } else if (word == "rotate") {
      // rotate axis AX AY AZ point PX PY PZ omega W
      if (iarg + 10 >= narg || strcmp(arg[iarg + 1], "axis") != 0 ||
          strcmp(arg[iarg + 5], "point") != 0 || strcmp(arg[iarg + 9], "omega") != 0)
        error->all(FLERR, "{}: keyword 'rotate' expects: axis AX AY AZ point PX PY PZ omega W", where);
      place.axis = ExaDEM::unit_direction(lmp, where, "rotate axis", parse_vec3(narg, arg, iarg + 1));
      place.pivot = parse_vec3(narg, arg, iarg + 5);
      parse_motion_value("rotate omega", arg[iarg + 10], spin, spin_var);
      turning = true;
      iarg += 11;
    } else {
      const int used = parse_law_keyword(narg, arg, iarg);
      if (used == 0)
        error->all(FLERR, "{}: unknown keyword '{}'; expected file, scale, move, radius, smooth, "
                   "velocity, rotate or a contact-law keyword", where, arg[iarg]);
      iarg += used;
    }
  }
  if (file.empty()) error->all(FLERR, "{}: missing keyword file", where);
  velocity = next_velocity = {v[0], v[1], v[2]};
  next_spin = spin;
  placed_step = update->ntimestep;
  read_mesh(scale, move);

  restart_global = 1;
  array_flag = 1;
  size_array_rows = ntri_all;
  size_array_cols = 3;
  extarray = 1;
  finish_law();
}

// word: a number, or v_name for an equal-style variable evaluated each step
void FixExaDEMWallMesh::parse_motion_value(const char *keyword, const char *word, double &value,
                                           std::string &var)
{
  value = 0.0;
  if (strncmp(word, "v_", 2) == 0)
    var = word + 2;
  else
    value = ExaDEM::finite_number(lmp, where, keyword, word);
}

/* ----------------------------------------------------------------------
   the mesh: read on rank 0, sent to all; scaled, then moved
------------------------------------------------------------------------- */

void FixExaDEMWallMesh::read_mesh(double scale, Vec3 move)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> xyz;
  std::string message;
  if (comm->me == 0) {
    try {
      xyz = ExaDEM::read_stl(file);
    } catch (const ExaDEM::StlError &e) {
      message = e.what();
    }
    if (message.empty() && xyz.size() > (size_t) INT_MAX)
      message = fmt::format("STL file {}: {} triangles, more than one mesh can hold", file,
                            xyz.size() / 9);
  }
  int length = (int) message.size();
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  message.resize(length);
  MPI_Bcast(&message[0], length, MPI_CHAR, 0, world);
  if (length) error->all(FLERR, "{}: {}", where, message);
  int count = (int) xyz.size();
  MPI_Bcast(&count, 1, MPI_INT, 0, world);
  xyz.resize(count);
  MPI_Bcast(xyz.data(), count, MPI_DOUBLE, 0, world);

  const double shift[3] = {move.x, move.y, move.z};
  for (int m = 0; m < count; m++) xyz[m] = scale * xyz[m] + shift[m % 3];
  mesh.build(xyz, smooth_degrees * M_PI / 180.0);
  if (mesh.ntri() == 0)
    error->all(FLERR, "{}: STL file {}: none of its {} triangles has a nonzero area", where, file,
               count / 9);
  if (mesh.degenerate() && comm->me == 0)
    error->warning(FLERR, "{}: STL file {}: {} of its {} triangles have zero area and are left out",
                   where, file, mesh.degenerate(), count / 9);
  checksum = 0.0;
  for (int t = 0; t < mesh.ntri(); t++)
    for (int k = 0; k < 3; k++) {
      const Vec3 c = mesh.corner(t, k);
      checksum += (c.x + 2.0 * c.y + 3.0 * c.z) * (1 + (t + k) % 97);
    }
  ntri_all = mesh.ntri();
  lower_all = mesh.lower();
  upper_all = mesh.upper();
  longest_all = mesh.longest_edge();
  kept_shift = {0.0, 0.0, 0.0};
  const Vec3 lo = lower_all, hi = upper_all;
  for (double x : {lo.x, hi.x})
    for (double y : {lo.y, hi.y})
      for (double z : {lo.z, hi.z}) {
        // (a turn moves a point by the angle times its distance from the axis; the
        // farthest point of the box is one of its corners)
        const Vec3 d = Vec3{x, y, z} - place.pivot;
        const Vec3 off_axis = d - dot(d, place.axis) * place.axis;
        reach_from_axis = std::max(reach_from_axis, std::sqrt(dot(off_axis, off_axis)));
      }
  mesh.bin(0.0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: {} triangles ({} vertices, {} edges, {} of them smooth) from {} in "
                   "{:.3g} s\n", where, mesh.ntri(), mesh.nvertices(), mesh.nedges(),
                   mesh.smooth_edges(), file, seconds);
}

void FixExaDEMWallMesh::init()
{
  FixExaDEMWall::init();
  for (int k = 0; k < 4; k++) {
    const std::string &name = k < 3 ? velocity_var[k] : spin_var;
    int &ivar = k < 3 ? velocity_ivar[k] : spin_ivar;
    if (name.empty()) continue;
    ivar = input->variable->find(name.c_str());
    if (ivar < 0) error->all(FLERR, "{}: variable {} does not exist", where, name);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "{}: variable {} is not equal-style", where, name);
  }
  // bins about as wide as the reach of the largest particle, for its queries
  double widest = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      widest = std::max(widest, avec ? polyhedron_bound(i) : atom->radius[i]);
  bin_cell = 2.0 * (widest + mesh_radius + 1.5 * neighbor->skin);
  mesh.bin(bin_cell);
  listed_build = -1;
}

// (the triangles kept by this rank are chosen before the walls' checks of the setup)
void FixExaDEMWallMesh::setup(int vflag)
{
  keep_near_triangles();
  FixExaDEMWall::setup(vflag);
}

/* ----------------------------------------------------------------------
   motion: a drift moves and turns the mesh with the mean of its velocities at
   the drift's start and end (exact for velocities linear in time)
------------------------------------------------------------------------- */

Vec3 FixExaDEMWallMesh::velocity_now()
{
  double c[3] = {velocity.x, velocity.y, velocity.z};
  for (int k = 0; k < 3; k++)
    if (velocity_ivar[k] >= 0)
      c[k] = ExaDEM::finite_variable(lmp, where, velocity_ivar[k], velocity_var[k]);
  return {c[0], c[1], c[2]};
}

double FixExaDEMWallMesh::spin_now()
{
  return spin_ivar >= 0 ? ExaDEM::finite_variable(lmp, where, spin_ivar, spin_var) : spin;
}

void FixExaDEMWallMesh::move_to(bigint step)
{
  if (!started) {
    velocity = next_velocity = velocity_now();
    spin = next_spin = spin_now();
    started = true;
  }
  if (step == placed_step) return;
  const Vec3 v_end = velocity_now();
  const double w_end = spin_now();
  velocity = 0.5 * (next_velocity + v_end);
  spin = 0.5 * (next_spin + w_end);
  const double span = (double) (step - placed_step) * update->dt;
  place.shift = place.shift + span * velocity;
  if (turning && spin != 0.0) place.turn_to(place.angle + span * spin);
  placed_step = step;
  next_velocity = v_end;
  next_spin = w_end;
}

Vec3 FixExaDEMWallMesh::reference_point() const
{
  if (turning) return place.pivot + place.shift;
  return place.to_space(0.5 * (lower_all + upper_all));
}

// how the mesh stands and moves this step
ExaDEM::MeshMotion FixExaDEMWallMesh::motion() const
{
  return {place, mesh_radius, velocity, turning ? spin * place.axis : Vec3{0.0, 0.0, 0.0},
          update->dt};
}

/* ----------------------------------------------------------------------
   the atoms near the mesh, each with the triangles within its bounding
   sphere's reach grown by 1.5 skins: listed at each neighbor build, when the
   mesh has moved by half a skin since, and at a run's setup (as the other
   walls list theirs)
------------------------------------------------------------------------- */

void FixExaDEMWallMesh::list_near(double in_reach)
{
  const double skin = neighbor->skin;
  near.clear();
  near_start.assign(1, 0);
  near_tri.clear();
  near_distance.clear();
  near_x.clear();
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    const double bound = avec ? polyhedron_bound(i) : atom->radius[i];
    const size_t before = near_tri.size();
    const Vec3 xi = {x[i][0], x[i][1], x[i][2]};
    mesh.triangles_near(place.to_mesh(xi), bound + mesh_radius - std::min(in_reach, 0.0) + 1.5 * skin,
                        near_tri, &near_distance);
    if (near_tri.size() == before && !has_contacts(i)) continue;
    // nearest first, so that each step takes the triangles it can reach as a prefix
    order.resize(near_tri.size() - before);
    for (size_t m = 0; m < order.size(); m++) order[m] = (int) m;
    const double *dist = near_distance.data() + before;
    const int *tri = near_tri.data() + before;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return dist[a] < dist[b] || (dist[a] == dist[b] && tri[a] < tri[b]);
    });
    sorted_tri.resize(order.size());
    sorted_distance.resize(order.size());
    for (size_t m = 0; m < order.size(); m++) {
      sorted_tri[m] = near_tri[before + order[m]];
      sorted_distance[m] = near_distance[before + order[m]];
    }
    std::copy(sorted_tri.begin(), sorted_tri.end(), near_tri.begin() + before);
    std::copy(sorted_distance.begin(), sorted_distance.end(), near_distance.begin() + before);
    near.push_back(i);
    near_start.push_back((int) near_tri.size());
    near_x.push_back(xi);
  }
  listed_build = neighbor->ncalls;
  listed_atoms = atom->nlocal;
  listed_shift = place.shift;
  listed_angle = place.angle;
}

// Whether the listing is out of date (then drift is 0 after list_near()); drift:
// how far a point of the mesh has moved at most since the listing.
bool FixExaDEMWallMesh::listing_stale(double &drift) const
{
  const Vec3 moved = place.shift - listed_shift;
  drift = std::sqrt(dot(moved, moved)) + std::fabs(place.angle - listed_angle) * reach_from_axis;
  return update->setupflag || neighbor->ncalls != listed_build || atom->nlocal != listed_atoms ||
      drift > 0.5 * neighbor->skin;
}

void FixExaDEMWallMesh::clear_triangle_loads()
{
  for (int t : loaded)
    for (int k = 0; k < 3; k++) triangle_load[3 * t + k] = 0.0;
  loaded.clear();
  triangle_load.resize(3 * (size_t) mesh.ntri(), 0.0);
  load_summed = false;
}

void FixExaDEMWallMesh::add_triangle_load(int t, Vec3 f)
{
  double *load = &triangle_load[3 * (size_t) t];
  if (load[0] == 0.0 && load[1] == 0.0 && load[2] == 0.0) loaded.push_back(t);
  load[0] -= f.x;
  load[1] -= f.y;
  load[2] -= f.z;
}

void FixExaDEMWallMesh::evaluate_contacts(bool update_history)
{
  keep_near_triangles();
  clear_triangle_loads();
  const double in_reach = ExaDEM::interaction_overlap(law);
  double drift;
  if (listing_stale(drift)) {
    list_near(in_reach);
    drift = 0.0;
  }
  const ExaDEM::MeshArrays arrays = mesh.arrays();
  const ExaDEM::MeshMotion now = motion();

  const int *mask = atom->mask;
  const Vec3 ref = reference_point();
  for (int k = 0; k < (int) near.size(); k++) {
    const int i = near[k];
    if (!(mask[i] & groupbit)) continue;    // (a dynamic group changes between builds)
    const double r = atom_contacts(k, in_reach, drift);

    // the law for each contact in play
    double mass = 0.0;
    if (avec && law.damping_per_pair) {
      // damping per_pair: a body's contacts with the mesh share its mass (m / n for the
      // n in overlap now or at the last step)
      int in_overlap = 0, flagged = 0;
      for (const BallContact &c : contacts) {
        Vec3 n;
        const ExaDEM::MeshFeatureSurface feature = ExaDEM::mesh_feature_surface(arrays, now, c.at);
        in_overlap += feature.overlap(c.center, r, 0, false, n) > 0.0;
        const double *h = contact_values(i, c.key);
        flagged += h && h[ExaDEM::WALL_FLAG] != 0.0;
      }
      mass = ExaDEM::contact_mass(law, atom->rmass[i], MAX(in_overlap, flagged));
    }
    for (const BallContact &c : contacts) {
      const ExaDEM::MeshFeatureSurface feature = ExaDEM::mesh_feature_surface(arrays, now, c.at);
      Vec3 n;
      const double dn = feature.overlap(c.center, r, 0, false, n);
      const double *h = contact_values(i, c.key);
      if (!ExaDEM::wall_in_play(law, dn, h ? h : NO_HISTORY)) continue;
      const Vec3 f = contact_at(feature, i, c.key, c.center, r, dn, n, update_history, ref, mass);
      double *kept = contact_values(i, c.key);
      if (kept) {
        kept[nhist - 3] = c.at.normal.x;
        kept[nhist - 2] = c.at.normal.y;
        kept[nhist - 1] = c.at.normal.z;
      }
      add_triangle_load(c.at.tri, f);
    }
  }
}

/* ----------------------------------------------------------------------
   the contacts of near atom k now (into contacts): those of its balls (a
   sphere, a polyhedron's vertex balls) and, for a polyhedron, those of its
   edges with the mesh's edges and of the mesh's corners with its faces. Each
   is matched with the contact of the same feature kept from the last step
   whose normal is closest (within 45 degrees: a contact turns by far less in
   a step), or given a new key; kept contacts that found none are dropped
   (their local minimum is gone). Returns the balls' radius (balls holds them).
   drift: how far a point of the mesh has moved at most since the listing.
------------------------------------------------------------------------- */

double FixExaDEMWallMesh::atom_contacts(int k, double in_reach, double drift)
{
  const int i = near[k];
  const double r = contact_balls(i, balls);
  const double reach = r + mesh_radius - std::min(in_reach, 0.0) + 0.5 * neighbor->skin;
  // the triangles within the atom's reach: those that were within it grown by how far
  // the atom and the mesh have moved since the listing (nearest first)
  const Vec3 moved = Vec3{atom->x[i][0], atom->x[i][1], atom->x[i][2]} - near_x[k];
  const double bound =
      (avec ? polyhedron_bound(i) : r) - r + reach + std::sqrt(dot(moved, moved)) + drift;
  const int *tris = near_tri.data() + near_start[k];
  const double *distances = near_distance.data() + near_start[k];
  int ntris = 0;
  while (ntris < near_start[k + 1] - near_start[k] && distances[ntris] < bound) ntris++;
  contact_keys(i, stored_keys);
  contacts.clear();
  keys_taken.clear();
  for (int b = 0; b < (int) balls.size(); b++) {
    ExaDEM::MeshContact found[K];
    const int n = mesh.ball_contacts(place.to_mesh(balls[b]), reach, tris, ntris, found, K);
    for (int c = 0; c < n; c++) {
      const int key = assign_key(i, b, found[c].normal);
      if (key >= 0) contacts.push_back({b, key, found[c], balls[b]});
    }
  }
#ifndef EXADEM_SPHERES_ONLY
  if (avec) body_feature_contacts(i, tris, ntris, r, reach);
#endif
  for (int key : stored_keys) {
    bool matched = false;
    for (int t : keys_taken) matched |= t == key;
    if (!matched) drop_contact(i, key);
  }
  return r;
}

// The key of a contact of atom i's feature b (keys b K to b K + K - 1) with the given
// normal (mesh frame): the kept one it continues, else one neither kept nor given this
// step (-1: K contacts of b kept and matched already).
int FixExaDEMWallMesh::assign_key(int i, int b, Vec3 normal)
{
  auto given = [&](int key) {
    for (int t : keys_taken)
      if (t == key) return true;
    return false;
  };
  int best = -1;
  double closest = std::sqrt(0.5);
  for (int key : stored_keys) {
    if (key / K != b || given(key)) continue;
    const double *h = contact_values(i, key);
    const double cosine = h[nhist - 3] * normal.x + h[nhist - 2] * normal.y + h[nhist - 1] * normal.z;
    if (cosine > closest) {
      closest = cosine;
      best = key;
    }
  }
  for (int j = 0; j < K && best < 0; j++) {
    bool kept = false;
    for (int key : stored_keys) kept |= key == b * K + j;
    if (!kept && !given(b * K + j)) best = b * K + j;
  }
  if (best >= 0) keys_taken.push_back(best);
  return best;
}

#ifndef EXADEM_SPHERES_ONLY
/* ----------------------------------------------------------------------
   polyhedron i's edges against the mesh's edges and the mesh's corners
   against its faces, as between two bodies (exadem_polyhedron_geometry.h): the
   closest points within both edges, or a corner over a face, the direction
   between them in the normal cones of both features (no face of either leads
   towards the other). Flat edges and corners (inside one plane of the mesh)
   have no such direction. Feature keys: after the vertices, the edges, then
   the faces.
------------------------------------------------------------------------- */

void FixExaDEMWallMesh::body_feature_contacts(int i, const int *tris, int ntris, double r, double reach)
{
  const ExaDEM::Shape &sh = *shape_of(i);
  double m[3][3], rot[9];
  MathExtra::quat_to_mat(avec->quat[i], m);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) rot[3 * a + b] = m[a][b];
  const ExaDEM::BodyView body = {balls.data(), nullptr, sh.face_normals.data(), rot,
                                 sh.edge_inward.data(), sh.edges.data(), sh.edge_faces.data(),
                                 sh.face_offsets.empty() ? nullptr : sh.face_offsets.data(),
                                 sh.face_vertices.data(), sh.vertex_edge_offsets.data(),
                                 sh.vertex_edges.data(), sh.nvertices(), sh.nedges(), sh.nfaces(),
                                 r, {atom->x[i][0], atom->x[i][1], atom->x[i][2]},
                                 polyhedron_bound(i)};
  // the mesh's edges and corners that are not flat, of the triangles near
  near_edges.clear();
  near_corners.clear();
  for (int m2 = 0; m2 < ntris; m2++)
    for (int k = 0; k < 3; k++) {
      const int e = mesh.side_edge_of(tris[m2], k), v = mesh.corner_vertex(tris[m2], k);
      if (!mesh.edge_is_flat(e)) near_edges.push_back(e);
      if (!mesh.vertex_is_flat(v)) near_corners.push_back(v);
    }
  for (std::vector<int> *list : {&near_edges, &near_corners}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  const double tol = 1e-9;
  const int nv = body.nv, ne = body.ne;

  for (int e : near_edges) {
    const Vec3 a = place.to_space(mesh.vertex_at(mesh.edge_end(e, 0)));
    const Vec3 b = place.to_space(mesh.vertex_at(mesh.edge_end(e, 1)));
    const ExaDEM::EdgeLine mesh_line = {a, b - a, dot(b - a, b - a)};
    // into each triangle beside the edge, across it
    int nbeside;
    const int *beside = mesh.edge_triangles(e, nbeside);
    for (int pe = 0; pe < ne; pe++) {
      const ExaDEM::EdgeLine body_line = ExaDEM::edge_line(body, pe);
      Vec3 on_body, on_mesh;
      if (!interior_closest_points(body_line, mesh_line, on_body, on_mesh)) continue;
      const Vec3 d = on_body - on_mesh;
      const double dist = std::sqrt(dot(d, d));
      if (!(dist > 0.0 && dist < reach)) continue;
      if (!ExaDEM::in_edge_wedge(body, pe, on_mesh - on_body, tol)) continue;
      bool in_wedge = true;
      for (int s = 0; s < nbeside && in_wedge; s++) {
        const int t = beside[s];
        int c = 0;
        while (mesh.corner_vertex(t, c) == mesh.edge_end(e, 0) ||
               mesh.corner_vertex(t, c) == mesh.edge_end(e, 1))
          c++;
        const Vec3 w = place.to_space(mesh.corner(t, c)) - a;
        const Vec3 into = w - (dot(w, mesh_line.u) / mesh_line.uu) * mesh_line.u;
        in_wedge = dot(d, into) < -tol * dist * std::sqrt(dot(into, into));
      }
      if (!in_wedge) continue;
      ExaDEM::MeshContact c;
      c.q = place.to_mesh(on_mesh);
      c.normal = place.direction_to_mesh((1.0 / dist) * d);
      c.distance = dist;
      c.tri = beside[0];
      c.kind = ExaDEM::MESH_EDGE;
      c.feature = e;
      const int key = assign_key(i, nv + pe, c.normal);
      if (key >= 0) contacts.push_back({nv + pe, key, c, on_body});
    }
  }

  for (int v : near_corners) {
    const Vec3 corner = place.to_space(mesh.vertex_at(v));
    int naround;
    const int *around = mesh.vertex_triangles(v, naround);
    for (int f = 0; f < body.nf; f++) {
      const Vec3 n = ExaDEM::face_normal_of(body, f);
      const int *fv = body.face_vertices + body.face_offsets[f];
      const int nfv = body.face_offsets[f + 1] - body.face_offsets[f];
      const double h = dot(corner - body.vertex[fv[0]], n);
      if (!(h > 0.0 && h < reach)) continue;
      const Vec3 foot = corner - h * n;
      bool inside = true;
      for (int q = 0; q < nfv && inside; q++) {
        const Vec3 p0 = body.vertex[fv[q]], p1 = body.vertex[fv[(q + 1) % nfv]];
        inside = dot(cross(p1 - p0, foot - p0), n) >= 0.0;
      }
      if (!inside) continue;
      // towards the body (-n) no edge of the mesh at the corner leads
      bool in_cone = true;
      for (int s = 0; s < naround && in_cone; s++)
        for (int c = 0; c < 3 && in_cone; c++) {
          if (mesh.corner_vertex(around[s], c) == v) continue;
          const Vec3 u = place.to_space(mesh.corner(around[s], c)) - corner;
          in_cone = dot(n, u) > tol * std::sqrt(dot(u, u));
        }
      if (!in_cone) continue;
      ExaDEM::MeshContact c;
      c.q = place.to_mesh(corner);
      c.normal = place.direction_to_mesh(-n);
      c.distance = h;
      c.tri = around[0];
      c.kind = ExaDEM::MESH_CORNER;
      c.feature = v;
      const int key = assign_key(i, nv + ne + f, c.normal);
      if (key >= 0) contacts.push_back({nv + ne + f, key, c, foot});
    }
  }
}

// The points of segments a and b closest to each other when both are inside the
// segments (not at an end; parallel segments have no single pair).
bool FixExaDEMWallMesh::interior_closest_points(const ExaDEM::EdgeLine &a, const ExaDEM::EdgeLine &b,
                                                Vec3 &pa, Vec3 &pb)
{
  const Vec3 w = a.a - b.a;
  const double uv = dot(a.u, b.u), uw = dot(a.u, w), vw = dot(b.u, w);
  const double det = a.uu * b.uu - uv * uv;
  if (!(det > 1e-12 * a.uu * b.uu)) return false;
  const double s = (uv * vw - b.uu * uw) / det, t = (a.uu * vw - uv * uw) / det;
  if (!(s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)) return false;
  pa = a.a + s * a.u;
  pb = b.a + t * b.u;
  return true;
}

int FixExaDEMWallMesh::keyed_features(const ExaDEM::Shape &sh) const
{
  return sh.nvertices() + sh.nedges() + sh.nfaces();
}
#endif

/* ---------------------------------------------------------------------- */

tagint FixExaDEMWallMesh::atom_behind() const
{
  // a ball whose center is within the mesh's radius of a triangle is inside the wall
  tagint who = 0;
  std::vector<Vec3> mine;
  std::vector<int> tris;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    contact_balls(i, mine);
    for (const Vec3 &b : mine) {
      tris.clear();
      mesh.triangles_near(place.to_mesh(b), mesh_radius, tris);
      if (!tris.empty()) who = MAX(who, atom->tag[i]);
    }
  }
  return who;
}

bool FixExaDEMWallMesh::overlaps(const std::vector<Vec3> &at, double r) const
{
  std::vector<int> tris;
  for (const Vec3 &b : at) {
    mesh.triangles_near(place.to_mesh(b), r + mesh_radius, tris);
    if (!tris.empty()) return true;
  }
  return false;
}

const std::vector<double> &FixExaDEMWallMesh::triangle_loads()
{
  if (!load_summed) {
    // this rank's loads at their places in the whole mesh, then summed
    triangle_load.resize(3 * (size_t) mesh.ntri(), 0.0);
    triangle_load_all.assign(3 * (size_t) ntri_all, 0.0);
    std::vector<double> spread;
    const double *mine = triangle_load.data();
    if (!global_of.empty()) {
      spread.assign(triangle_load_all.size(), 0.0);
      for (int t : loaded)
        for (int k = 0; k < 3; k++) spread[3 * (size_t) global_of[t] + k] = triangle_load[3 * (size_t) t + k];
      mine = spread.data();
    }
    MPI_Allreduce(mine, triangle_load_all.data(), 3 * ntri_all, MPI_DOUBLE, MPI_SUM, world);
    load_summed = true;
  }
  return triangle_load_all;
}

double FixExaDEMWallMesh::compute_array(int row, int col)
{
  return triangle_loads()[3 * (size_t) row + col];
}

void FixExaDEMWallMesh::placed_triangles(std::vector<double> &xyz) const
{
  xyz.resize(9 * (size_t) mesh.ntri());
  for (int t = 0; t < mesh.ntri(); t++)
    for (int k = 0; k < 3; k++) {
      const Vec3 c = place.to_space(mesh.corner(t, k));
      xyz[9 * t + 3 * k] = c.x;
      xyz[9 * t + 3 * k + 1] = c.y;
      xyz[9 * t + 3 * k + 2] = c.z;
    }
}

double FixExaDEMWallMesh::memory_usage()
{
  return FixExaDEMWall::memory_usage() + mesh.memory_usage() +
      (double) (near.capacity() + near_start.capacity() + near_tri.capacity()) * sizeof(int) +
      (double) (triangle_load.capacity() + triangle_load_all.capacity()) * sizeof(double);
}

/* ----------------------------------------------------------------------
   restart: where the mesh stands and how it moves (the fix is given again
   after read_restart, with the same file, and continues from there)
------------------------------------------------------------------------- */

static constexpr double MESH_RESTART_TAG = 20261222.5;
static constexpr int MESH_RESTART_VALUES = 15;

void FixExaDEMWallMesh::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[MESH_RESTART_VALUES] = {
      MESH_RESTART_TAG, (double) ntri_all, checksum, (double) placed_step,
      place.shift.x, place.shift.y, place.shift.z, place.angle,
      velocity.x, velocity.y, velocity.z, next_velocity.x, next_velocity.y, next_velocity.z, spin};
  const int size = (MESH_RESTART_VALUES + 1) * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), MESH_RESTART_VALUES, fp);
  fwrite(&next_spin, sizeof(double), 1, fp);
}

void FixExaDEMWallMesh::restart(char *buf)
{
  const double *list = (const double *) buf;
  if (list[0] != MESH_RESTART_TAG)
    error->all(FLERR, "{}: the restart file's record of this fix is not that of a mesh wall", where);
  for (int k = 1; k <= MESH_RESTART_VALUES; k++)
    if (!std::isfinite(list[k]))
      error->all(FLERR, "{}: the restart file's record of this wall is damaged (value {} is {})",
                 where, k + 1, list[k]);
  if ((int) list[1] != ntri_all ||
      std::fabs(list[2] - checksum) > 1e-12 * (std::fabs(checksum) + 1.0))
    error->all(FLERR, "{}: the restart file's mesh had {} triangles (checksum {}), {} gives {} "
               "(checksum {}): give the same file, scale and move", where, (int) list[1], list[2],
               file, ntri_all, checksum);
  placed_step = (bigint) list[3];
  place.shift = {list[4], list[5], list[6]};
  if (list[7] != 0.0) place.turn_to(list[7]);
  velocity = {list[8], list[9], list[10]};
  next_velocity = {list[11], list[12], list[13]};
  spin = list[14];
  next_spin = list[15];
  started = true;
}
