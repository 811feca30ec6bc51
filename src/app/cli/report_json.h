#pragma once
// JSON forms of the reports, with the key names fixed by SPEC §3.
#include "optim/report/boundary_shape.h"
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"

#include <nlohmann/json.hpp>
#include <string>

namespace vdt {

nlohmann::json toJson(const Quality2& q);
nlohmann::json toJson(const Quality3& q);
// stats.json's "boundary": {"facets", "kept" (every facet, interfaces
// included, there with identical coordinates), "<measure>_before",
// "<measure>_after", "<measure>_relative_change", and with regions
// "regions": [{"tag", the same three per region}]}, measure being "area" or
// "volume".
nlohmann::json toJson(const BoundaryShape& before, const BoundaryShape& after, const std::string& measure);

} // namespace vdt
