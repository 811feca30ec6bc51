#pragma once
// What a check of a mesh's invariants (validate2, validate3) finds: tests
// assert on it, `--check` prints its first problem, debug runs fail on it.
#include <cstddef>
#include <string>
#include <vector>

namespace vdt {

struct ValidateOptions {
  // Every interior facet (edge in 2D, face in 3D) locally Delaunay; in 3D also
  // the hull faces that lie in one plane, within that plane.
  bool requireDelaunay = true;
  // The boundary is the convex hull: in 2D its vertices are exactly the hull's
  // points and its loop is convex, turning once; in 3D every hull edge is
  // convex. Off, the boundary need only be closed: the simplices then fill
  // what it encloses counted with its winding number, which must be 1 at one
  // point (a boundary that overlaps itself elsewhere is not caught).
  bool requireConvexHull = true;
};

struct Validation {
  bool ok = true; // no problem found
  // The first ValidationReport::kMaxListed problems, human-readable, in the
  // order found; when there were more, a last line "... and N more problems".
  std::vector<std::string> problems;
  // Facets not locally Delaunay (edges in 2D, interior faces in 3D); counted
  // only when the options require Delaunay.
  std::size_t notDelaunay = 0;
  // Simplices (triangles, finite tets) not positively oriented: flat or inverted.
  std::size_t notPositive = 0;

  // The first problem, or "" when ok.
  std::string firstProblem() const { return problems.empty() ? std::string() : problems.front(); }
};

// Builds a Validation: every problem is counted, the first kMaxListed are
// kept (a broken mesh can have a problem per element, and a list of the first
// few is what a reader can use).
class ValidationReport {
public:
  static constexpr std::size_t kMaxListed = 10;

  void add(std::string problem);
  // A facet that is not locally Delaunay: also counted in notDelaunay.
  void addNotDelaunay(std::string problem);
  // A simplex that is not positively oriented: also counted in notPositive.
  void addNotPositive(std::string problem);
  // Problems added so far, listed or not.
  std::size_t count() const { return count_; }
  // The result, with the "... and N more problems" line where some were not listed.
  Validation finish() &&;

private:
  Validation result_;
  std::size_t count_ = 0;
};

} // namespace vdt
