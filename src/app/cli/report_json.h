#pragma once
// JSON forms of the reports, with the key names fixed by SPEC §3.
#include "optim/report/evaluate2.h"
#include "optim/report/evaluate3.h"

#include <nlohmann/json.hpp>

namespace vdt {

nlohmann::json toJson(const Quality2& q);
nlohmann::json toJson(const Quality3& q);

} // namespace vdt
