#include "app/cli/picture.h"

#include "core/base/errors.h"
#include "core/tet/quality3.h"
#include "optim/report/evaluate3.h"
#include "optim/worker/snapshot2.h"
#include "render/draw/picture2.h"
#include "render/draw/picture3.h"

#include <algorithm>
#include <charconv>

namespace vdt {

void parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  auto number = [&](std::string_view s, int& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && out >= 16 && out <= kMaxPictureSide;
  };
  const std::string_view all(text);
  if (x == std::string::npos || !number(all.substr(0, x), width) || !number(all.substr(x + 1), height))
    throw InputError("--size " + text + ": expected WIDTHxHEIGHT, each 16 to " +
                     std::to_string(kMaxPictureSide) + ", e.g. 1920x1080");
}

void writeMeshPicture2(const Mesh2& mesh, int iteration, double energy, const PictureOptions& options,
                       const std::string& path) {
  render::Style2 style;
  if (options.colorBy.empty() || options.colorBy == "energy-ratio")
    style.quantity = render::Quantity2::EnergyRatio;
  else if (options.colorBy == "min-angle")
    style.quantity = render::Quantity2::MinAngle;
  else if (options.colorBy == "radius-ratio")
    style.quantity = render::Quantity2::RadiusRatio;
  else
    throw InputError("--color-by " + options.colorBy + ": expected energy-ratio, min-angle or radius-ratio");
  style.title = options.title;
  // A picture of a larger size keeps lines and text in proportion.
  style.uiScale = static_cast<float>(std::max(1.0, std::min(options.width / 1280.0, options.height / 800.0)));
  Snapshot2 snapshot = Snapshot2::of(mesh, iteration, energy);
  snapshot.connectivityVersion = snapshot.positionsVersion = 1;
  render::writePicture2(snapshot, style, options.width, options.height, path);
}

void writeMeshPicture3(const TetMesh& mesh, const PictureOptions& options, const std::string& path) {
  render::Picture3Options r;
  r.width = options.width;
  r.height = options.height;
  r.style.title = options.title;
  r.style.uiScale =
      static_cast<float>(std::max(1.0, std::min(options.width / 1280.0, options.height / 800.0)));
  std::vector<double> values;
  std::string name;
  const std::string by = options.colorBy.empty() ? "min-dihedral" : options.colorBy;
  if (by == "energy-ratio") {
    values = tetEnergyRatios(mesh.points, mesh.tets);
    name = "energy ratio E / E_reg";
    r.style.rangeLo = 0.0;
    r.style.rangeHi = 1.0;
  } else if (by == "min-dihedral" || by == "radius-ratio") {
    const std::vector<TetQuality> q = tetQualities(mesh.points, mesh.tets);
    values.reserve(q.size());
    for (const TetQuality& t : q)
      values.push_back(by == "min-dihedral" ? t.minDihedralDeg : t.radiusRatio);
    if (by == "radius-ratio") {
      name = "radius ratio 3r / R";
      r.style.rangeLo = 0.0;
      r.style.rangeHi = 1.0;
    } else {
      name = "min dihedral angle (deg)";
    }
  } else {
    throw InputError("--color-by " + by +
                     ": a 3D mesh is coloured by min-dihedral, energy-ratio or radius-ratio");
  }
  render::writePicture3(mesh, values, name, r, path);
}

} // namespace vdt
