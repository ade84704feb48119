// make_example_aircraft: writes the bundled example airliner,
// data/example/aircraft.obj, a labelled wide-body twin with A330-200-like
// proportions (58 m long, 5.64 m fuselage diameter).
//
// The output is committed so that the demo and the tests need nothing
// generated first; tests/example checks that this program still reproduces
// it byte for byte. Change a dimension here, then regenerate with
//   cmake --build build --target regenerate_example_aircraft
// and commit both.
//
// The mesh imitates a CAD export rather than a clean model: one group per
// part, each with its own vertices; long thin fuselage panels with
// T-junctions between bands; windows and doors as separate skin patches that
// fill holes in the skin; wings, stabilizers, pylons and winglets as closed
// solids whose roots sit inside the surface they join. See aircraft_mesh.hpp
// for the axis convention (x aft from the nose tip, y up, z to the left wing).
#include <cmath>
#include <cstdio>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "aircraft_mesh.hpp"

using namespace example;

namespace {

// ---- Fuselage ---------------------------------------------------------------
constexpr double kRadius = 2.82;         // constant section: 5.64 m diameter
constexpr double kNoseLength = 7.0;      // nose tip to the constant section
constexpr double kRadomeLength = 2.4;    // the radome is the front of the nose
constexpr double kNoseDroop = 0.5;       // the nose tip sits below the axis
constexpr double kCylinderEnd = 44.0;    // constant section ends, tail cone starts
constexpr double kLength = 58.0;         // nose tip to APU exhaust
constexpr double kTailEndRadius = 0.35;  // APU exhaust
constexpr double kTailRise = 1.9;        // upsweep: tail end centre above the axis
constexpr double kMaxStep = deg(3);      // skin facet angle (1 mm chord sag)
constexpr double kSkinStart = deg(-60);  // angular seam of the skin, clear of any cut-out

// ---- Cut-outs (sizes from the issue: windows 0.25 x 0.35 m at 0.53 m pitch,
// doors 1.07 x 1.93 m, cargo doors 2.7 x 1.7 m) ---------------------------------
constexpr double kWindowWidth = 0.25, kWindowHeight = 0.35, kWindowPitch = 0.53;
constexpr double kWindowRowY[2] = {0.35, 1.45};  // centre heights: lower, upper row
constexpr double kDoorWidth = 1.07, kDoorHeight = 1.93, kDoorY = 0.25;
constexpr double kDoorX[4] = {10.3, 19.4, 34.6, 42.0};  // ahead of and behind the wing
constexpr double kCargoLength = 2.7, kCargoWidth = 1.7;
constexpr double kCargoX[2] = {12.6, 39.6};  // clear of the wing-to-body fairing
constexpr double kWindowDoorGap = 0.35;      // skin left between a door and a window

// ---- Wing (left; the right one is its mirror image) --------------------------
constexpr double kWingRootZ = 0.5, kWingRootY = -1.55;  // low wing, root inside the skin
constexpr double kDihedral = deg(5), kSweep = deg(31);  // leading-edge sweep
constexpr double kWingLeX = 20.5;
constexpr double kKinkZ = 9.6, kTipZ = 29.3;
constexpr double kRootChord = 12.5, kKinkChord = 7.3, kTipChord = 2.4;
constexpr double kEngineZ = 9.4;

double wingY(double z) { return kWingRootY + (z - kWingRootZ) * std::tan(kDihedral); }
double wingLeX(double z) { return kWingLeX + (z - kWingRootZ) * std::tan(kSweep); }
double wingChord(double z) {
  if (z <= kKinkZ) return kRootChord + (kKinkChord - kRootChord) * (z - kWingRootZ) / (kKinkZ - kWingRootZ);
  return kKinkChord + (kTipChord - kKinkChord) * (z - kKinkZ) / (kTipZ - kKinkZ);
}

// Fuselage profile: an elliptic nose (drooping tip), the constant section,
// and a tail cone whose radius shrinks as 1 - t^1.8 while its centre rises as
// t^2, both with zero slope where they meet the constant section.
Ring noseRing(double u) {
  const double r = kRadius * std::sin(u);
  const double yc = -kNoseDroop * std::cos(u) * std::cos(u);
  return {kNoseLength * (1 - std::cos(u)), yc, 0, r, r};
}
Ring tailRing(double t) {
  const double r = kTailEndRadius + (kRadius - kTailEndRadius) * (1 - std::pow(t, 1.8));
  return {kCylinderEnd + (kLength - kCylinderEnd) * t, kTailRise * t * t, 0, r, r};
}

struct Aircraft {
  std::deque<Part> parts;  // a deque keeps references valid while parts are added
  Part& add(const std::string& name) {
    parts.push_back(Part{name, {}, {}});
    return parts.back();
  }
  void addMirror(const Part& left, const std::string& rightName) { parts.push_back(left.mirroredZ(rightName)); }
};

// Skin, windows, doors, radome and tail cone: together one closed surface.
void buildFuselage(Aircraft& ac) {
  Part& radome = ac.add("nose_radome");
  Part& skin = ac.add("fuselage");
  Part& tail = ac.add("tail_cone");
  std::vector<Cutout> cuts;
  // Left side around a = 0, right side mirrored around a = pi.
  auto bothSides = [&](Part& left, Part& right, double x0, double x1, double yc, double height) {
    const double ac0 = std::asin(yc / kRadius), half = 0.5 * height / kRadius;
    cuts.push_back({&left, x0, x1, ac0 - half, ac0 + half});
    cuts.push_back({&right, x0, x1, kPi - ac0 - half, kPi - ac0 + half});
  };
  const char* rowName[2] = {"lower", "upper"};
  for (int row = 0; row < 2; ++row) {
    Part& left = ac.add(std::string("window_left_") + rowName[row]);
    Part& right = ac.add(std::string("window_right_") + rowName[row]);
    for (double x = 8.3; x + 0.5 * kWindowWidth < kCylinderEnd - 0.6; x += kWindowPitch) {
      bool nearDoor = false;
      for (double d : kDoorX)
        nearDoor = nearDoor || std::fabs(x - d) < 0.5 * (kDoorWidth + kWindowWidth) + kWindowDoorGap;
      if (!nearDoor)
        bothSides(left, right, x - 0.5 * kWindowWidth, x + 0.5 * kWindowWidth, kWindowRowY[row], kWindowHeight);
    }
  }
  for (int i = 0; i < 4; ++i) {
    Part& left = ac.add("door_left_" + std::to_string(i + 1));
    Part& right = ac.add("door_right_" + std::to_string(i + 1));
    bothSides(left, right, kDoorX[i] - 0.5 * kDoorWidth, kDoorX[i] + 0.5 * kDoorWidth, kDoorY, kDoorHeight);
  }
  const char* cargoName[2] = {"cargo_door_fwd", "cargo_door_aft"};
  for (int i = 0; i < 2; ++i) {
    Part& door = ac.add(cargoName[i]);
    const double half = 0.5 * kCargoWidth / kRadius;
    cuts.push_back({&door, kCargoX[i] - 0.5 * kCargoLength, kCargoX[i] + 0.5 * kCargoLength, 1.5 * kPi - half,
                    1.5 * kPi + half});
  }
  const std::vector<double> angles = cylinderSkin(skin, kRadius, kNoseLength, kCylinderEnd, kSkinStart, kMaxStep, cuts);

  // Curved sections are sampled where the curvature is, on the skin's own
  // ring angles, so their rings meet the skin and each other vertex to vertex.
  const double uRadome = std::acos(1 - kRadomeLength / kNoseLength);
  std::vector<Ring> front{{0, -kNoseDroop, 0, 0, 0}}, back;
  for (int i = 1; i <= 12; ++i) front.push_back(noseRing(uRadome * i / 12));
  revolve(radome, front, angles);
  std::vector<Ring> nose;
  for (int i = 0; i <= 12; ++i) nose.push_back(noseRing(uRadome + (0.5 * kPi - uRadome) * i / 12));
  revolve(skin, nose, angles);
  for (int i = 0; i <= 18; ++i) back.push_back(tailRing(i / 18.0));
  back.push_back({kLength, kTailRise, 0, 0, 0});  // flat APU exhaust disc
  revolve(tail, back, angles);
}

// Elliptic body between x0 and x1 with semi-axes ry, rz at its middle.
void ellipsoid(Part& part, double x0, double x1, double yc, double zc, double ry, double rz, int rings, int around) {
  std::vector<Ring> rs;
  for (int i = 0; i <= rings; ++i) {
    const double u = kPi * i / rings, s = (i == 0 || i == rings) ? 0.0 : std::sin(u);
    rs.push_back({0.5 * (x0 + x1) - 0.5 * (x1 - x0) * std::cos(u), yc, zc, ry * s, rz * s});
  }
  revolve(part, rs, uniformAngles(around));
}

void buildWingSide(Aircraft& ac) {
  const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
  auto wingSection = [](double z, double t) {
    return Section{{wingLeX(z), wingY(z), z}, wingChord(z), t, 0.02};
  };
  Part& wing = ac.add("wing_left");
  loft(wing, {wingSection(kWingRootZ, 0.15), wingSection(kKinkZ, 0.12), wingSection(kTipZ, 0.10)}, X, Y, 48);

  // Winglet: horizontal sections rising from inside the wing tip, canted out.
  Part& winglet = ac.add("winglet_left");
  const double wz = 29.05, wy = wingY(wz) + 0.02;
  loft(winglet, {{{38.0, wy, wz}, 1.7, 0.09, 0}, {{40.3, wy + 2.6, 29.5}, 0.75, 0.08, 0}}, X, -1.0 * Z, 20);

  // Engine nacelle, a body of revolution: spinner, fan face, inlet wall,
  // lip, cowl, nozzle exit, exhaust cone. Hangs clear below the wing.
  Part& engine = ac.add("engine_left");
  const double ey = wingY(kEngineZ) - 0.55 - 1.50, ex = wingLeX(kEngineZ) - 4.0;
  const double prof[][2] = {{0.25, 0.00}, {0.42, 0.26}, {0.60, 0.40}, {0.60, 1.16}, {0.35, 1.19}, {0.12, 1.23},
                            {0.03, 1.26}, {0.00, 1.30}, {0.03, 1.34}, {0.12, 1.38}, {0.40, 1.43}, {0.90, 1.48},
                            {1.50, 1.50}, {2.30, 1.50}, {3.10, 1.46}, {3.90, 1.39}, {4.70, 1.26}, {5.60, 1.02},
                            {5.60, 0.62}, {6.00, 0.48}, {6.40, 0.28}, {6.80, 0.00}};
  std::vector<Ring> rings;
  for (const auto& p : prof) rings.push_back({ex + p[0], ey, kEngineZ, p[1], p[1]});
  revolve(engine, rings, uniformAngles(64));

  // Pylon: from inside the nacelle (behind the fan face) up into the wing.
  Part& pylon = ac.add("pylon_left");
  loft(pylon, {{{ex + 1.35, ey + 0.75, kEngineZ}, 4.0, 0.14, 0}, {{wingLeX(kEngineZ) + 0.3, wingY(kEngineZ), kEngineZ}, 3.6, 0.15, 0}},
       X, Z, 16);

  ac.addMirror(wing, "wing_right");
  ac.addMirror(winglet, "winglet_right");
  ac.addMirror(engine, "engine_right");
  ac.addMirror(pylon, "pylon_right");
}

void buildTail(Aircraft& ac) {
  const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
  // Root sections lie inside the tail cone, so that each surface crosses the
  // cone along a closed outline (tests/example checks the roots).
  Part& fin = ac.add("vertical_stabilizer");
  loft(fin, {{{45.8, 1.5, 0}, 9.6, 0.12, 0}, {{45.8 + 10.0 * std::tan(deg(38)), 11.5, 0}, 3.4, 0.10, 0}}, X, Z, 32);
  Part& hs = ac.add("horizontal_stabilizer_left");
  loft(hs, {{{50.0, 0.85, 0.35}, 6.2, 0.11, 0}, {{50.0 + 9.25 * std::tan(deg(35)), 0.85 + 9.25 * std::tan(deg(6)), 9.7}, 2.3, 0.09, 0}},
       X, Y, 32);
  ac.addMirror(hs, "horizontal_stabilizer_right");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: make_example_aircraft OUTPUT.obj\n"
                         "Writes the climbcover example airliner (see data/example/README.md).\n");
    return 2;
  }
  Aircraft ac;
  buildFuselage(ac);
  // Wing-to-body fairing: a flattened ellipsoid around the wing root that
  // bulges below and beside the skin; its upper half is inside the fuselage.
  ellipsoid(ac.add("wing_fairing"), 16.0, 37.0, -1.75, 0.0, 1.55, 3.0, 36, 64);
  buildWingSide(ac);
  buildTail(ac);
  // Anti-collision beacons, half sunk into the skin: small parts that the
  // rules drop, so that the example exercises dropping too.
  ellipsoid(ac.add("light_beacon_top"), 26.84, 27.16, kRadius - 0.04, 0, 0.13, 0.13, 6, 12);
  ellipsoid(ac.add("light_beacon_bottom"), 14.84, 15.16, -kRadius + 0.04, 0, 0.13, 0.13, 6, 12);

  // Self-check: every closed part is wound outward. The fuselage parts are
  // open one by one but close together.
  const std::vector<std::string> skinPrefixes{"nose_radome", "fuselage", "tail_cone", "window", "door", "cargo"};
  double skinVolume = 0;
  std::vector<const Part*> out;
  for (const Part& p : ac.parts) {
    bool isSkin = false;
    for (const auto& s : skinPrefixes) isSkin = isSkin || p.name.compare(0, s.size(), s) == 0;
    if (isSkin)
      skinVolume += p.signedVolume();
    else if (p.signedVolume() <= 0)
      throw std::logic_error("inward winding in " + p.name);
    out.push_back(&p);
  }
  if (skinVolume <= 0) throw std::logic_error("inward winding in the fuselage skin");

  const std::vector<std::string> header{
      "climbcover example aircraft: a labelled wide-body twin airliner.",
      "Generated by tools/example/make_example_aircraft; do not edit, regenerate.",
      "Metres. x along the fuselage axis from the nose tip (0) to the tail (58),",
      "y up, z towards the left wing; the fuselage axis is y = z = 0.",
      "One group per part; labels come from part names via data/example/rules.yaml."};
  if (!writeObj(argv[1], out, header)) {
    std::fprintf(stderr, "make_example_aircraft: cannot write %s\n", argv[1]);
    return 1;
  }
  size_t nv = 0, nf = 0;
  for (const Part* p : out) {
    std::printf("%-30s %7zu vertices %7zu triangles\n", p->name.c_str(), p->vertices.size(), p->faces.size());
    nv += p->vertices.size();
    nf += p->faces.size();
  }
  std::printf("%-30s %7zu vertices %7zu triangles\n", "total", nv, nf);
  return 0;
}
