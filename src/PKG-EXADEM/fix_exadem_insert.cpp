/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: fix exadem/insert
------------------------------------------------------------------------- */

#include "fix_exadem_insert.h"

#include "exadem_checks.h"
#include "exadem_lammps_compat.h"

#include "fix_exadem_wall.h"
#ifndef EXADEM_SPHERES_ONLY
#include "atom_vec_polyhedron.h"
#include "exadem_body_overlap.h"
#include "exadem_orient_command.h"
#include "fix_exadem_shapes.h"
#endif

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "math_const.h"
#include "math_extra.h"
#include "modify.h"
#include "random_park.h"
#include "region.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

// restart layout: a tag, then the values of the feed
static constexpr double RESTART_TAG = 20261218.0;
static constexpr int RESTART_VALUES = 7;
// a Body packed for the gather
static constexpr int PACKED = 12;

static bool is_number(const char *word)
{
  char *end = nullptr;
  std::strtod(word, &end);
  return end != word && *end == '\0';
}

FixExaDEMInsert::FixExaDEMInsert(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), region(nullptr), seed(0), orient_seed(0), orient_random(false),
    mode(COUNT), rate(0.0), target_fraction(0.0), total(-1), attempts(100), scale_kind(FIXED),
    scale_a(1.0), scale_b(0.0), polyhedra(false), avec(nullptr), shapes(nullptr), events(0),
    inserted(0), unfilled(0), owed(0.0), region_volume(0.0), fraction_now(0.0),
    extracted_radius(0.0)
{
  where = fmt::format("fix {} exadem/insert", id);
  const std::string syntax =
      "expected N M region R-ID seed S [rate P | volume_fraction PHI] [total T] [types T1 F1 ...] "
      "[scale uniform SMIN SMAX | scale gaussian MEAN SD] [velocity VX VY VZ] [orient random SEED] "
      "[diameter D ...] [density RHO ...] [attempts K]";
  if (narg < 5) error->all(FLERR, "{}: {}", where, syntax);
  if (!domain->box_exist) error->all(FLERR, "{}: define the box first", where);
  nevery = (int) ExaDEM::whole_number(lmp, where, "N", arg[3]);
  nmax = (int) ExaDEM::whole_number(lmp, where, "M", arg[4]);
  if (nevery < 1) error->all(FLERR, "{}: N (steps between insertions) must be >= 1, got {}", where, arg[3]);
  if (nmax < 1) error->all(FLERR, "{}: M (particles per insertion) must be >= 1, got {}", where, arg[4]);

  polyhedra = polyhedron_atoms(atom) != nullptr;
  if (!polyhedra && !(atom->radius_flag && atom->rmass_flag && atom->omega_flag))
    error->all(FLERR, "{}: requires atom_style sphere or polyhedron, not {}", where, atom->atom_style);
#ifdef EXADEM_SPHERES_ONLY
  if (polyhedra) error->all(FLERR, "{}: this build has no polyhedra", where);
#endif

  std::vector<double> given_fractions;
  velocity[0] = velocity[1] = velocity[2] = 0.0;
  auto need = [&](int iarg, int n) {
    if (iarg + n >= narg) error->all(FLERR, "{}: keyword '{}' expects {} value(s)", where, arg[iarg], n);
  };
  auto positive = [&](const char *what, const char *word) {
    const double v = ExaDEM::finite_number(lmp, where, what, word);
    if (!(v > 0.0))
      error->all(FLERR, "{}: {} must be a finite number > 0, got {}", where, what, word);
    return v;
  };
  // a keyword's list of numbers, up to the next keyword
  auto numbers = [&](int &iarg, const char *what, std::vector<double> &out) {
    out.clear();
    const int first = iarg;
    while (iarg + 1 < narg && is_number(arg[iarg + 1])) out.push_back(positive(what, arg[++iarg]));
    if (out.empty()) error->all(FLERR, "{}: keyword '{}' expects one or more values", where, arg[first]);
    iarg++;
  };
  bool mode_given = false;
  int iarg = 5;
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "region") == 0) {
      need(iarg, 1);
      region_id = arg[iarg + 1];
      iarg += 2;
    } else if (strcmp(key, "seed") == 0) {
      need(iarg, 1);
      seed = (int) ExaDEM::whole_number(lmp, where, "seed", arg[iarg + 1]);
      if (seed <= 0) error->all(FLERR, "{}: seed must be > 0, got {}", where, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(key, "rate") == 0 || strcmp(key, "volume_fraction") == 0) {
      need(iarg, 1);
      if (mode_given) error->all(FLERR, "{}: give one of rate or volume_fraction, once", where);
      mode_given = true;
      if (key[0] == 'r') {
        mode = RATE;
        rate = positive("rate (particles per time unit)", arg[iarg + 1]);
      } else {
        mode = FRACTION;
        target_fraction = positive("volume_fraction", arg[iarg + 1]);
        if (!(target_fraction < 1.0))
          error->all(FLERR, "{}: volume_fraction must be < 1, got {}", where, arg[iarg + 1]);
      }
      iarg += 2;
    } else if (strcmp(key, "total") == 0) {
      need(iarg, 1);
      total = ExaDEM::whole_number(lmp, where, "total", arg[iarg + 1], MAXBIGINT);
      if (total < 1) error->all(FLERR, "{}: total must be >= 1, got {}", where, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(key, "types") == 0) {
      if (!types.empty()) error->all(FLERR, "{}: keyword 'types' given twice", where);
      iarg++;
      while (iarg + 1 < narg && is_number(arg[iarg]) && is_number(arg[iarg + 1])) {
        const int t = (int) ExaDEM::whole_number(lmp, where, "types T", arg[iarg]);
        if (t < 1 || t > atom->ntypes)
          error->all(FLERR, "{}: type {} does not exist (types are 1 to {})", where, arg[iarg], atom->ntypes);
        if (std::find(types.begin(), types.end(), t) != types.end())
          error->all(FLERR, "{}: type {} listed twice in 'types'", where, t);
        types.push_back(t);
        given_fractions.push_back(positive("a type's number fraction", arg[iarg + 1]));
        iarg += 2;
      }
      if (types.empty()) error->all(FLERR, "{}: keyword 'types' expects pairs T F (type, number fraction)", where);
    } else if (strcmp(key, "scale") == 0) {
      need(iarg, 3);
      if (scale_kind != FIXED) error->all(FLERR, "{}: keyword 'scale' given twice", where);
      if (strcmp(arg[iarg + 1], "uniform") == 0) {
        scale_kind = UNIFORM;
        scale_a = positive("scale uniform SMIN", arg[iarg + 2]);
        scale_b = positive("scale uniform SMAX", arg[iarg + 3]);
        if (!(scale_b >= scale_a))
          error->all(FLERR, "{}: scale uniform SMIN SMAX needs SMIN <= SMAX, got {} {}", where,
                     arg[iarg + 2], arg[iarg + 3]);
      } else if (strcmp(arg[iarg + 1], "gaussian") == 0) {
        scale_kind = GAUSSIAN;
        scale_a = positive("scale gaussian MEAN", arg[iarg + 2]);
        scale_b = ExaDEM::finite_number(lmp, where, "scale gaussian SD", arg[iarg + 3]);
        if (!(scale_b >= 0.0) || !(scale_a - 3.0 * scale_b > 0.0))
          error->all(FLERR, "{}: scale gaussian MEAN SD needs 0 <= SD < MEAN/3 (the sizes are drawn "
                     "within 3 SD of the mean), got {} {}", where, arg[iarg + 2], arg[iarg + 3]);
      } else {
        error->all(FLERR, "{}: scale expects 'uniform SMIN SMAX' or 'gaussian MEAN SD', got '{}'",
                   where, arg[iarg + 1]);
      }
      iarg += 4;
    } else if (strcmp(key, "velocity") == 0) {
      need(iarg, 3);
      for (int k = 0; k < 3; k++) {
        velocity[k] = ExaDEM::finite_number(lmp, where, "velocity", arg[iarg + 1 + k]);
      }
      iarg += 4;
    } else if (strcmp(key, "orient") == 0) {
      need(iarg, 2);
      if (strcmp(arg[iarg + 1], "random") != 0)
        error->all(FLERR, "{}: orient expects 'random SEED', got '{}'", where, arg[iarg + 1]);
      orient_seed = (int) ExaDEM::whole_number(lmp, where, "orient random SEED", arg[iarg + 2]);
      if (orient_seed <= 0) error->all(FLERR, "{}: orient random SEED must be > 0, got {}", where, arg[iarg + 2]);
      orient_random = true;
      iarg += 3;
    } else if (strcmp(key, "diameter") == 0) {
      if (!diameter.empty()) error->all(FLERR, "{}: keyword 'diameter' given twice", where);
      numbers(iarg, "diameter", diameter);
    } else if (strcmp(key, "density") == 0) {
      if (!density.empty()) error->all(FLERR, "{}: keyword 'density' given twice", where);
      numbers(iarg, "density", density);
    } else if (strcmp(key, "attempts") == 0) {
      need(iarg, 1);
      attempts = (int) ExaDEM::whole_number(lmp, where, "attempts", arg[iarg + 1]);
      if (attempts < 1) error->all(FLERR, "{}: attempts must be >= 1, got {}", where, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'; {}", where, key, syntax);
    }
  }

  if (region_id.empty()) error->all(FLERR, "{}: missing keyword region", where);
  if (seed == 0) error->all(FLERR, "{}: missing keyword seed", where);
  region = ExaDEM::region_by_id(domain, region_id);
  if (!region) error->all(FLERR, "{}: region {} does not exist", where, region_id);
  if (!region->bboxflag)
    error->all(FLERR, "{}: region {} is unbounded: insertion needs a region with a bounding box", where,
               region_id);
  if (types.empty()) {
    if (atom->ntypes > 1)
      error->all(FLERR, "{}: with {} atom types, 'types T1 F1 ...' must say which to insert", where,
                 atom->ntypes);
    types.push_back(1);
    given_fractions.push_back(1.0);
  }
  double sum = 0.0;
  for (double f : given_fractions) sum += f;
  if (std::fabs(sum - 1.0) > 1e-6)
    error->all(FLERR, "{}: the number fractions of 'types' sum to {:.8g}, expected 1", where, sum);
  for (double f : given_fractions) fractions.push_back((fractions.empty() ? 0.0 : fractions.back()) + f / sum);
  fractions.back() = 1.0;
  auto per_type = [&](std::vector<double> &values, const char *what) {
    if (values.size() == 1) values.assign(types.size(), values[0]);
    if (!values.empty() && values.size() != types.size())
      error->all(FLERR, "{}: {} has {} values for {} types: give one, or one per listed type", where,
                 what, values.size(), types.size());
  };
  per_type(diameter, "diameter");
  per_type(density, "density");

  if (polyhedra && !diameter.empty())
    error->all(FLERR, "{}: diameter is for atom_style sphere; polyhedra take their types' shapes "
               "(sizes with scale)", where);
  if (!polyhedra) {
    if (diameter.empty()) error->all(FLERR, "{}: atom_style sphere needs 'diameter D ...'", where);
    if (density.empty()) density.assign(types.size(), 1.0);
  }

  force_reneighbor = 1;
  first_step = update->ntimestep + 1;
  next_reneighbor = first_step;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
}

FixExaDEMInsert::~FixExaDEMInsert() = default;

// The types' shapes (the registry may be made here, after read_restart: not from the
// constructor, while this fix is being added), and whether the region holds the
// smallest particle of each type.
void FixExaDEMInsert::post_constructor()
{
#ifndef EXADEM_SPHERES_ONLY
  if (polyhedra) {
    avec = polyhedron_atoms(atom);
    shapes = FixExaDEMShapes::of(lmp, true);
    for (int t : types)
      if (!shapes->shape_of_type(t))
        error->all(FLERR, "{}: type {} has no shape; give it one with exadem/shape before this fix", where, t);
  }
#endif
  // the smallest particle of each type must fit the region's bounding box
  double extent = INFINITY;
  const double rlo[3] = {region->extent_xlo, region->extent_ylo, region->extent_zlo};
  const double rhi[3] = {region->extent_xhi, region->extent_yhi, region->extent_zhi};
  for (int k = 0; k < 3; k++)
    extent = std::min(extent, std::min(rhi[k], domain->boxhi[k]) - std::max(rlo[k], domain->boxlo[k]));
  if (!(extent > 0.0)) error->all(FLERR, "{}: region {} does not reach into the box", where, region_id);
  const double scale_min = scale_kind == UNIFORM ? scale_a : scale_kind == GAUSSIAN ? scale_a - 3.0 * scale_b : 1.0;
  for (size_t k = 0; k < types.size(); k++)
    if (2.0 * type_bound((int) k) * scale_min > extent)
      error->all(FLERR, "{}: region {} cannot hold a particle of type {}: its bounding diameter {:.6g} "
                 "exceeds the region's smallest extent within the box, {:.6g}", where, region_id,
                 types[k], 2.0 * type_bound((int) k) * scale_min, extent);
}

int FixExaDEMInsert::setmask()
{
  return PRE_EXCHANGE;
}

void FixExaDEMInsert::init()
{
  warned = false;
  region = ExaDEM::region_by_id(domain, region_id);
  if (!region) error->all(FLERR, "{}: region {} does not exist", where, region_id);
#ifndef EXADEM_SPHERES_ONLY
  if (polyhedra) {
    shapes = FixExaDEMShapes::of(lmp, false);    // (atom_style polyhedron's init made it)
    for (int t : types)
      if (!shapes || !shapes->shape_of_type(t))
        error->all(FLERR, "{}: type {} has no shape; give it one with exadem/shape", where, t);
  }
#endif
}

/* ---------------------------------------------------------------------- */

bool FixExaDEMInsert::done() const
{
  return total >= 0 && inserted >= total;
}

void FixExaDEMInsert::setup_pre_exchange()
{
  const bigint due = first_step + events * nevery;
  next_reneighbor = done() ? 0 : std::max(due, update->ntimestep + 1);
}

// The largest scale drawn.
double FixExaDEMInsert::scale_max() const
{
  if (scale_kind == UNIFORM) return scale_b;
  if (scale_kind == GAUSSIAN) return scale_a + 3.0 * scale_b;
  return 1.0;
}

double FixExaDEMInsert::draw_scale(RanPark &random) const
{
  if (scale_kind == UNIFORM) return scale_a + (scale_b - scale_a) * random.uniform();
  if (scale_kind == GAUSSIAN)
    for (;;) {    // truncated at 3 SD
      const double g = random.gaussian();
      if (std::fabs(g) <= 3.0) return scale_a + scale_b * g;
    }
  return 1.0;
}

// Bounding radius and volume at scale 1 of listed type index k.
bool FixExaDEMInsert::placement_box(double lo[3], double hi[3]) const
{
  const Region *r = ExaDEM::region_by_id(domain, region_id);
  if (!r) return false;
  if (!r->bboxflag || r->dynamic || r->varshape) return false;
  if (types.empty() || (polyhedra && !shapes)) return false;
  double bound = 0.0;
  for (int k = 0; k < (int) types.size(); k++) bound = MAX(bound, scale_max() * type_bound(k));
  const double rlo[3] = {r->extent_xlo, r->extent_ylo, r->extent_zlo};
  const double rhi[3] = {r->extent_xhi, r->extent_yhi, r->extent_zhi};
  for (int d = 0; d < 3; d++) {
    lo[d] = rlo[d] - bound;
    hi[d] = rhi[d] + bound;
  }
  return true;
}

double FixExaDEMInsert::type_bound(int k) const
{
#ifndef EXADEM_SPHERES_ONLY
  if (polyhedra) return shapes->shape_of_type(types[k])->bounding_radius;
#endif
  return 0.5 * diameter[k];
}

double FixExaDEMInsert::type_volume(int k) const
{
#ifndef EXADEM_SPHERES_ONLY
  if (polyhedra) return shapes->shape_of_type(types[k])->volume;
#endif
  return MY_PI / 6.0 * diameter[k] * diameter[k] * diameter[k];
}

// Pair styles ask for the largest radius of type t this fix will insert.
void *FixExaDEMInsert::extract(const char *name, int &t)
{
  if (strcmp(name, "radius") != 0) return nullptr;
  extracted_radius = 0.0;
  for (size_t k = 0; k < types.size(); k++)
    if (types[k] == t) extracted_radius = type_bound((int) k) * scale_max();
  return &extracted_radius;
}

/* ----------------------------------------------------------------------
   the volume of the region within the box, on a 128^3 grid of the region's
   bounding box (exact for a block aligned with the grid)
------------------------------------------------------------------------- */

void FixExaDEMInsert::measure_region()
{
  double lo[3] = {region->extent_xlo, region->extent_ylo, region->extent_zlo};
  double hi[3] = {region->extent_xhi, region->extent_yhi, region->extent_zhi};
  for (int k = 0; k < 3; k++) {
    lo[k] = std::max(lo[k], domain->boxlo[k]);
    hi[k] = std::min(hi[k], domain->boxhi[k]);
  }
  if (!(hi[0] > lo[0] && hi[1] > lo[1] && hi[2] > lo[2]))
    error->all(FLERR, "{}: region {} does not reach into the box", where, region_id);
  constexpr int N = 128;
  // each rank samples some planes of the grid
  bigint in = 0;
  for (int a = comm->me; a < N; a += comm->nprocs)
    for (int b = 0; b < N; b++)
      for (int c = 0; c < N; c++) {
        const double x = lo[0] + (a + 0.5) * (hi[0] - lo[0]) / N;
        const double y = lo[1] + (b + 0.5) * (hi[1] - lo[1]) / N;
        const double z = lo[2] + (c + 0.5) * (hi[2] - lo[2]) / N;
        if (region->match(x, y, z)) in++;
      }
  bigint all = 0;
  MPI_Allreduce(&in, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  region_volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]) * (double) all / ((double) N * N * N);
  if (!(region_volume > 0.0)) error->all(FLERR, "{}: region {} has no volume inside the box", where, region_id);
}

// Body b and its periodic images whose bounding spheres come within reach of the box
// lo..hi.
std::vector<FixExaDEMInsert::Body> FixExaDEMInsert::images_near(const Body &b, const double *lo,
                                                                const double *hi, double reach) const
{
  std::vector<Body> out;
  const double *prd = domain->prd;
  const int *periodic = domain->periodicity;
  for (int ix = -1; ix <= 1; ix++)
    for (int iy = -1; iy <= 1; iy++)
      for (int iz = -1; iz <= 1; iz++) {
        const int shift[3] = {ix, iy, iz};
        Body image = b;
        bool near = true;
        for (int k = 0; k < 3 && near; k++) {
          image.x[k] = b.x[k] + shift[k] * prd[k];
          near = (!shift[k] || periodic[k]) && image.x[k] + b.bound + reach > lo[k] &&
              image.x[k] - b.bound - reach < hi[k];
        }
        if (near) out.push_back(image);
      }
  return out;
}

/* ----------------------------------------------------------------------
   every rank: the particles (periodic images included) whose bounding spheres
   come within reach of the box lo..hi, with the volume of those whose centers
   are in the region
------------------------------------------------------------------------- */

void FixExaDEMInsert::gather_near(const double *lo, const double *hi, double reach,
                                  std::vector<Body> &near, double &volume_in) const
{
  std::vector<double> mine;
  double vol = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    Body b;
    for (int k = 0; k < 3; k++) b.x[k] = atom->x[i][k];
    b.type = atom->type[i];
    b.bound = atom->radius[i];
    b.scale = 1.0;
    b.quat[0] = 1.0;
    b.quat[1] = b.quat[2] = b.quat[3] = 0.0;
    b.volume = 4.0 / 3.0 * MY_PI * b.bound * b.bound * b.bound;
#ifndef EXADEM_SPHERES_ONLY
    if (polyhedra) {
      b.scale = avec->scale[i];
      for (int k = 0; k < 4; k++) b.quat[k] = avec->quat[i][k];
      const ExaDEM::Shape *s = shapes->shape_of_type(b.type);
      b.volume = s->volume * b.scale * b.scale * b.scale;
    }
#endif
    if (region->match(atom->x[i][0], atom->x[i][1], atom->x[i][2])) vol += b.volume;
    for (const Body &image : images_near(b, lo, hi, reach)) {
      const double packed[PACKED] = {image.x[0], image.x[1], image.x[2], b.quat[0], b.quat[1],
                                     b.quat[2],  b.quat[3],  b.bound,    b.scale,   (double) b.type,
                                     b.volume,   0.0};
      mine.insert(mine.end(), packed, packed + PACKED);
    }
  }
  MPI_Allreduce(&vol, &volume_in, 1, MPI_DOUBLE, MPI_SUM, world);

  const int n = (int) mine.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  bigint sum = 0;
  for (int p = 0; p < comm->nprocs; p++) {
    displs[p] = (int) sum;
    sum += counts[p];
  }
  if (sum > MAXSMALLINT)
    error->all(FLERR, "{}: too many particles near region {} to gather", where, region_id);
  std::vector<double> all(sum);
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, world);
  near.resize(sum / PACKED);
  for (size_t k = 0; k < near.size(); k++) {
    const double *p = &all[k * PACKED];
    Body &b = near[k];
    for (int c = 0; c < 3; c++) b.x[c] = p[c];
    for (int c = 0; c < 4; c++) b.quat[c] = p[3 + c];
    b.bound = p[7];
    b.scale = p[8];
    b.type = (int) p[9];
    b.volume = p[10];
  }
}

/* ----------------------------------------------------------------------
   exact overlap of two bodies (their bounding spheres overlap)
------------------------------------------------------------------------- */

bool FixExaDEMInsert::overlap_pair(const Body &a, const Body &b) const
{
  const double d[3] = {a.x[0] - b.x[0], a.x[1] - b.x[1], a.x[2] - b.x[2]};
  const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double reach = a.bound + b.bound;
  if (rsq >= reach * reach) return false;
  if (!polyhedra) return true;
#ifdef EXADEM_SPHERES_ONLY
  return true;
#else
  const ExaDEM::Shape *sa = shapes->shape_of_type(a.type), *sb = shapes->shape_of_type(b.type);
  if (sa->nvertices() == 1 && sb->nvertices() == 1) return true;    // two spheres
  thread_local std::vector<ExaDEM::Vec3> va, vb;
  thread_local double ra[9], rb[9];
  auto placed = [](const Body &body, const ExaDEM::Shape &s, std::vector<ExaDEM::Vec3> &out, double *rot) {
    double m[3][3];
    MathExtra::quat_to_mat(const_cast<double *>(body.quat), m);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) rot[3 * r + c] = m[r][c];
    out.resize(s.nvertices());
    for (int v = 0; v < s.nvertices(); v++) {
      const ExaDEM::Vec3 p = body.scale * s.vertices[v];
      out[v] = {body.x[0] + m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z,
                body.x[1] + m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z,
                body.x[2] + m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z};
    }
    return ExaDEM::BodyView{out.data(), nullptr, s.face_normals.data(), rot, s.edge_inward.data(),
                            s.edges.data(), s.edge_faces.data(),
                            s.face_offsets.empty() ? nullptr : s.face_offsets.data(),
                            s.face_vertices.data(), s.vertex_edge_offsets.data(), s.vertex_edges.data(),
                            s.nvertices(), s.nedges(), s.nfaces(), body.scale * s.radius,
                            {body.x[0], body.x[1], body.x[2]}, body.bound};
  };
  const ExaDEM::BodyView ba = placed(a, *sa, va, ra), bb = placed(b, *sb, vb, rb);
  return ExaDEM::rounded_bodies_overlap(ba, bb);
#endif
}

// Whether body b is clear of every exadem wall (a sphere by itself, a polyhedron by
// the balls at its vertices, which are its points farthest towards a plane or a
// drum's mantle).
bool FixExaDEMInsert::clear_of_walls(const Body &b) const
{
  thread_local std::vector<ExaDEM::Vec3> balls;
  balls.clear();
  double r = b.bound;
  const ExaDEM::Vec3 x = {b.x[0], b.x[1], b.x[2]};
#ifndef EXADEM_SPHERES_ONLY
  if (polyhedra) {
    const ExaDEM::Shape *s = shapes->shape_of_type(b.type);
    double m[3][3];
    MathExtra::quat_to_mat(const_cast<double *>(b.quat), m);
    for (const ExaDEM::Vec3 &v : s->vertices) {
      const ExaDEM::Vec3 p = b.scale * v;
      balls.push_back(x + ExaDEM::Vec3{m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z,
                                       m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z,
                                       m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z});
    }
    r = b.scale * s->radius;
  }
#endif
  if (balls.empty()) balls.push_back(x);
  for (const FixExaDEMWall *wall : walls)
    if (wall->overlaps(balls, r)) return false;
  return true;
}

// Whether b fits: inside the region, clear of the walls and of the near bodies
// (binned on a grid of cell >= twice the largest bounding radius).
bool FixExaDEMInsert::fits(const Body &b, const std::vector<Body> &near,
                           const std::vector<std::vector<int>> &bins, const double *lo, double cell,
                           const int *nbin) const
{
  if (!region->match(b.x[0], b.x[1], b.x[2])) return false;
  // the bounding sphere inside the region, but for the region's faces on the box's
  // boundary in a periodic dimension the region spans (no boundary there)
  const int touching = region->surface(b.x[0], b.x[1], b.x[2], b.bound);
  for (int c = 0; c < touching; c++) {
    const Region::Contact &t = region->contact[c];
    const double at[3] = {b.x[0] - t.delx, b.x[1] - t.dely, b.x[2] - t.delz};
    bool open = false;
    for (int k = 0; k < 3; k++)
      open = open || (spans[k] && (std::fabs(at[k] - domain->boxlo[k]) <= 1e-12 * domain->prd[k] ||
                                   std::fabs(at[k] - domain->boxhi[k]) <= 1e-12 * domain->prd[k]));
    if (!open) return false;
  }
  int c[3];
  for (int k = 0; k < 3; k++) c[k] = std::min(nbin[k] - 1, std::max(0, (int) ((b.x[k] - lo[k]) / cell)));
  for (int i = std::max(0, c[0] - 1); i <= std::min(nbin[0] - 1, c[0] + 1); i++)
    for (int j = std::max(0, c[1] - 1); j <= std::min(nbin[1] - 1, c[1] + 1); j++)
      for (int k = std::max(0, c[2] - 1); k <= std::min(nbin[2] - 1, c[2] + 1); k++)
        for (int n : bins[((size_t) i * nbin[1] + j) * nbin[2] + k])
          if (overlap_pair(b, near[n])) return false;
  return clear_of_walls(b);
}

/* ----------------------------------------------------------------------
   an insertion event: the same candidates on every rank, each created by the
   rank whose subdomain holds it
------------------------------------------------------------------------- */

void FixExaDEMInsert::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;
  const bigint step = update->ntimestep;
  const bigint last = first_step + (events - 1) * nevery;
  events++;
  next_reneighbor = first_step + events * nevery;

  region->prematch();
  if (region_volume == 0.0) measure_region();
  walls.clear();
  for (int k = 0; k < modify->nfix; k++)
    if (auto *wall = dynamic_cast<FixExaDEMWall *>(modify->fix[k])) walls.push_back(wall);

  // how many this event asks for
  bigint wanted = nmax;
  if (mode == RATE) {
    owed += rate * (double) (events == 1 ? nevery : step - last) * update->dt;
    wanted = std::min((bigint) std::floor(owed), wanted);
    owed -= (double) wanted;
  }
  if (total >= 0) wanted = std::min(wanted, total - inserted);

  double lo[3] = {region->extent_xlo, region->extent_ylo, region->extent_zlo};
  double hi[3] = {region->extent_xhi, region->extent_yhi, region->extent_zhi};
  for (int k = 0; k < 3; k++) {
    spans[k] = domain->periodicity[k] && lo[k] <= domain->boxlo[k] && hi[k] >= domain->boxhi[k];
    lo[k] = std::max(lo[k], domain->boxlo[k]);
    hi[k] = std::min(hi[k], domain->boxhi[k]);
  }
  double reach = 0.0;
  for (size_t k = 0; k < types.size(); k++) reach = std::max(reach, type_bound((int) k) * scale_max());

  std::vector<Body> near;
  double volume_in = 0.0;
  gather_near(lo, hi, reach, near, volume_in);
  if (mode == FRACTION && volume_in >= target_fraction * region_volume) wanted = 0;
  fraction_now = volume_in / region_volume;
  if (wanted <= 0) {
    if (done()) next_reneighbor = 0;
    return;
  }

  // bins over the box enlarged by the reach, cells of twice the largest bound
  double largest = reach;
  for (const Body &b : near) largest = std::max(largest, b.bound);
  double blo[3], cell = 2.0 * largest;
  int nbin[3];
  for (int k = 0; k < 3; k++) blo[k] = lo[k] - largest;
  for (;;) {
    double cells = 1.0;
    for (int k = 0; k < 3; k++) {
      nbin[k] = std::max(1, (int) ((hi[k] + largest - blo[k]) / cell));
      cells *= nbin[k];
    }
    if (cells <= 4.0e6) break;
    cell *= 1.5;
  }
  // (a cell at least twice the largest bound: the neighbours of a body are in the
  // 27 cells about its own)
  for (int k = 0; k < 3; k++) cell = std::max(cell, (hi[k] + largest - blo[k]) / nbin[k]);
  std::vector<std::vector<int>> bins((size_t) nbin[0] * nbin[1] * nbin[2]);
  auto bin_of = [&](const Body &b) {
    int c[3];
    for (int k = 0; k < 3; k++) c[k] = std::min(nbin[k] - 1, std::max(0, (int) ((b.x[k] - blo[k]) / cell)));
    return ((size_t) c[0] * nbin[1] + c[1]) * nbin[2] + c[2];
  };
  for (size_t n = 0; n < near.size(); n++) bins[bin_of(near[n])].push_back((int) n);

  // the generators, reset from the seed and the event's number (the same on every
  // rank, and after a restart)
  RanPark random(lmp, seed), turn(lmp, orient_random ? orient_seed : seed);
  double key[3] = {(double) events, 0.0, 0.0};
  random.reset(seed, key);
  key[1] = 1.0;
  turn.reset(orient_random ? orient_seed : seed, key);

  std::vector<Body> made;
  bigint missed = 0;
  for (bigint k = 0; k < wanted; k++) {
    if (mode == FRACTION && volume_in >= target_fraction * region_volume) break;
    // type and size are drawn once per particle (redrawn at each attempt the small
    // would be favoured); place and orientation at each attempt
    const double u = random.uniform();
    int kt = 0;
    while (kt + 1 < (int) types.size() && u >= fractions[kt]) kt++;
    Body b;
    b.type = types[kt];
    b.scale = draw_scale(random);
    b.bound = type_bound(kt) * b.scale;
    b.volume = type_volume(kt) * b.scale * b.scale * b.scale;
    bool placed = false;
    for (int a = 0; a < attempts && !placed; a++) {
      for (int c = 0; c < 3; c++) b.x[c] = lo[c] + (hi[c] - lo[c]) * random.uniform();
      b.quat[0] = 1.0;
      b.quat[1] = b.quat[2] = b.quat[3] = 0.0;
#ifndef EXADEM_SPHERES_ONLY
      if (polyhedra && orient_random) {
        const double u1 = turn.uniform(), u2 = turn.uniform(), u3 = turn.uniform();
        ExaDEM::uniform_rotation(u1, u2, u3, b.quat);
      }
#endif
      placed = fits(b, near, bins, blo, cell, nbin);
    }
    if (!placed) {
      // as full as it gets for particles of this distribution: the places left of this
      // insertion are unfilled (trying each would cost K attempts apiece, at every insertion)
      missed += mode == FRACTION ? 1 : wanted - k;
      break;
    }
    for (const Body &image : images_near(b, lo, hi, reach)) {
      near.push_back(image);
      bins[bin_of(image)].push_back((int) near.size() - 1);
    }
    made.push_back(b);
    volume_in += b.volume;
  }
  fraction_now = volume_in / region_volume;

  tagint maxtag = 0, maxtag_all = 0;
  for (int i = 0; i < atom->nlocal; i++) maxtag = std::max(maxtag, atom->tag[i]);
  MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if ((bigint) maxtag_all + (bigint) made.size() >= MAXTAGINT)
    error->all(FLERR, "{}: new atom IDs would exceed the largest allowed", where);
  create(made, maxtag_all + 1);

  inserted += (bigint) made.size();
  unfilled += missed;
  if (missed && !warned && comm->me == 0)
    error->warning(FLERR, "{}: step {}: {} place(s) in region {} could not be filled after {} attempts "
                   "each ({} inserted; volume fraction {:.4f}; no more such warnings this run: see "
                   "f_{}[2])", where, step, missed, region_id, attempts, made.size(), fraction_now, id);
  if (missed) warned = true;
  if (done()) next_reneighbor = 0;
}

// Creates the bodies made by this event, tags from first_tag in order.
void FixExaDEMInsert::create(const std::vector<Body> &made, tagint first_tag)
{
  const double *sublo = domain->sublo, *subhi = domain->subhi;
  int mine = 0;
  for (size_t k = 0; k < made.size(); k++) {
    const Body &b = made[k];
    double x[3] = {b.x[0], b.x[1], b.x[2]};
    imageint image = ((imageint) IMGMAX << IMG2BITS) | ((imageint) IMGMAX << IMGBITS) | IMGMAX;
    domain->remap(x, image);
    bool here = true;
    for (int c = 0; c < 3; c++) {
      // the upper box boundary of a non-periodic dimension belongs to the last rank
      const bool top = !domain->periodicity[c] && x[c] >= domain->boxhi[c] && subhi[c] >= domain->boxhi[c];
      here = here && x[c] >= sublo[c] && (x[c] < subhi[c] || top);
    }
    if (!here) continue;
    atom->avec->create_atom(b.type, x);
    const int n = atom->nlocal - 1;
    mine++;
    atom->tag[n] = first_tag + (tagint) k;
    atom->mask[n] = 1 | groupbit;
    atom->image[n] = image;
    for (int c = 0; c < 3; c++) {
      atom->v[n][c] = velocity[c];
      atom->omega[n][c] = 0.0;
    }
    atom->radius[n] = b.bound;
    int kt = 0;
    while (types[kt] != b.type) kt++;
#ifndef EXADEM_SPHERES_ONLY
    if (polyhedra) {
      const double rho = density.empty() ? shapes->density_of_type(b.type) : density[kt];
      atom->rmass[n] = rho * b.volume;
      avec->scale[n] = b.scale;
      for (int c = 0; c < 4; c++) avec->quat[n][c] = b.quat[c];
      for (int c = 0; c < 3; c++) atom->angmom[n][c] = 0.0;
    }
#endif
    if (!polyhedra) atom->rmass[n] = density[kt] * b.volume;
    modify->create_attribute(n);
  }
  bigint local = mine, created = 0;
  MPI_Allreduce(&local, &created, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (created != (bigint) made.size())
    error->all(FLERR, "{}: {} of {} new particles were created (one outside every subdomain)", where,
               created, made.size());
  if (made.empty()) return;
  atom->natoms += created;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
}

/* ----------------------------------------------------------------------
   output: inserted so far, places left unfilled, the volume fraction of the
   region at the last insertion event
------------------------------------------------------------------------- */

double FixExaDEMInsert::compute_vector(int n)
{
  if (n == 0) return (double) inserted;
  if (n == 1) return (double) unfilled;
  return fraction_now;
}

void FixExaDEMInsert::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[1 + RESTART_VALUES] = {RESTART_TAG,       (double) first_step, (double) events,
                                           (double) inserted, (double) unfilled,   owed,
                                           region_volume,     fraction_now};
  int size = (1 + RESTART_VALUES) * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 1 + RESTART_VALUES, fp);
}

void FixExaDEMInsert::restart(char *buf)
{
  // (LAMMPS passes the bytes after the size it read)
  const double *list = (const double *) buf;
  if (list[0] != RESTART_TAG)
    error->all(FLERR, "{}: the restart file's record of this fix is not one of exadem/insert (layout "
               "tag {}, expected {})", where, list[0], RESTART_TAG);
  for (int k = 1; k <= RESTART_VALUES; k++)
    if (!std::isfinite(list[k]) || list[k] < 0.0)
      error->all(FLERR, "{}: the restart file's record of this fix is damaged (value {} is {})",
                 where, k, list[k]);
  first_step = (bigint) list[1];
  events = (bigint) list[2];
  inserted = (bigint) list[3];
  unfilled = (bigint) list[4];
  owed = list[5];
  region_volume = list[6];
  fraction_now = list[7];
}
