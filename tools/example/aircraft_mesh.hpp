// Mesh building blocks of the example-aircraft generator.
//
// Standard C++17 only: the generator has no dependencies, so that it builds
// anywhere and its committed output (data/example/aircraft.obj) can be
// regenerated and compared byte for byte. Everything here is deterministic:
// fixed iteration order, no hashing, fixed number formatting.
//
// Axis convention of the whole generator: x from the nose tip (0) to the tail,
// y up, z towards the left wing. Around the fuselage axis a point at angle `a`
// is (x, yc + ry sin a, zc + rz cos a): a = 0 is the left side, pi/2 the top,
// pi the right side, 3pi/2 the belly.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace example {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double d) { return d * kPi / 180.0; }

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// One OBJ group ("g name"). Parts never share vertices with each other, and a
// part adds fresh vertices for every surface patch it is built from, as CAD
// exporters do face by face: duplicated vertices are part of what the
// importer must cope with, so the example has them on purpose.
struct Part {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> faces;  // 0-based into `vertices`

  int vertex(Vec3 p) {
    vertices.push_back(p);
    return static_cast<int>(vertices.size()) - 1;
  }
  void tri(int a, int b, int c) { faces.push_back({a, b, c}); }
  // a, b, c, d counter-clockwise seen from outside.
  void quad(int a, int b, int c, int d) {
    tri(a, b, c);
    tri(a, c, d);
  }
  // Adds the triangle with its normal on the side of `outward`.
  void triFacing(int a, int b, int c, Vec3 outward);
  // Sum of signed tetrahedron volumes: positive for a closed, outward-wound
  // solid.
  double signedVolume() const;
  // The part reflected through the plane z = 0 (left side to right side),
  // with its winding reversed so that it stays outward.
  Part mirroredZ(const std::string& newName) const;
};

// A cross-section ring of a body of revolution (or of an elliptic body):
// ry = rz = 0 makes a pole (nose tip, end cap centre).
struct Ring {
  double x, yc, zc, ry, rz;
};

// Surface through consecutive rings (x need not increase: an engine inlet
// turns back), sampled at the given angles, which must increase over less
// than a full turn; the last column connects back to the first. Outward when
// the profile runs from front to back with the body on the axis side.
void revolve(Part& part, const std::vector<Ring>& rings, const std::vector<double>& angles);

std::vector<double> uniformAngles(int count, double start = 0.0);

// A lifting-surface section: leading edge point, chord length, thickness and
// maximum camber as fractions of the chord (NACA 4-digit shape, camber
// maximum at 40 % chord, closed trailing edge).
struct Section {
  Vec3 le;
  double chord, thickness, camber;
};

// A closed solid lofted through the sections with straight rulings, as a CAD
// export of a straight-tapered wing gives it: long spanwise triangles. Each
// section lies in the plane spanned by chordDir and thickDir (unit vectors;
// the positive camber side is +thickDir). The first and last sections are
// closed with flat caps. `perSide` points sample each of the two sides.
void loft(Part& part, const std::vector<Section>& sections, Vec3 chordDir, Vec3 thickDir,
          int perSide);

// A window or door: the patch of fuselage skin between axial stations x0 < x1
// and angles a0 < a1, written to `part` instead of to the skin.
struct Cutout {
  Part* part;
  double x0, x1, a0, a1;
};

// The constant-section fuselage skin (radius r, x0..x1) with its cut-outs.
// The circumference is split into angular bands at every cut-out edge; a band
// uses only the axial stations its own cut-outs need, so a plain band is one
// panel x0..x1 long, and the seams between bands carry T-junctions. Cut-out
// patches reuse the band's exact vertex positions, so they fill their holes
// exactly. Bands are subdivided to at most maxStep radians. Returns the ring
// angles (from aStart, increasing, one turn) so that the adjoining nose and
// tail sections can use the same ones and meet the skin without cracks.
std::vector<double> cylinderSkin(Part& skin, double r, double x0, double x1, double aStart,
                                 double maxStep, const std::vector<Cutout>& cutouts);

// Writes the parts as Wavefront OBJ: a header comment, then per part
// "g name", its vertices ("v %.6f %.6f %.6f") and faces (1-based, global).
bool writeObj(const std::string& path, const std::vector<const Part*>& parts,
              const std::vector<std::string>& headerLines);

}  // namespace example
