#include "render/view/style2.h"

namespace vdt::render {

const char* quantityLabel(Quantity2 q) {
  switch (q) {
  case Quantity2::EnergyRatio:
    return "energy ratio";
  case Quantity2::MinAngle:
    return "min angle (deg)";
  case Quantity2::RadiusRatio:
    return "radius ratio 2r/R";
  }
  return "?";
}

ValueRange defaultRange(Quantity2 q) {
  switch (q) {
  case Quantity2::EnergyRatio:
    return {false, 0.8f, 1.0f};
  case Quantity2::MinAngle:
    return {false, 0.0f, 60.0f};
  case Quantity2::RadiusRatio:
    return {false, 0.0f, 1.0f};
  }
  return {};
}

} // namespace vdt::render
