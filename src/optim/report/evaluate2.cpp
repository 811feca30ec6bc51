#include "optim/report/evaluate2.h"

#include "core/exact/predicates.h"
#include "core/tri/flips2.h"
#include "core/tri/quality2.h"
#include "optim/energy/triangle_energy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vdt {

Quality2 evaluate2(const Mesh2& mesh) {
  Quality2 q;
  q.simplices = mesh.n_faces();
  std::vector<double> degrees;
  degrees.reserve(3 * mesh.n_faces());
  std::vector<double> energies;
  energies.reserve(mesh.n_faces());
  std::size_t minBelow30 = 0, in50to70 = 0;
  q.angleMinDeg = 180.0;
  q.radiusRatioMin = 1.0;
  const double toDeg = 180.0 / std::numbers::pi;
  for (auto f : mesh.faces()) {
    glm::dvec2 p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f))
      p[k++] = pos2(mesh, v);
    if (predicates::orient2d(p[0], p[1], p[2]) <= 0)
      ++q.inverted;
    energies.push_back(triangleEnergy(p[0], p[1], p[2]));
    const auto a = angles2(p[0], p[1], p[2]);
    double smallest = 180.0;
    for (double rad : a) {
      const double d = rad * toDeg;
      degrees.push_back(d);
      smallest = std::min(smallest, d);
      q.angleMaxDeg = std::max(q.angleMaxDeg, d);
      if (d >= 50.0 && d <= 70.0)
        ++in50to70;
    }
    q.angleMinDeg = std::min(q.angleMinDeg, smallest);
    if (smallest < 30.0)
      ++minBelow30;
    q.radiusRatioMin = std::min(q.radiusRatioMin, radiusRatio2(p[0], p[1], p[2]));
  }
  double sum = 0.0;
  for (double e : energies)
    sum += e;
  q.energy = sum;
  if (q.simplices > 0) {
    q.energyRatio = q.energy / (double(q.simplices) * kTriangleEnergyMax);
    q.fracMinAngleLt30 = double(minBelow30) / double(q.simplices);
    q.fracAngles50to70 = double(in50to70) / double(degrees.size());
  } else {
    q.angleMinDeg = 0.0;
    q.radiusRatioMin = 0.0;
  }
  q.angleHistogram = histogramDegrees(degrees, 1.0);

  // A flat or inverted triangle makes the mesh no triangulation, whatever
  // the incircle tests say; constrained edges are not tested (flips2.h).
  q.delaunay = q.inverted == 0;
  for (auto e : mesh.edges())
    if (q.delaunay && isIllegalEdge(mesh, e)) {
      q.delaunay = false;
      break;
    }
  const std::vector<double> rho = interiorCrossRatios(mesh);
  const auto near1 = std::count_if(rho.begin(), rho.end(), [](double r) { return r >= 0.9 && r <= 1.1; });
  q.crossRatioFrac09to11 = rho.empty() ? 0.0 : double(near1) / double(rho.size());
  return q;
}

} // namespace vdt
