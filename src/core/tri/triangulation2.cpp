#include "core/tri/triangulation2.h"

#include "core/exact/predicates.h"
#include "core/tri/delaunay2.h"

namespace vdt {
namespace {

using Id = Triangulation2::Id;
using Triangle = Triangulation2::Triangle;
using predicates::incircle;
using predicates::orient2d;

constexpr int next(int i) {
  return i == 2 ? 0 : i + 1;
}
constexpr int prev(int i) {
  return i == 0 ? 2 : i - 1;
}

// For collinear a, b, p: is p strictly inside the segment ab?
bool strictlyBetween(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  if (a.x != b.x)
    return (a.x < p.x && p.x < b.x) || (b.x < p.x && p.x < a.x);
  return (a.y < p.y && p.y < b.y) || (b.y < p.y && p.y < a.y);
}

class Builder {
public:
  Builder(Triangulation2& tri, std::span<const glm::dvec2> pts, Delaunay2Stats& stats)
      : t_(tri), pts_(pts), stats_(stats), vertexTriangle_(pts.size() + 1, 0) {}

  void makeFirstTriangle(Id a, Id b, Id c) {
    if (orient2d(pts_[a], pts_[b], pts_[c]) < 0)
      std::swap(b, c);
    const Id g = t_.ghost;
    // 0: (a, b, c); the ghosts lie on the left of each hull edge taken
    // backwards: 1 = (b, a, ∞), 2 = (c, b, ∞), 3 = (a, c, ∞).
    t_.triangles = {Triangle{{a, b, c}, {2, 3, 1}}, Triangle{{b, a, g}, {3, 2, 0}},
                    Triangle{{c, b, g}, {1, 3, 0}}, Triangle{{a, c, g}, {2, 1, 0}}};
    vertexTriangle_[a] = vertexTriangle_[b] = vertexTriangle_[c] = 0;
    vertexTriangle_[g] = 1;
    last_ = a;
  }

  void insert(Id v) {
    const Location loc = locate(pts_[v]);
    if (loc.kind == Location::OnVertex) {
      const Triangle& t = at(loc.triangle);
      const int k = p(t.v[0]) == pts_[v] ? 0 : p(t.v[1]) == pts_[v] ? 1 : 2;
      t_.duplicates.push_back({v, t.v[static_cast<std::size_t>(k)]});
      return;
    }
    if (loc.kind == Location::InFace) {
      splitTriangle(loc.triangle, v);
    } else {
      splitEdge(loc.triangle, loc.opposite, v);
      ++stats_.edgeSplits;
    }
    restoreDelaunay();
    last_ = v;
  }

private:
  struct Location {
    enum Kind { InFace, OnEdge, OnVertex } kind;
    Id triangle;
    int opposite; // OnEdge: the edge opposite this corner of `triangle`
  };

  Triangle& at(Id t) { return t_.triangles[t]; }
  const glm::dvec2& p(Id v) const { return pts_[v]; }
  static int cornerOf(const Triangle& t, Id v) { return t.v[0] == v ? 0 : t.v[1] == v ? 1 : 2; }
  static int sideTowards(const Triangle& t, Id u) { return t.n[0] == u ? 0 : t.n[1] == u ? 1 : 2; }
  // Triangle u's pointer to `from` now points to `to`.
  void relink(Id u, Id from, Id to) { at(u).n[static_cast<std::size_t>(sideTowards(at(u), from))] = to; }
  Id newTriangle() {
    t_.triangles.emplace_back();
    return static_cast<Id>(t_.triangles.size() - 1);
  }

  // Visibility walk from the last inserted vertex. In a Delaunay
  // triangulation it terminates for any choice among the crossable edges;
  // rotating the first edge tested keeps it from favouring one direction.
  Location locate(const glm::dvec2& q) {
    Id f = vertexTriangle_[last_];
    for (;;) {
      ++stats_.walkSteps;
      const Triangle& t = at(f);
      const int g = t.v[0] == t_.ghost ? 0 : t.v[1] == t_.ghost ? 1 : t.v[2] == t_.ghost ? 2 : -1;
      if (g >= 0) {
        // The finite edge v[g+1] → v[g+2]; the ghost holds the open
        // half-plane on its left, outside the hull.
        const glm::dvec2 &a = p(t.v[next(g)]), &b = p(t.v[prev(g)]);
        const int o = orient2d(a, b, q);
        if (o > 0)
          return {Location::InFace, f, 0};
        if (o == 0 && strictlyBetween(a, b, q))
          return {Location::OnEdge, f, g};
        f = t.n[static_cast<std::size_t>(g)];
        continue;
      }
      const int first = static_cast<int>(rotation_++ % 3);
      int zeros = 0, zeroSide = -1;
      bool crossed = false;
      for (int k = 0; k < 3; ++k) {
        const int i = (first + k) % 3; // the edge v[i] → v[i+1], opposite v[i+2]
        const int o =
            orient2d(p(t.v[static_cast<std::size_t>(i)]), p(t.v[static_cast<std::size_t>(next(i))]), q);
        if (o < 0) {
          f = t.n[static_cast<std::size_t>(prev(i))];
          crossed = true;
          break;
        }
        if (o == 0) {
          ++zeros;
          zeroSide = prev(i);
        }
      }
      if (crossed)
        continue;
      if (zeros == 0)
        return {Location::InFace, f, 0};
      if (zeros == 1)
        return {Location::OnEdge, f, zeroSide};
      return {Location::OnVertex, f, 0};
    }
  }

  // Triangle t = (a, b, c) becomes (v, b, c), (a, v, c), (a, b, v).
  void splitTriangle(Id t, Id v) {
    const Triangle old = at(t);
    const Id a = old.v[0], b = old.v[1], c = old.v[2];
    const Id tB = newTriangle(), tC = newTriangle();
    at(t) = Triangle{{v, b, c}, {old.n[0], tB, tC}};
    at(tB) = Triangle{{a, v, c}, {t, old.n[1], tC}};
    at(tC) = Triangle{{a, b, v}, {t, tB, old.n[2]}};
    relink(old.n[1], t, tB);
    relink(old.n[2], t, tC);
    vertexTriangle_[v] = t;
    vertexTriangle_[a] = tB;
    vertexTriangle_[b] = vertexTriangle_[c] = t;
    stack_ = {{t, 0}, {tB, 1}, {tC, 2}}; // the edges opposite v, for restoreDelaunay
  }

  // The edge opposite corner k of t (a, b) and the triangle u across it
  // become four: (c, a, v), (c, v, b) on t's side, (d, b, v), (d, v, a) on
  // u's, c and d the apexes. Either side may be a ghost (v on a hull edge).
  void splitEdge(Id t, int k, Id v) {
    const Triangle T = at(t);
    const Id u = T.n[static_cast<std::size_t>(k)];
    const Triangle U = at(u);
    const int j = sideTowards(U, t);
    const Id c = T.v[static_cast<std::size_t>(k)], a = T.v[static_cast<std::size_t>(next(k))],
             b = T.v[static_cast<std::size_t>(prev(k))];
    const Id d = U.v[static_cast<std::size_t>(j)];
    const Id tOppA = T.n[static_cast<std::size_t>(next(k))], tOppB = T.n[static_cast<std::size_t>(prev(k))];
    // In U = (d, b, a) rotated: the edge (a, d) is opposite b, (d, b) opposite a.
    const Id uOppB = U.n[static_cast<std::size_t>(next(j))], uOppA = U.n[static_cast<std::size_t>(prev(j))];
    const Id t2 = newTriangle(), u2 = newTriangle();
    at(t) = Triangle{{c, a, v}, {u2, t2, tOppB}};
    at(t2) = Triangle{{c, v, b}, {u, tOppA, t}};
    at(u) = Triangle{{d, b, v}, {t2, u2, uOppA}};
    at(u2) = Triangle{{d, v, a}, {t, uOppB, u}};
    relink(tOppA, t, t2);
    relink(uOppB, u, u2);
    vertexTriangle_[v] = vertexTriangle_[a] = vertexTriangle_[c] = t;
    vertexTriangle_[b] = t2;
    vertexTriangle_[d] = u;
    stack_ = {{t, 2}, {t2, 1}, {u, 2}, {u2, 1}}; // the edges opposite v
  }

  // Should the edge opposite the new vertex v in (v, x, y) be flipped, d
  // being the apex across it? The circle of a ghost triangle is the open
  // half-plane outside its finite edge; flipping towards a ghost needs d
  // strictly outside, since a collinear d would give a zero-area triangle.
  bool illegal(Id v, Id x, Id y, Id d) const {
    const Id g = t_.ghost;
    if (d == g)
      return false;
    if (x == g)
      return orient2d(p(y), p(v), p(d)) > 0;
    if (y == g)
      return orient2d(p(v), p(x), p(d)) > 0;
    return incircle(p(x), p(y), p(v), p(d)) > 0;
  }

  // Lawson flips outwards from the new vertex: every edge opposite it is
  // tested, and a flip exposes two new edges opposite it.
  void restoreDelaunay() {
    while (!stack_.empty()) {
      const auto [t, i] = stack_.back();
      stack_.pop_back();
      const Triangle T = at(t);
      const Id v = T.v[static_cast<std::size_t>(i)], x = T.v[static_cast<std::size_t>(next(i))],
               y = T.v[static_cast<std::size_t>(prev(i))];
      const Id u = T.n[static_cast<std::size_t>(i)];
      const Triangle U = at(u);
      const int j = sideTowards(U, t);
      const Id d = U.v[static_cast<std::size_t>(j)];
      if (!illegal(v, x, y, d))
        continue;
      // (v, x, y) and (d, y, x) become (v, x, d) and (v, d, y).
      const Id tYV = T.n[static_cast<std::size_t>(next(i))], tVX = T.n[static_cast<std::size_t>(prev(i))];
      const Id uXD = U.n[static_cast<std::size_t>(next(j))], uDY = U.n[static_cast<std::size_t>(prev(j))];
      at(t) = Triangle{{v, x, d}, {uXD, u, tVX}};
      at(u) = Triangle{{v, d, y}, {uDY, tYV, t}};
      relink(uXD, u, t);
      relink(tYV, t, u);
      vertexTriangle_[x] = vertexTriangle_[v] = vertexTriangle_[d] = t;
      vertexTriangle_[y] = u;
      ++stats_.flips;
      stack_.push_back({t, 0});
      stack_.push_back({u, 0});
    }
  }

  struct Side {
    Id triangle;
    int corner;
  };

  Triangulation2& t_;
  std::span<const glm::dvec2> pts_;
  Delaunay2Stats& stats_;
  std::vector<Id> vertexTriangle_; // a triangle at each vertex inserted
  Id last_ = 0;
  std::uint64_t rotation_ = 0;
  std::vector<Side> stack_; // edges opposite the new vertex still to test
};

} // namespace

Triangulation2 triangulate2(std::span<const glm::dvec2> points, Delaunay2Stats& stats) {
  Triangulation2 tri;
  tri.ghost = static_cast<Id>(points.size());
  tri.triangles.reserve(2 * points.size() + 2);
  Builder builder(tri, points, stats);
  builder.makeFirstTriangle(0, 1, 2);
  for (Id v = 3; v < points.size(); ++v)
    builder.insert(v);
  return tri;
}

} // namespace vdt
