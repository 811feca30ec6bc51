#include "app/cli/report_json.h"

#include <cmath>

namespace vdt {
namespace {

// The keys of both dimensions' reports; each adds its own measures.
template <class Quality> nlohmann::json sharedKeys(const Quality& q) {
  return {
      {"simplices", q.simplices}, {"energy", q.energy},     {"energy_ratio", q.energyRatio},
      {"delaunay", q.delaunay},   {"inverted", q.inverted},
  };
}

} // namespace

nlohmann::json toJson(const Quality2& q) {
  nlohmann::json j = sharedKeys(q);
  j.update({
      {"angle_min_deg", q.angleMinDeg},
      {"angle_max_deg", q.angleMaxDeg},
      {"frac_min_angle_lt_30", q.fracMinAngleLt30},
      {"frac_angles_50_70", q.fracAngles50to70},
      {"cross_ratio_frac_0_9_1_1", q.crossRatioFrac09to11},
      {"radius_ratio_min", q.radiusRatioMin},
      {"angle_histogram", q.angleHistogram},
  });
  return j;
}

nlohmann::json toJson(const Quality3& q) {
  nlohmann::json j = sharedKeys(q);
  j.update({
      {"dihedral_min_deg", q.dihedralMinDeg},
      {"dihedral_max_deg", q.dihedralMaxDeg},
      {"frac_min_dihedral_lt_10", q.fracMinDihedralLt10},
      {"frac_min_dihedral_lt_20", q.fracMinDihedralLt20},
      {"frac_max_dihedral_gt_160", q.fracMaxDihedralGt160},
      {"min_sine_min", q.minSineMin},
      {"volume_length_min", q.volumeLengthMin},
      {"radius_ratio_min", q.radiusRatioMin},
      {"interior_slivers", q.interiorSlivers},
      {"not_delaunay_faces", q.notDelaunayFaces},
      {"dihedral_histogram", q.dihedralHistogram},
  });
  return j;
}

nlohmann::json toJson(const BoundaryShape& before, const BoundaryShape& after, const std::string& measure) {
  nlohmann::json j{
      {"facets", before.facets.size()},
      {"kept", before.facets == after.facets && before.regions.size() == after.regions.size()},
      {measure + "_before", before.measure},
      {measure + "_after", after.measure},
      {measure + "_relative_change", measureChange(before, after)},
  };
  if (!before.regions.empty()) {
    nlohmann::json regions = nlohmann::json::array();
    for (std::size_t i = 0; i < before.regions.size(); ++i) {
      const double b = before.regions[i].second;
      const double a = i < after.regions.size() ? after.regions[i].second : 0.0;
      regions.push_back({{"tag", before.regions[i].first},
                         {measure + "_before", b},
                         {measure + "_after", a},
                         {measure + "_relative_change", b != 0.0 ? std::abs(a - b) / std::abs(b) : 0.0}});
    }
    j["regions"] = std::move(regions);
  }
  return j;
}

} // namespace vdt
