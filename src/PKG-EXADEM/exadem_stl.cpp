/* ----------------------------------------------------------------------
   PKG-EXADEM - ExaDEM's discrete-element physics for LAMMPS
   Copyright (2026) the PKG-EXADEM developers.

   This software is distributed under the GNU General Public License,
   version 2, the licence of LAMMPS. See the LICENSE file in the top-level
   PKG-EXADEM directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PKG-EXADEM: STL files, ASCII and binary
------------------------------------------------------------------------- */

#include "exadem_stl.h"

#include "fmt/format.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace {

using ExaDEM::StlError;

// Binary STL: an 80-byte header, a 32-bit little-endian triangle count, then 50
// bytes per triangle (normal and 3 corners as 32-bit floats, 2 attribute bytes).
constexpr size_t HEADER = 84, RECORD = 50;

uint32_t little_u32(const unsigned char *b)
{
  return (uint32_t) b[0] | (uint32_t) b[1] << 8 | (uint32_t) b[2] << 16 | (uint32_t) b[3] << 24;
}

float little_float(const unsigned char *b)
{
  const uint32_t bits = little_u32(b);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::vector<double> read_binary(const std::string &path, const std::string &bytes)
{
  if (bytes.size() < HEADER)
    throw StlError(fmt::format("STL file {}: {} bytes, shorter than the 84-byte header of a binary "
                               "STL file, and not an ASCII one (starting with 'solid')",
                               path, bytes.size()));
  const auto *data = reinterpret_cast<const unsigned char *>(bytes.data());
  const uint64_t count = little_u32(data + 80);
  const uint64_t expected = HEADER + RECORD * count;
  if (bytes.size() < expected)
    throw StlError(fmt::format("STL file {}: binary file cut short: its header announces {} "
                               "triangles ({} bytes), the file has {} bytes (triangle {} is "
                               "incomplete)", path, count, expected, bytes.size(),
                               (bytes.size() - HEADER) / RECORD + 1));
  if (count == 0) throw StlError(fmt::format("STL file {}: the file holds no triangle", path));
  std::vector<double> xyz(9 * count);
  for (uint64_t t = 0; t < count; t++) {
    const unsigned char *corners = data + HEADER + RECORD * t + 12;
    for (int k = 0; k < 9; k++) {
      const double c = little_float(corners + 4 * k);
      if (!std::isfinite(c))
        throw StlError(fmt::format("STL file {}: triangle {} (of {}): corner {} has a coordinate "
                                   "that is not finite ({})", path, t + 1, count, k / 3 + 1, c));
      xyz[9 * t + k] = c;
    }
  }
  return xyz;
}

// ASCII STL: solid NAME, then per triangle 'facet normal N N N', 'outer loop',
// three 'vertex X Y Z', 'endloop', 'endfacet'; 'endsolid'. Several solids may follow
// each other.
class AsciiReader {
 public:
  AsciiReader(const std::string &path, const std::string &text) : path(path), in(text) {}

  std::vector<double> read()
  {
    std::vector<double> xyz;
    std::string word;
    while (next(word)) {
      if (word != "solid") fail(word, "'solid'");
      rest_of_line();    // (the solid's name, possibly empty or several words)
      while (true) {
        if (!next(word)) fail("the end of the file", "'facet' or 'endsolid'");
        if (word == "endsolid") {
          rest_of_line();
          break;
        }
        if (word != "facet") fail(word, "'facet' or 'endsolid'");
        expect("normal");
        for (int k = 0; k < 3; k++) number("facet normal");    // checked, not kept
        expect("outer");
        expect("loop");
        for (int c = 0; c < 3; c++) {
          expect("vertex");
          for (int k = 0; k < 3; k++) xyz.push_back(number("vertex"));
        }
        expect("endloop");
        expect("endfacet");
      }
    }
    if (xyz.empty()) throw StlError(fmt::format("STL file {}: the file holds no triangle", path));
    return xyz;
  }

 private:
  const std::string &path;
  std::istringstream in;
  int line = 1;

  // The next word (counting the lines passed), false at the end.
  bool next(std::string &word)
  {
    word.clear();
    int c;
    while ((c = in.get()) != EOF && std::isspace(c))
      if (c == '\n') line++;
    if (c == EOF) return false;
    word.push_back((char) c);
    while ((c = in.peek()) != EOF && !std::isspace(c)) word.push_back((char) in.get());
    return true;
  }

  void rest_of_line()
  {
    int c;
    while ((c = in.get()) != EOF && c != '\n') {}
    if (c == '\n') line++;
  }

  [[noreturn]] void fail(const std::string &got, const std::string &wanted)
  {
    throw StlError(fmt::format("STL file {} line {}: expected {}, got '{}'", path, line, wanted, got));
  }

  void expect(const char *wanted)
  {
    std::string word;
    if (!next(word)) fail("the end of the file", fmt::format("'{}'", wanted));
    if (word != wanted) fail(word, fmt::format("'{}'", wanted));
  }

  double number(const char *what)
  {
    std::string word;
    if (!next(word)) fail("the end of the file", fmt::format("a number ({})", what));
    char *end = nullptr;
    errno = 0;
    const double value = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') fail(word, fmt::format("a number ({})", what));
    if (!std::isfinite(value) || errno == ERANGE)
      throw StlError(fmt::format("STL file {} line {}: {} coordinate '{}' is not a finite number",
                                 path, line, what, word));
    return value;
  }
};

}    // namespace

std::vector<double> ExaDEM::read_stl(const std::string &path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file) throw StlError(fmt::format("STL file {}: cannot open it: {}", path, std::strerror(errno)));
  std::ostringstream all;
  all << file.rdbuf();
  if (file.bad()) throw StlError(fmt::format("STL file {}: cannot read it", path));
  const std::string bytes = all.str();
  // A binary file may also start with "solid" (some writers put it in the header):
  // its size then matches its triangle count and it holds bytes that no text has.
  bool binary = bytes.compare(0, 5, "solid") != 0;
  if (!binary && bytes.size() >= HEADER) {
    const uint64_t count = little_u32(reinterpret_cast<const unsigned char *>(bytes.data()) + 80);
    binary = bytes.size() == HEADER + RECORD * count && bytes.find('\0') != std::string::npos;
  }
  if (binary) return read_binary(path, bytes);
  return AsciiReader(path, bytes).read();
}
