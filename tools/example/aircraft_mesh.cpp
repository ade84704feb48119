// Mesh building blocks of the example-aircraft generator (see aircraft_mesh.hpp).
#include "aircraft_mesh.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace example {

void Part::triFacing(int a, int b, int c, Vec3 outward) {
  const Vec3 n = cross(vertices[b] - vertices[a], vertices[c] - vertices[a]);
  if (dot(n, outward) >= 0)
    tri(a, b, c);
  else
    tri(a, c, b);
}

double Part::signedVolume() const {
  double v = 0;
  for (const auto& f : faces)
    v += dot(vertices[f[0]], cross(vertices[f[1]], vertices[f[2]]));
  return v / 6.0;
}

Part Part::mirroredZ(const std::string& newName) const {
  Part m{newName, vertices, faces};
  for (auto& p : m.vertices) p.z = -p.z;
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

std::vector<double> uniformAngles(int count, double start) {
  std::vector<double> a(count);
  for (int i = 0; i < count; ++i) a[i] = start + 2 * kPi * i / count;
  return a;
}

void revolve(Part& part, const std::vector<Ring>& rings, const std::vector<double>& angles) {
  const int n = static_cast<int>(angles.size());
  // One index row per ring; a pole is a single vertex repeated.
  std::vector<std::vector<int>> idx;
  for (const Ring& r : rings) {
    std::vector<int> row(n);
    const bool pole = r.ry == 0 && r.rz == 0;
    for (int j = 0; j < n; ++j) {
      if (pole && j > 0) {
        row[j] = row[0];
        continue;
      }
      row[j] = part.vertex({r.x, r.yc + r.ry * std::sin(angles[j]), r.zc + r.rz * std::cos(angles[j])});
    }
    idx.push_back(row);
  }
  // d/dprofile x d/dangle points away from the axis when the profile runs
  // from front to back, so (i,j) (i+1,j) (i+1,j+1) (i,j+1) is outward.
  for (size_t i = 0; i + 1 < rings.size(); ++i) {
    const auto& p = idx[i];
    const auto& q = idx[i + 1];
    for (int j = 0; j < n; ++j) {
      const int k = (j + 1) % n;
      if (p[j] != p[k] && q[j] != q[k])
        part.quad(p[j], q[j], q[k], p[k]);
      else if (p[j] == p[k])
        part.tri(p[j], q[j], q[k]);
      else
        part.tri(p[j], q[j], p[k]);
    }
  }
}

namespace {

// NACA 4-digit half-thickness with the closed-trailing-edge coefficient.
double halfThickness(double t, double x) {
  return 5 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
}

double camberLine(double m, double x) {
  const double p = 0.4;
  return x < p ? m / (p * p) * (2 * p * x - x * x) : m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
}

// Closed outline of 2n points: trailing edge (0), upper side towards the
// leading edge (1..n-1), leading edge (n), lower side back (n+1..2n-1).
std::vector<Vec3> sectionOutline(const Section& s, Vec3 c, Vec3 t, int n) {
  std::vector<Vec3> pts(2 * n);
  for (int i = 0; i <= n; ++i) {
    const double x = 0.5 * (1 + std::cos(kPi * i / n));  // cosine spacing: dense at both edges
    const double yc = camberLine(s.camber, x), yt = halfThickness(s.thickness, x);
    const Vec3 base = s.le + (x * s.chord) * c;
    pts[i] = base + ((yc + yt) * s.chord) * t;
    if (i > 0 && i < n) pts[2 * n - i] = base + ((yc - yt) * s.chord) * t;
  }
  return pts;
}

}  // namespace

void loft(Part& part, const std::vector<Section>& sections, Vec3 c, Vec3 t, int n) {
  std::vector<std::vector<int>> idx;
  for (const Section& s : sections) {
    std::vector<int> row;
    for (const Vec3& p : sectionOutline(s, c, t, n)) row.push_back(part.vertex(p));
    idx.push_back(row);
  }
  const int m = 2 * n;
  const Vec3 span = sections.back().le - sections.front().le;
  // Walking the outline from the trailing edge over the upper side goes along
  // -c; with (c, t, span) right-handed, (-c) x span = +t, i.e. outward there.
  const bool rightHanded = dot(cross(c, t), span) > 0;
  for (size_t k = 0; k + 1 < sections.size(); ++k) {
    for (int i = 0; i < m; ++i) {
      const int a = idx[k][i], b = idx[k][(i + 1) % m], cc = idx[k + 1][(i + 1) % m], d = idx[k + 1][i];
      if (rightHanded)
        part.quad(a, b, cc, d);
      else
        part.quad(a, d, cc, b);
    }
  }
  // Flat caps: a strip between matching upper and lower points, which is
  // valid for any section whose upper side stays above its lower side.
  const Vec3 spanDir = (1.0 / std::sqrt(dot(span, span))) * span;
  for (int end = 0; end < 2; ++end) {
    const auto& r = end == 0 ? idx.front() : idx.back();
    const Vec3 out = end == 0 ? -1.0 * spanDir : spanDir;
    part.triFacing(r[0], r[1], r[m - 1], out);
    for (int i = 1; i + 1 < n; ++i) {
      part.triFacing(r[i], r[i + 1], r[m - i - 1], out);
      part.triFacing(r[i], r[m - i - 1], r[m - i], out);
    }
    part.triFacing(r[n - 1], r[n], r[n + 1], out);
  }
}

std::vector<double> cylinderSkin(Part& skin, double r, double x0, double x1, double aStart,
                                 double maxStep, const std::vector<Cutout>& cutouts) {
  const double eps = 1e-9;
  std::vector<double> bounds{aStart, aStart + 2 * kPi};
  for (const Cutout& c : cutouts) {
    if (c.a0 < aStart || c.a1 > aStart + 2 * kPi || c.x0 <= x0 || c.x1 >= x1 || c.a0 >= c.a1 || c.x0 >= c.x1)
      throw std::logic_error("cut-out outside the skin: " + c.part->name);
    bounds.push_back(c.a0);
    bounds.push_back(c.a1);
  }
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end(), [&](double a, double b) { return b - a < eps; }),
               bounds.end());

  auto at = [r](double x, double a) { return Vec3{x, r * std::sin(a), r * std::cos(a)}; };
  std::vector<double> ring;
  for (size_t b = 0; b + 1 < bounds.size(); ++b) {
    const double b0 = bounds[b], b1 = bounds[b + 1];
    const int steps = static_cast<int>(std::ceil((b1 - b0) / maxStep - eps));
    std::vector<double> ang(steps + 1);
    for (int j = 0; j <= steps; ++j) ang[j] = b0 + (b1 - b0) * j / steps;
    ring.insert(ring.end(), ang.begin(), ang.end() - 1);

    // The cut-outs covering this band, in axial order, and the stations
    // they need. Neighbouring cut-outs must leave skin between them, so that
    // every skin vertex is used and every hole has a skin border.
    std::vector<const Cutout*> cuts;
    for (const Cutout& c : cutouts)
      if (c.a0 <= b0 + eps && c.a1 >= b1 - eps) cuts.push_back(&c);
    std::sort(cuts.begin(), cuts.end(), [](const Cutout* p, const Cutout* q) { return p->x0 < q->x0; });
    std::vector<double> st{x0};
    for (const Cutout* c : cuts) {
      if (c->x0 <= st.back() + 1e-3) throw std::logic_error("overlapping cut-outs at " + c->part->name);
      st.push_back(c->x0);
      st.push_back(c->x1);
    }
    st.push_back(x1);

    // The band's own skin vertices (a CAD face: not shared with neighbours).
    std::vector<std::vector<int>> grid(st.size(), std::vector<int>(ang.size()));
    for (size_t i = 0; i < st.size(); ++i)
      for (size_t j = 0; j < ang.size(); ++j) grid[i][j] = skin.vertex(at(st[i], ang[j]));
    for (size_t i = 0; i + 1 < st.size(); ++i) {
      // Odd intervals are the cut-outs (stations x0, c0.x0, c0.x1, c1.x0, ...).
      Part* owner = i % 2 == 1 ? cuts[i / 2]->part : &skin;
      for (size_t j = 0; j + 1 < ang.size(); ++j) {
        if (owner == &skin) {
          skin.quad(grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]);
        } else {
          const int a = owner->vertex(at(st[i], ang[j])), b = owner->vertex(at(st[i + 1], ang[j]));
          const int c = owner->vertex(at(st[i + 1], ang[j + 1])), d = owner->vertex(at(st[i], ang[j + 1]));
          owner->quad(a, b, c, d);
        }
      }
    }
  }
  return ring;
}

namespace {

// "%.6f" with negative zero printed as zero, so that the output does not
// depend on the sign of a rounding residue.
void putNumber(std::FILE* f, double v) {
  if (std::fabs(v) < 5e-7) v = 0.0;
  std::fprintf(f, " %.6f", v);
}

}  // namespace

bool writeObj(const std::string& path, const std::vector<const Part*>& parts,
              const std::vector<std::string>& headerLines) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  for (const auto& line : headerLines) std::fprintf(f, "# %s\n", line.c_str());
  long base = 1;
  for (const Part* p : parts) {
    std::fprintf(f, "g %s\n", p->name.c_str());
    for (const Vec3& v : p->vertices) {
      std::fputc('v', f);
      putNumber(f, v.x);
      putNumber(f, v.y);
      putNumber(f, v.z);
      std::fputc('\n', f);
    }
    for (const auto& t : p->faces) std::fprintf(f, "f %ld %ld %ld\n", base + t[0], base + t[1], base + t[2]);
    base += static_cast<long>(p->vertices.size());
  }
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  return std::fclose(f) == 0 && ok;
}

}  // namespace example
