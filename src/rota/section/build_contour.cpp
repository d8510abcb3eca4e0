// A wall along a mid-line of line segments and circular arcs joined end to end, open or closed.
//
// Plies are centred on the mid-line and listed from the right-hand side of the direction of
// travel. At a joint between lines the through-thickness edge is the mitre (the bisector of the
// two wall normals); next to an arc it is the curve where the two walls' offset curves meet
// (the mitre itself at a tangent joint). Either way the walls meet without gap or overlap and
// stay exact; open ends are cut square. Every segment
// uses one through-thickness grid (the union of the segments' ply fractions), which is why all
// segments must have the same total thickness.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rota/section/mesh_tools.hpp"

namespace rota::section {

namespace {

using Eigen::Vector2d;
using Kind = ContourSegment::Kind;
constexpr double kDeg = std::numbers::pi / 180.0;

Vector2d left_normal(const Vector2d& t) { return Vector2d(-t.y(), t.x()); }
Vector2d on_arc(const ContourSegment& s, double deg) {
  return s.center + s.radius * Vector2d(std::cos(deg * kDeg), std::sin(deg * kDeg));
}
Vector2d start_of(const ContourSegment& s) { return s.kind == Kind::line ? s.from : on_arc(s, s.from_deg); }
Vector2d end_of(const ContourSegment& s) { return s.kind == Kind::line ? s.to : on_arc(s, s.to_deg); }

// Unit tangent in the direction of travel at the angle `deg` of an arc, or along a line.
Vector2d tangent(const ContourSegment& s, double deg) {
  if (s.kind == Kind::line) return (s.to - s.from).normalized();
  const double sense = s.to_deg > s.from_deg ? 1.0 : -1.0;
  return sense * Vector2d(-std::sin(deg * kDeg), std::cos(deg * kDeg));
}

double length_of(const ContourSegment& s) {
  return s.kind == Kind::line ? (s.to - s.from).norm()
                              : s.radius * std::abs(s.to_deg - s.from_deg) * kDeg;
}

// Twice the signed area enclosed by the mid-line (positive when counter-clockwise).
double twice_area(const std::vector<ContourSegment>& segments) {
  double a = 0.0;
  for (const auto& s : segments) {
    if (s.kind == Kind::line) {
      a += s.from.x() * s.to.y() - s.to.x() * s.from.y();
    } else {
      const double t0 = s.from_deg * kDeg, t1 = s.to_deg * kDeg, R = s.radius;
      a += s.center.x() * R * (std::sin(t1) - std::sin(t0)) -
           s.center.y() * R * (std::cos(t1) - std::cos(t0)) + R * R * (t1 - t0);
    }
  }
  return a;
}

// The mid-line as a polyline: lines whole, arcs in chords of at most 6 degrees.
std::vector<Vector2d> polyline(const ContourSegment& s) {
  if (s.kind == Kind::line) return {s.from, s.to};
  const int n = std::max(1, int(std::ceil(std::abs(s.to_deg - s.from_deg) / 6.0)));
  std::vector<Vector2d> p;
  for (int i = 0; i <= n; ++i) p.push_back(on_arc(s, s.from_deg + (s.to_deg - s.from_deg) * i / n));
  return p;
}

// Whether the closed pieces [a, b] and [c, d] share a point (within tol).
bool pieces_meet(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d, double tol) {
  auto cross = [](const Vector2d& u, const Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  auto distance_to = [](const Vector2d& p, const Vector2d& q0, const Vector2d& q1) {
    const Vector2d e = q1 - q0;
    const double t = std::clamp((p - q0).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return (p - (q0 + t * e)).norm();
  };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return distance_to(a, c, d) <= tol || distance_to(b, c, d) <= tol || distance_to(c, a, b) <= tol ||
         distance_to(d, a, b) <= tol;
}

// The first pair of segments (k < l) whose mid-lines cross or touch away from their joints, or
// {-1, -1}. A self-intersecting mid-line has no section: its walls would overlap.
std::pair<int, int> self_intersection(const std::vector<ContourSegment>& segs, bool closed, double tol) {
  const int n = int(segs.size());
  std::vector<std::vector<Vector2d>> lines;
  for (const ContourSegment& s : segs) lines.push_back(polyline(s));
  for (int k = 0; k < n; ++k)
    for (int l = k + 1; l < n; ++l) {
      const bool follows = l == k + 1, closes = closed && k == 0 && l == n - 1;
      const std::vector<Vector2d>&a = lines[k], &b = lines[l];
      for (std::size_t i = 0; i + 1 < a.size(); ++i)
        for (std::size_t j = 0; j + 1 < b.size(); ++j) {
          // the pieces at a joint of neighbours meet there by construction
          if (follows && i + 2 == a.size() && j == 0) continue;
          if (closes && i == 0 && j + 2 == b.size()) continue;
          if (pieces_meet(a[i], a[i + 1], b[j], b[j + 1], tol)) return {k, l};
        }
    }
  return {-1, -1};
}

ContourSegment reversed(ContourSegment s) {
  std::swap(s.from, s.to);
  std::swap(s.from_deg, s.to_deg);
  return s;
}

// The wall of a segment at signed distance d from its mid-line along the left normal: a
// parallel line (through p, direction t) or a concentric circle (centre c, radius r).
struct OffsetCurve {
  bool circle = false;
  Vector2d p, t, c;
  double r = 0.0;
};
OffsetCurve offset_curve(const ContourSegment& s, double d) {
  OffsetCurve o;
  if (s.kind == Kind::line) {
    o.t = tangent(s, 0);
    o.p = s.from + d * left_normal(o.t);
  } else {
    o.circle = true;
    o.c = s.center;
    o.r = s.radius - (s.to_deg > s.from_deg ? d : -d);  // the left normal points inward when CCW
  }
  return o;
}

// Intersections of two offset curves (none, one or two points).
std::vector<Vector2d> intersections(const OffsetCurve& a, const OffsetCurve& b) {
  if (!a.circle && !b.circle) {
    const double den = a.t.x() * b.t.y() - a.t.y() * b.t.x();
    if (std::abs(den) < 1e-14) return {};
    const Vector2d q = b.p - a.p;
    return {a.p + (q.x() * b.t.y() - q.y() * b.t.x()) / den * a.t};
  }
  if (!a.circle || !b.circle) {
    const OffsetCurve& l = a.circle ? b : a;
    const OffsetCurve& c = a.circle ? a : b;
    const double half_b = l.t.dot(l.p - c.c);
    const double disc = half_b * half_b - ((l.p - c.c).squaredNorm() - c.r * c.r);
    const double root = std::sqrt(std::max(disc, 0.0));
    return {l.p + (-half_b - root) * l.t, l.p + (-half_b + root) * l.t};
  }
  const Vector2d between = b.c - a.c;
  const double dist = between.norm();
  if (dist < 1e-14 * (a.r + b.r)) return {};
  const double along = (a.r * a.r - b.r * b.r + dist * dist) / (2 * dist);
  const double across = std::sqrt(std::max(a.r * a.r - along * along, 0.0));
  const Vector2d e = between / dist, f = left_normal(e);
  return {a.c + along * e - across * f, a.c + along * e + across * f};
}

// A joint between two segments, or an open end (before or after is null).
struct Joint {
  Vector2d point;
  const ContourSegment* before = nullptr;
  const ContourSegment* after = nullptr;
  Vector2d mitre;  // the wall at offset d passes through point + d * mitre for straight walls

  // Where the walls at offset d meet: the intersection of the two offset curves. Between lines
  // this is on the mitre (the bisector of the normals); with arcs it is the intersection nearest
  // the mitre, so that both walls stay exact. Open ends are cut square.
  Vector2d at(double d) const {
    const Vector2d guess = point + d * mitre;
    if (!before || !after || d == 0.0) return guess;
    const Vector2d n0 = left_normal(tangent(*before, before->to_deg));
    const Vector2d n1 = left_normal(tangent(*after, after->from_deg));
    if (n0.dot(n1) > 1 - 1e-12) return guess;  // tangent joint: the offset curves touch there
    const std::vector<Vector2d> hits = intersections(offset_curve(*before, d), offset_curve(*after, d));
    Vector2d best = guess;
    double best_distance = INFINITY;
    for (const Vector2d& h : hits)
      if ((h - guess).norm() < best_distance) {
        best_distance = (h - guess).norm();
        best = h;
      }
    return best;
  }
};

// The mitre between walls with normals n0 and n1: it bisects them and is stretched by
// 1 / cos(half the turn) so that both walls keep their thickness.
Vector2d mitre(const Vector2d& n0, const Vector2d& n1, const SourceLocation& where) {
  const double c = 1.0 + n0.dot(n1);
  if (c < 1e-6) throw InputError(where, "the contour turns back on itself at this segment");
  return (n0 + n1) / c;
}

// Angle of p about c in radians, taken within half a turn of `near_deg`.
double angle_near(const Vector2d& p, const Vector2d& c, double near_deg) {
  const double a = std::atan2(p.y() - c.y(), p.x() - c.x()), near = near_deg * kDeg;
  return a + 2 * std::numbers::pi * std::round((near - a) / (2 * std::numbers::pi));
}

}  // namespace

SectionMesh build_contour(const SectionSpec& spec, const ContourSpec& contour,
                          const MaterialTable& table) {
  if (contour.segments.empty()) throw InputError(spec.where, "contour has no segments");
  std::vector<ContourSegment> segs = contour.segments;
  std::vector<int> number(segs.size());  // 1-based input numbering, for region names
  for (size_t k = 0; k < segs.size(); ++k) number[k] = int(k + 1);

  // Validation of each segment, and one size for the connection tolerance.
  double extent = 0.0;
  for (size_t k = 0; k < segs.size(); ++k) {
    const ContourSegment& s = segs[k];
    const std::string name = "contour segment " + std::to_string(k + 1);
    if (s.kind == Kind::arc && !(s.radius > 0))
      throw InputError(s.where, name + ": arc radius must be positive");
    if (s.kind == Kind::arc && std::abs(s.to_deg - s.from_deg) > 360.0 + 1e-9)
      throw InputError(s.where, name + ": arc spans more than 360 degrees");
    if (!(length_of(s) > 0)) throw InputError(s.where, name + " has zero length");
    extent = std::max({extent, start_of(s).norm(), end_of(s).norm(), length_of(s)});
  }
  const double tol = 1e-6 * extent;
  for (size_t k = 1; k < segs.size(); ++k)
    if ((start_of(segs[k]) - end_of(segs[k - 1])).norm() > tol)
      throw InputError(segs[k].where, "contour segment " + std::to_string(k + 1) +
                                          " does not start where segment " + std::to_string(k) +
                                          " ends");
  if (contour.closed && (start_of(segs.front()) - end_of(segs.back())).norm() > tol)
    throw InputError(segs.back().where,
                     "closed contour: the last segment does not end where the first one starts");
  if (const auto [k, l] = self_intersection(segs, contour.closed, tol); k >= 0)
    throw InputError(segs[l].where, "contour segment " + std::to_string(l + 1) + " crosses or touches segment " +
                                        std::to_string(k + 1) + ": the mid-line of a contour must not intersect itself");

  const double T = layup_thickness(segs[0].plies, segs[0].where, "contour segment 1");
  for (size_t k = 0; k < segs.size(); ++k) {
    const double tk = layup_thickness(segs[k].plies, segs[k].where,
                                      "contour segment " + std::to_string(k + 1));
    if (std::abs(tk - T) > 1e-9 * T)
      throw InputError(segs[k].where,
                       "contour segment " + std::to_string(k + 1) + " is " + std::to_string(tk) +
                           " thick but segment 1 is " + std::to_string(T) +
                           ": all segments of a contour must have the same total thickness "
                           "(a limitation of the mitred joints)");
    if (segs[k].kind == Kind::arc && 0.5 * T >= segs[k].radius)
      throw InputError(segs[k].where, "contour segment " + std::to_string(k + 1) +
                                          ": half the wall thickness must be less than the arc radius");
  }

  // Ply angles are measured toward the counter-clockwise s and a closed section lists its
  // plies outer first. A closed contour written clockwise is therefore walked backwards: that
  // flips the wall direction by 180 degrees and, since the outer side is then on the right of
  // travel, reverses the placement of the plies so the first ply is still the outer one.
  if (contour.closed && twice_area(segs) < 0) {
    std::reverse(segs.begin(), segs.end());
    std::reverse(number.begin(), number.end());
    for (auto& s : segs) s = reversed(s);
  }

  // Joint k is the start of segment k (and for an open contour, joint n is the end of the last
  // segment). Both neighbours of a joint take their end points from it, so the nodes match.
  const size_t n = segs.size();
  std::vector<Joint> joints(n + 1);
  for (size_t k = 0; k <= n; ++k) {
    Joint& j = joints[k];
    const bool first = k == 0, last = k == n;
    j.point = last ? (contour.closed ? start_of(segs[0]) : end_of(segs[n - 1])) : start_of(segs[k]);
    if (contour.closed || !first) j.before = &segs[first ? n - 1 : k - 1];
    if (contour.closed || !last) j.after = &segs[last ? 0 : k];
    const Vector2d n_after = j.after ? left_normal(tangent(*j.after, j.after->from_deg)) : Vector2d();
    const Vector2d n_before = j.before ? left_normal(tangent(*j.before, j.before->to_deg)) : Vector2d();
    if (!j.before) j.mitre = n_after;  // square end cuts
    else if (!j.after) j.mitre = n_before;
    else j.mitre = mitre(n_before, n_after, j.after->where);
  }

  std::vector<std::vector<double>> fractions;
  for (const auto& s : segs) fractions.push_back(ply_fractions(s.plies));
  const std::vector<double> eta = subdivide(union_fractions(fractions), spec.mesh.elements_per_ply);

  SectionMesh mesh;
  MaterialLookup materials(table, mesh);
  for (size_t k = 0; k < n; ++k) add_region(mesh, "segment " + std::to_string(k + 1));  // input order
  for (size_t k = 0; k < n; ++k) {
    const ContourSegment& s = segs[k];
    const double size = spec.mesh.element_size > 0 ? spec.mesh.element_size : 2 * T;
    int along = std::max(4, int(std::ceil(length_of(s) / size - 1e-9)));
    if (s.kind == Kind::arc)  // at most 15 degrees per element on arcs
      along = std::max(along, int(std::ceil(std::abs(s.to_deg - s.from_deg) / 15.0 - 1e-9)));

    // At offset d the wall is the segment's offset curve between the two joints' points: a
    // straight line, or an arc of the concentric circle (so mid-side nodes lie on it exactly).
    const Joint& j0 = joints[k];
    const Joint& j1 = joints[k + 1];
    Patch patch;
    patch.map = [&s, &j0, &j1, T](double xi, double e) -> Vector2d {
      const double d = (e - 0.5) * T;  // along the left normal: eta = 0 is the right-hand side
      const Vector2d start = j0.at(d), end = j1.at(d);
      if (s.kind == Kind::line) return start + xi * (end - start);
      const double r = offset_curve(s, d).r;
      const double a0 = angle_near(start, s.center, s.from_deg);
      const double a1 = angle_near(end, s.center, s.to_deg);
      const double a = a0 + xi * (a1 - a0);
      return s.center + r * Vector2d(std::cos(a), std::sin(a));
    };
    patch.xi = subdivide({0.0, 1.0}, along);
    patch.eta = eta;
    patch.layers = layers_for(s.plies, eta, materials);
    patch.region = number[k] - 1;
    add_patch(mesh, patch, spec.mesh.order);
  }
  finish_generated_mesh(mesh, spec.where);
  return mesh;
}

}  // namespace rota::section
