#include "core/affordance/PartShapes.h"

#include <algorithm>
#include <cmath>

namespace adarpg {
namespace {

using Vec = Eigen::Vector3f;
using Iso = Eigen::Isometry3f;
constexpr float kPi = 3.14159265f;

struct Rng {
  std::mt19937_64& g;
  float u(float a, float b) { return std::uniform_real_distribution<float>(a, b)(g); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(g); }
  bool coin(float p = 0.5f) { return u(0, 1) < p; }
};

Iso at(const Vec& t, const Eigen::Matrix3f& R = Eigen::Matrix3f::Identity()) {
  Iso T = Iso::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}
Eigen::Matrix3f rotX(float a) { return Eigen::AngleAxisf(a, Vec::UnitX()).toRotationMatrix(); }
Eigen::Matrix3f rotY(float a) { return Eigen::AngleAxisf(a, Vec::UnitY()).toRotationMatrix(); }
Eigen::Matrix3f rotZ(float a) { return Eigen::AngleAxisf(a, Vec::UnitZ()).toRotationMatrix(); }

PartPrimitive box(const Vec& centre, const Vec& half, const Eigen::Matrix3f& R = Eigen::Matrix3f::Identity()) {
  return {PartPrimitive::Box, at(centre, R), half};
}
PartPrimitive cyl(const Vec& centre, float r, float halfLen, const Eigen::Matrix3f& R = Eigen::Matrix3f::Identity()) {
  return {PartPrimitive::Cylinder, at(centre, R), Vec(r, r, halfLen)};
}
PartPrimitive sphere(const Vec& centre, float r) { return {PartPrimitive::Sphere, at(centre), Vec(r, r, r)}; }
PartPrimitive arc(const Vec& centre, float R, float r, float halfAngle) {
  return {PartPrimitive::TorusArc, at(centre), Vec(R, r, halfAngle)};
}

// ---- part kinds (build frame: surface on top, +z; the part sits on z = 0) ----

void roundCap(Rng& /*r*/, PartShape& s, float radius, float height) {
  s.parts.push_back(cyl({0, 0, height / 2}, radius, height / 2));
}
void flutedCap(Rng& r, PartShape& s, float radius, float height) {
  roundCap(r, s, radius, height);
  const int ribs = 8 + r.pick(10);
  const float rib = r.u(0.0015f, 0.003f);
  for (int i = 0; i < ribs; ++i) {
    const float a = 2 * kPi * i / ribs;
    s.parts.push_back(
        box({radius * std::cos(a), radius * std::sin(a), 0.45f * height}, {rib, rib, 0.45f * height}, rotZ(a)));
  }
}
void wingedKnob(Rng& r, PartShape& s, float radius, float height) {
  s.parts.push_back(cyl({0, 0, 0.3f * height}, radius, 0.3f * height));
  s.parts.push_back(box({0, 0, 0.75f * height}, {0.9f * radius, r.u(0.002f, 0.005f), 0.25f * height}));
}
void barHandle(Rng& r, PartShape& s, bool posts) {
  const float L = r.u(0.06f, 0.16f), w = r.u(0.012f, 0.03f), h = r.u(0.012f, 0.03f);
  const float stand = posts ? r.u(0.015f, 0.04f) : 0.0f;
  if (r.coin())
    s.parts.push_back(box({0, 0, stand + h / 2}, {w / 2, L / 2, h / 2}));
  else
    s.parts.push_back(cyl({0, 0, stand + h / 2}, h / 2, L / 2, rotX(kPi / 2)));
  if (posts)
    for (int i = -1; i <= 1; i += 2)
      s.parts.push_back(cyl({0, i * 0.4f * L, stand / 2}, 0.35f * std::min(w, h), stand / 2));
}
void arcHandle(Rng& r, PartShape& s) {
  const float R = r.u(0.025f, 0.06f), tube = r.u(0.005f, 0.011f), half = r.u(0.35f, 0.5f) * kPi;
  // The arc's top at z = R + tube above its centre; its feet reach z = 0.
  const float zc = -R * std::cos(half);
  PartPrimitive a = arc({0, 0, zc}, R, tube, half);
  a.pose.linear() = rotZ(kPi / 2); // span along y, like a bar
  s.parts.push_back(a);
}
void leverHandle(Rng& r, PartShape& s) {
  const float rose = r.u(0.015f, 0.03f), roseH = r.u(0.005f, 0.012f);
  const float neck = r.u(0.02f, 0.05f), L = r.u(0.07f, 0.14f), t = r.u(0.01f, 0.024f);
  // A round rose, or the oblong escutcheon plate of many window and door levers, long along the lever.
  if (r.coin())
    s.parts.push_back(cyl({0, 0, roseH / 2}, rose, roseH / 2));
  else
    s.parts.push_back(box({0, 0, roseH / 2}, {r.u(0.6f, 0.9f) * rose, r.u(1.2f, 1.8f) * rose, roseH / 2}));
  s.parts.push_back(cyl({0, 0, roseH + neck / 2}, 0.4f * rose, neck / 2));
  // A lever from its pivot (door and window levers), or a T grip centred on the spindle.
  const float along = r.coin(0.3f) ? 0.0f : L / 2 - 0.4f * rose;
  s.parts.push_back(box({0, along, roseH + neck + t / 2}, {t / 2 + r.u(0.0f, 0.004f), L / 2, t / 2}));
}

/// Puts a front-mounted knob on a spindle standing off its mounting face (door and window
/// knobs), sometimes with a back plate: the part's primitives move out by the spindle length.
void onSpindle(Rng& r, PartShape& s, float knobRadius) {
  const float len = r.u(0.01f, 0.035f), rad = std::min(r.u(0.005f, 0.009f), 0.6f * knobRadius);
  for (auto& p : s.parts) p.pose.translation().z() += len;
  s.parts.push_back(cyl({0, 0, len / 2}, rad, len / 2));
  if (r.coin()) {
    const float t = r.u(0.003f, 0.006f);
    if (r.coin())
      s.parts.push_back(cyl({0, 0, t / 2}, r.u(1.3f, 1.8f) * rad + 0.004f, t / 2));
    else
      s.parts.push_back(box({0, 0, t / 2}, {r.u(0.012f, 0.03f), r.u(0.01f, 0.02f), t / 2}));
  }
}
/// A pot's side handle: a flat lug standing out from the pot's wall (along +x), gripped from
/// above; square-ended or rounded at its tip.
void sideLug(Rng& r, PartShape& s) {
  const float out = r.u(0.03f, 0.06f), wide = r.u(0.02f, 0.045f), h = r.u(0.01f, 0.02f);
  s.parts.push_back(box({out / 2, 0, h / 2}, {out / 2, wide / 2, h / 2}));
  if (r.coin()) s.parts.push_back(cyl({out, 0, h / 2}, wide / 2, h / 2));
}
void button(Rng& r, PartShape& s) {
  const float h = r.u(0.004f, 0.012f);
  if (r.coin())
    s.parts.push_back(cyl({0, 0, h / 2}, r.u(0.006f, 0.02f), h / 2));
  else
    s.parts.push_back(box({0, 0, h / 2}, {r.u(0.006f, 0.02f), r.u(0.006f, 0.02f), h / 2}));
}
void rockerSwitch(Rng& r, PartShape& s) {
  const float w = r.u(0.01f, 0.02f), l = r.u(0.015f, 0.03f), h = r.u(0.004f, 0.01f);
  s.parts.push_back(box({0, 0, h / 2}, {w, l, h / 2}));
  s.parts.push_back(box({0, 0, h + 0.004f}, {0.8f * w, 0.8f * l, 0.004f}, rotX(r.u(-0.25f, 0.25f))));
}
void toggleSwitch(Rng& r, PartShape& s) {
  const float plate = r.u(0.01f, 0.02f), lever = r.u(0.01f, 0.025f);
  s.parts.push_back(box({0, 0, 0.002f}, {plate, plate, 0.002f}));
  const float tilt = r.u(-0.5f, 0.5f);
  s.parts.push_back(cyl({0, std::sin(tilt) * lever / 2, 0.004f + std::cos(tilt) * lever / 2}, r.u(0.002f, 0.004f),
                        lever / 2, rotX(-tilt)));
}
void lidWithKnob(Rng& r, PartShape& s) {
  const float R = r.u(0.06f, 0.12f), h = r.u(0.008f, 0.02f);
  s.parts.push_back(cyl({0, 0, h / 2}, R, h / 2));
  const float kh = r.u(0.012f, 0.03f);
  if (r.coin())
    s.parts.push_back(cyl({0, 0, h + kh / 2}, r.u(0.012f, 0.025f), kh / 2));
  else
    s.parts.push_back(sphere({0, 0, h + 0.6f * kh}, 0.6f * kh + 0.004f));
}
void faucetLever(Rng& r, PartShape& s) {
  const float base = r.u(0.015f, 0.025f), bh = r.u(0.015f, 0.03f), L = r.u(0.05f, 0.1f), t = r.u(0.006f, 0.012f);
  s.parts.push_back(cyl({0, 0, bh / 2}, base, bh / 2));
  s.parts.push_back(box({L / 2 - base, 0, bh + t / 2}, {L / 2, r.u(0.006f, 0.012f), t / 2}, rotY(-r.u(0.0f, 0.2f))));
}
void toasterLever(Rng& r, PartShape& s) {
  const float w = r.u(0.015f, 0.03f), l = r.u(0.025f, 0.05f), h = r.u(0.01f, 0.02f);
  s.parts.push_back(box({0, 0, h / 2}, {w / 2, l / 2, h / 2}));
}
void penCap(Rng& r, PartShape& s) {
  // Slim ballpoint caps to stubby marker caps (height 2 to 12 radii).
  const float R = r.u(0.004f, 0.013f), H = r.u(0.03f, 0.06f);
  s.parts.push_back(cyl({0, 0, H / 2}, R, H / 2));
  if (r.coin(0.7f)) s.parts.push_back(box({R + 0.0015f, 0, 0.6f * H}, {0.0015f, r.u(0.002f, 0.003f), 0.35f * H}));
  // A domed top, a flat finial (the clicker stub of many caps) or a plain end.
  const float top = r.u(0, 1);
  if (top < 0.35f)
    s.parts.push_back(sphere({0, 0, H}, 0.9f * R));
  else if (top < 0.7f) {
    const float h = r.u(0.003f, 0.008f);
    s.parts.push_back(cyl({0, 0, H + h / 2}, r.u(0.4f, 0.7f) * R, h / 2));
  }
}

/// Object context for the whole-object baseline: the body the part is mounted on, below
/// (build frame z < 0) the part.
void addBody(Rng& r, PartShape& s) {
  if (s.facesFront) { // a door, panel or appliance front behind the part
    const float W = r.u(0.25f, 0.6f), H = r.u(0.25f, 0.6f), T = r.u(0.02f, 0.2f);
    s.body.push_back(box({r.u(-0.1f, 0.1f), r.u(-0.1f, 0.1f), -T / 2}, {H / 2, W / 2, T / 2}));
  } else if (s.kind == "pen_cap") {
    const float R = s.parts.front().size.x();
    s.body.push_back(cyl({0, 0, -0.06f}, 0.9f * R, 0.06f));
    s.body.push_back(cyl({0.0f, 0, -0.12f - 0.04f}, r.u(0.025f, 0.04f), 0.04f)); // holder
  } else if (s.kind == "side_lug") { // the pot's wall beside the lug, its rim a little above it
    const float R = r.u(0.08f, 0.14f), H = r.u(0.1f, 0.2f);
    s.body.push_back(cyl({-R + 0.001f, 0, r.u(0.01f, 0.03f) - H / 2}, R, H / 2));
  } else { // a bottle, pot, faucet or appliance body below
    const float R = r.u(0.04f, 0.14f), H = r.u(0.06f, 0.25f);
    s.body.push_back(cyl({r.u(-0.3f, 0.3f) * R, 0, -H / 2}, R, H / 2));
  }
}

void makeKind(Rng& r, PartShape& s) {
  const std::string& k = s.kind;
  const bool knob = k == "round_knob" || k == "fluted_knob" || k == "winged_knob";
  const float radius = r.u(0.01f, k == "winged_knob" ? 0.025f : 0.03f);
  if (k == "round_cap" || k == "round_knob")
    roundCap(r, s, radius, r.u(0.01f, 0.035f));
  else if (k == "fluted_cap" || k == "fluted_knob")
    flutedCap(r, s, radius, r.u(0.012f, 0.035f));
  else if (k == "winged_knob")
    wingedKnob(r, s, radius, r.u(0.015f, 0.035f));
  else if (k == "bar_handle")
    barHandle(r, s, r.coin(s.facesFront ? 0.8f : 0.4f));
  else if (k == "arc_handle")
    arcHandle(r, s);
  else if (k == "lever_handle")
    leverHandle(r, s);
  else if (k == "side_lug")
    sideLug(r, s);
  else if (k == "button")
    button(r, s);
  else if (k == "rocker_switch")
    rockerSwitch(r, s);
  else if (k == "toggle_switch")
    toggleSwitch(r, s);
  else if (k == "lid")
    lidWithKnob(r, s);
  else if (k == "lever")
    faucetLever(r, s);
  else if (k == "toaster_lever")
    toasterLever(r, s);
  else if (k == "pen_cap")
    penCap(r, s);
  if (knob && s.facesFront && r.coin(0.6f)) onSpindle(r, s, radius);
}

struct KindChoice {
  const char* kind;
  bool front;
};

std::vector<KindChoice> kindsOf(const std::string& c) {
  // Doors and windows also have turn knobs (a window's often winged), on spindles as other front knobs.
  if (c == "Window") return {{"lever_handle", true}, {"bar_handle", true}, {"winged_knob", true}};
  if (c == "Bottle") return {{"round_cap", false}, {"fluted_cap", false}, {"winged_knob", false}};
  if (c == "Coffee machine") return {{"button", true}, {"round_knob", true}, {"button", false}};
  if (c == "Door") return {{"bar_handle", true}, {"arc_handle", true}, {"lever_handle", true}, {"round_knob", true}};
  if (c == "Safe") return {{"winged_knob", true}, {"round_knob", true}, {"fluted_knob", true}, {"lever_handle", true}};
  if (c == "Faucet") return {{"lever", false}, {"winged_knob", false}, {"round_knob", false}};
  if (c == "Pot")
    return {{"lid", false}, {"bar_handle", false}, {"arc_handle", false}, {"round_knob", false}, {"side_lug", false}};
  if (c == "Microwave") return {{"bar_handle", true}, {"button", true}};
  if (c == "Pen") return {{"pen_cap", false}};
  if (c == "Switch") return {{"rocker_switch", true}, {"toggle_switch", true}, {"button", true}};
  return {{"toaster_lever", false}, {"round_knob", true}}; // Toaster
}

// ---- surface sampling ----

float area(const PartPrimitive& p) {
  const Vec& s = p.size;
  switch (p.type) {
  case PartPrimitive::Box: return 8 * (s.x() * s.y() + s.y() * s.z() + s.x() * s.z());
  case PartPrimitive::Cylinder: return 2 * kPi * s.x() * 2 * s.z() + 2 * kPi * s.x() * s.x();
  case PartPrimitive::Sphere: return 4 * kPi * s.x() * s.x();
  case PartPrimitive::TorusArc: return (2 * s.z() * s.x()) * (2 * kPi * s.y());
  }
  return 0;
}

bool inside(const PartPrimitive& p, const Vec& world) {
  const Vec q = p.pose.inverse() * world;
  const Vec& s = p.size;
  const float eps = -1e-4f; // strictly inside: points on a shared face are kept
  switch (p.type) {
  case PartPrimitive::Box: return (q.cwiseAbs() - s).maxCoeff() < eps;
  case PartPrimitive::Cylinder: return std::hypot(q.x(), q.y()) - s.x() < eps && std::abs(q.z()) - s.z() < eps;
  case PartPrimitive::Sphere: return q.norm() - s.x() < eps;
  case PartPrimitive::TorusArc: {
    const float ang = std::atan2(q.x(), q.z());
    if (std::abs(ang) > s.z()) return false;
    const float ring = std::hypot(q.x(), q.z()) - s.x();
    return std::hypot(ring, q.y()) - s.y() < eps;
  }
  }
  return false;
}

void samplePrimitive(const PartPrimitive& p, Rng& r, Vec& x, Vec& n) {
  const Vec& s = p.size;
  switch (p.type) {
  case PartPrimitive::Box: {
    const float ax = s.y() * s.z(), ay = s.x() * s.z(), az = s.x() * s.y();
    const float t = r.u(0, ax + ay + az);
    const int axis = t < ax ? 0 : (t < ax + ay ? 1 : 2);
    const float sign = r.coin() ? 1.f : -1.f;
    x = Vec(r.u(-s.x(), s.x()), r.u(-s.y(), s.y()), r.u(-s.z(), s.z()));
    x[axis] = sign * s[axis];
    n = Vec::Zero();
    n[axis] = sign;
    break;
  }
  case PartPrimitive::Cylinder: {
    const float side = 2 * s.z(), cap = s.x();
    if (r.u(0, side + cap) < side) {
      const float a = r.u(0, 2 * kPi);
      x = Vec(s.x() * std::cos(a), s.x() * std::sin(a), r.u(-s.z(), s.z()));
      n = Vec(std::cos(a), std::sin(a), 0);
    } else {
      const float a = r.u(0, 2 * kPi), rr = s.x() * std::sqrt(r.u(0, 1));
      const float sign = r.coin() ? 1.f : -1.f;
      x = Vec(rr * std::cos(a), rr * std::sin(a), sign * s.z());
      n = Vec(0, 0, sign);
    }
    break;
  }
  case PartPrimitive::Sphere: {
    Vec d(std::normal_distribution<float>()(r.g), std::normal_distribution<float>()(r.g),
          std::normal_distribution<float>()(r.g));
    n = d.normalized();
    x = s.x() * n;
    break;
  }
  case PartPrimitive::TorusArc: {
    const float a = r.u(-s.z(), s.z()), b = r.u(0, 2 * kPi);
    const Vec ringDir(std::sin(a), 0, std::cos(a));
    n = std::cos(b) * ringDir + std::sin(b) * Vec::UnitY();
    x = s.x() * ringDir + s.y() * n;
    break;
  }
  }
  x = p.pose * x;
  n = p.pose.linear() * n;
}

} // namespace

float surfaceArea(const std::vector<PartPrimitive>& prims) {
  float a = 0;
  for (const auto& p : prims) a += area(p);
  return a;
}

const std::vector<CategoryCount>& trainingCategories() {
  static const std::vector<CategoryCount> c = {{"Window", 4}, {"Bottle", 14}, {"Coffee machine", 4}, {"Door", 20},
                                               {"Safe", 20},  {"Faucet", 14}, {"Pot", 15},           {"Microwave", 7},
                                               {"Pen", 11},   {"Switch", 7},  {"Toaster", 8}};
  return c;
}

std::vector<PartShape> makePartShapes(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Rng r{g};
  std::vector<PartShape> out;
  for (const auto& cc : trainingCategories()) {
    const auto kinds = kindsOf(cc.category);
    for (int i = 0; i < cc.count; ++i) {
      const KindChoice& k = kinds[std::size_t(i) % kinds.size()]; // every kind of the category appears
      PartShape s;
      s.category = cc.category;
      s.kind = k.kind;
      s.facesFront = k.front;
      makeKind(r, s);
      addBody(r, s);
      out.push_back(std::move(s));
    }
  }
  return out;
}

void sampleSurface(const std::vector<PartPrimitive>& prims, std::size_t count, std::mt19937_64& g,
                   std::vector<Eigen::Vector3f>& points, std::vector<Eigen::Vector3f>& normals,
                   std::vector<int>* primitive) {
  Rng r{g};
  std::vector<float> cum;
  float total = 0;
  for (const auto& p : prims) cum.push_back(total += area(p));
  points.clear();
  normals.clear();
  if (primitive) primitive->clear();
  if (prims.empty() || total <= 0) return;
  // Rejection of interior points makes the kept count a little random: oversample, stop at count.
  for (std::size_t tries = 0; points.size() < count && tries < 20 * count; ++tries) {
    const float t = r.u(0, total);
    std::size_t k = std::size_t(std::lower_bound(cum.begin(), cum.end(), t) - cum.begin());
    Vec x, n;
    k = std::min(k, prims.size() - 1);
    samplePrimitive(prims[k], r, x, n);
    bool hidden = false;
    for (std::size_t j = 0; j < prims.size() && !hidden; ++j)
      if (j != k) hidden = inside(prims[j], x);
    if (hidden) continue;
    points.push_back(x);
    normals.push_back(n);
    if (primitive) primitive->push_back(int(std::min(k, prims.size() - 1)));
  }
}

} // namespace adarpg
