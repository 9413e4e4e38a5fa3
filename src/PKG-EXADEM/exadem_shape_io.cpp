/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: Rockable/ExaDEM .shp shape files
------------------------------------------------------------------------- */

#include "exadem_shape_io.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ExaDEM {

namespace {

std::vector<std::string> split(const std::string &line)
{
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Line-by-line reader with the position for messages.
struct Reader {
  std::vector<std::string> lines;
  std::string source;
  size_t next = 0;
  std::string error;

  bool fail(size_t line, const std::string &field, const std::string &what)
  {
    error = source + " line " + std::to_string(line) + ": field '" + printable(field) + "': " +
        printable(what);
    return false;
  }
  // text for a message: bytes outside printable ASCII as \xNN (a binary file's bytes
  // would not survive the message's way to Python), at most 200 of them
  static std::string printable(const std::string &text)
  {
    std::string out;
    for (size_t k = 0; k < text.size() && k < 200; k++) {
      const unsigned char c = (unsigned char) text[k];
      if (c >= 32 && c < 127) {
        out += (char) c;
      } else {
        char hex[5];
        std::snprintf(hex, sizeof hex, "\\x%02x", c);
        out += hex;
      }
    }
    if (text.size() > 200) out += "...";
    return out;
  }
  // the next non-blank line's words, or false at the end
  bool words(std::vector<std::string> &w, size_t &line)
  {
    while (next < lines.size()) {
      line = ++next;
      w = split(lines[line - 1]);
      if (!w.empty()) return true;
    }
    return false;
  }
};

bool to_double(const std::string &s, double &v)
{
  char *end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno != ERANGE;
}

bool to_int(const std::string &s, int &v)
{
  char *end = nullptr;
  errno = 0;
  const long l = std::strtol(s.c_str(), &end, 10);
  v = (int) l;
  return end != s.c_str() && *end == '\0' && errno != ERANGE && l == v;
}

// 'key v1 .. vn' with exactly n numbers
bool numbers(Reader &rd, const std::vector<std::string> &w, size_t line, int n, double *out)
{
  if ((int) w.size() != n + 1)
    return rd.fail(line, w[0], "expected " + std::to_string(n) + " value(s), got " +
                   std::to_string(w.size() - 1));
  for (int k = 0; k < n; k++)
    if (!to_double(w[k + 1], out[k])) return rd.fail(line, w[0], "'" + w[k + 1] + "' is not a number");
  return true;
}

bool count_of(Reader &rd, const std::vector<std::string> &w, size_t line, int &n)
{
  if (w.size() != 2 || !to_int(w[1], n) || n < 0)
    return rd.fail(line, w[0], "expected a count >= 0");
  return true;
}

bool parse_one(Reader &rd, size_t open_line, Shape &s)
{
  bool has_nv = false, has_radius = false, has_volume = false, has_im = false;
  std::vector<std::string> w;
  size_t line = open_line;
  while (true) {
    if (!rd.words(w, line)) return rd.fail(open_line, "<", "shape not closed by '>'");
    const std::string &key = w[0];
    double buf[4];
    if (key == ">") break;
    if (key == "<") return rd.fail(line, key, "new shape before the last one was closed by '>'");
    if (key == "name") {
      if (w.size() != 2) return rd.fail(line, key, "expected one word");
      s.name = w[1];
    } else if (key == "radius") {
      if (!numbers(rd, w, line, 1, buf)) return false;
      if (!(buf[0] >= 0.0)) return rd.fail(line, key, "the Minkowski radius must be >= 0, got " + w[1]);
      s.radius = buf[0];
      has_radius = true;
    } else if (key == "preCompDone") {
      if (w.size() != 2 || (w[1] != "y" && w[1] != "n")) return rd.fail(line, key, "expected y or n");
      s.precomputed = w[1] == "y";
    } else if (key == "volume") {
      if (!numbers(rd, w, line, 1, &s.volume)) return false;
      has_volume = true;
    } else if (key == "I/m") {
      if (!numbers(rd, w, line, 3, buf)) return false;
      s.inertia_per_mass = {buf[0], buf[1], buf[2]};
      has_im = true;
    } else if (key == "obb.extent" || key == "obb.center" || key == "obb.e1" || key == "obb.e2" ||
               key == "obb.e3" || key == "position") {
      if (!numbers(rd, w, line, 3, buf)) return false;
      const Vec3 v = {buf[0], buf[1], buf[2]};
      if (key == "obb.extent") s.obb.extent = v;
      else if (key == "obb.center") s.obb.center = v;
      else if (key == "obb.e1") s.obb.e1 = v;
      else if (key == "obb.e2") s.obb.e2 = v;
      else if (key == "obb.e3") s.obb.e3 = v;
      else s.position = v;
    } else if (key == "orientation") {
      if (!numbers(rd, w, line, 4, s.orientation)) return false;
    } else if (key == "OBBtreeLevel" || key == "MCnstep") {
      int n = 0;
      if (w.size() != 2 || !to_int(w[1], n)) return rd.fail(line, key, "expected an integer");
      if (key == "OBBtreeLevel") {
        s.obb_tree_level = n;
        s.has_obb_tree_level = true;
      } else {
        s.mc_nstep = n;
        s.has_mc_nstep = true;
      }
    } else if (key == "nv") {
      int n = 0;
      if (!count_of(rd, w, line, n)) return false;
      if (n == 0) return rd.fail(line, key, "a shape needs at least one vertex");
      const size_t at = line;
      s.vertices.clear();
      for (int k = 0; k < n; k++) {
        std::vector<std::string> v;
        if (!rd.words(v, line)) return rd.fail(at, key, "file ends after " + std::to_string(k) + " of " + std::to_string(n) + " vertices");
        if (v.size() != 3 || !to_double(v[0], buf[0]) || !to_double(v[1], buf[1]) || !to_double(v[2], buf[2]))
          return rd.fail(line, key, "vertex " + std::to_string(k) + " of " + std::to_string(n) + ": expected x y z");
        s.vertices.push_back({buf[0], buf[1], buf[2]});
      }
      has_nv = true;
    } else if (key == "ne") {
      int n = 0;
      if (!count_of(rd, w, line, n)) return false;
      const size_t at = line;
      s.edges.clear();
      for (int k = 0; k < n; k++) {
        std::vector<std::string> v;
        int a = 0, b = 0;
        if (!rd.words(v, line)) return rd.fail(at, key, "file ends after " + std::to_string(k) + " of " + std::to_string(n) + " edges");
        if (v.size() != 2 || !to_int(v[0], a) || !to_int(v[1], b))
          return rd.fail(line, key, "edge " + std::to_string(k) + " of " + std::to_string(n) + ": expected two vertex indices");
        if (!has_nv || a < 0 || b < 0 || a >= s.nvertices() || b >= s.nvertices())
          return rd.fail(line, key, "edge " + std::to_string(k) + ": vertex index out of range (nv " +
                         std::to_string(s.nvertices()) + ")");
        s.edges.push_back(a);
        s.edges.push_back(b);
      }
    } else if (key == "nf") {
      int n = 0;
      if (!count_of(rd, w, line, n)) return false;
      const size_t at = line;
      s.face_offsets.clear();
      s.face_vertices.clear();
      for (int k = 0; k < n; k++) {
        std::vector<std::string> v;
        int m = 0;
        if (!rd.words(v, line)) return rd.fail(at, key, "file ends after " + std::to_string(k) + " of " + std::to_string(n) + " faces");
        if (!to_int(v[0], m) || m < 3)
          return rd.fail(line, key, "face " + std::to_string(k) + ": expected a vertex count >= 3");
        if ((int) v.size() != m + 1)
          return rd.fail(line, key, "face " + std::to_string(k) + ": " + std::to_string(m) +
                         " vertices announced, " + std::to_string(v.size() - 1) + " given");
        std::vector<int> ids(m);
        for (int i = 0; i < m; i++)
          if (!to_int(v[i + 1], ids[i]) || !has_nv || ids[i] < 0 || ids[i] >= s.nvertices())
            return rd.fail(line, key, "face " + std::to_string(k) + ": vertex index '" + v[i + 1] +
                           "' out of range (nv " + std::to_string(s.nvertices()) + ")");
        s.add_face(ids);
      }
    } else {
      return rd.fail(line, key, "unknown field");
    }
  }
  if (!has_nv) return rd.fail(open_line, "nv", "missing (shape '" + s.name + "')");
  if (!has_radius) return rd.fail(open_line, "radius", "missing (shape '" + s.name + "')");
  if (s.precomputed && (!has_volume || !has_im))
    return rd.fail(open_line, has_volume ? "I/m" : "volume",
                   "missing while preCompDone is y (shape '" + s.name + "')");
  if (s.name.empty()) return rd.fail(open_line, "name", "missing");
  return true;
}

void put_vec(std::ostringstream &out, const char *key, Vec3 v)
{
  char buf[128];
  snprintf(buf, sizeof(buf), "%s %.17g %.17g %.17g\n", key, v.x, v.y, v.z);
  out << buf;
}

}    // namespace

bool parse_shp(const std::string &text, const std::string &source, std::vector<Shape> &shapes,
               std::string &error)
{
  Reader rd;
  rd.source = source;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) rd.lines.push_back(l);
  std::vector<std::string> w;
  size_t line = 0;
  while (rd.words(w, line)) {
    if (w[0] != "<" || w.size() != 1) {
      rd.fail(line, w[0], "expected '<' to open a shape");
      error = rd.error;
      return false;
    }
    Shape s;
    if (!parse_one(rd, line, s)) {
      error = rd.error;
      return false;
    }
    shapes.push_back(s);
  }
  if (shapes.empty()) {
    error = source + ": no shape found";
    return false;
  }
  return true;
}

bool read_shp(const std::string &path, std::vector<Shape> &shapes, std::string &error)
{
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_shp(text.str(), path, shapes, error);
}

std::string format_shp(const std::vector<Shape> &shapes)
{
  std::ostringstream out;
  char buf[128];
  for (const Shape &s : shapes) {
    out << "<\nname " << s.name << "\n";
    snprintf(buf, sizeof(buf), "radius %.17g\n", s.radius);
    out << buf << "preCompDone " << (s.precomputed ? "y" : "n") << "\n";
    out << "nv " << s.nvertices() << "\n";
    for (const Vec3 &v : s.vertices) {
      snprintf(buf, sizeof(buf), "%.17g %.17g %.17g\n", v.x, v.y, v.z);
      out << buf;
    }
    out << "ne " << s.nedges() << "\n";
    for (int e = 0; e < s.nedges(); e++) out << s.edges[2 * e] << " " << s.edges[2 * e + 1] << "\n";
    out << "nf " << s.nfaces() << "\n";
    for (int k = 0; k < s.nfaces(); k++) {
      out << s.face_size(k);
      for (int i = 0; i < s.face_size(k); i++) out << " " << s.face(k)[i];
      out << "\n";
    }
    put_vec(out, "obb.extent", s.obb.extent);
    put_vec(out, "obb.e1", s.obb.e1);
    put_vec(out, "obb.e2", s.obb.e2);
    put_vec(out, "obb.e3", s.obb.e3);
    put_vec(out, "obb.center", s.obb.center);
    put_vec(out, "position", s.position);
    snprintf(buf, sizeof(buf), "orientation %.17g %.17g %.17g %.17g\n", s.orientation[0],
             s.orientation[1], s.orientation[2], s.orientation[3]);
    out << buf;
    snprintf(buf, sizeof(buf), "volume %.17g\n", s.volume);
    out << buf;
    put_vec(out, "I/m", s.inertia_per_mass);
    if (s.has_obb_tree_level) out << "OBBtreeLevel " << s.obb_tree_level << "\n";
    if (s.has_mc_nstep) out << "MCnstep " << s.mc_nstep << "\n";
    out << ">\n";
  }
  return out.str();
}

}    // namespace ExaDEM
