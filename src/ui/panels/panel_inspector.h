#pragma once
// The inspector of both dimensions: a field for the selected element's
// index (set by a click on the view, or typed) and the gradient-arrows
// switch, then the element's numbers in narrow tables (the panel is a side
// column) and its energy. What the tables hold is the dimension's:
// panel_inspector2.h (a triangle), panel_inspector3.h (a tet).
#include "ui/widgets/panel_common.h"

#include <cstddef>
#include <initializer_list>

namespace vdt::ui {

struct InspectorLabels {
  const char* element;      // the field's label: "triangle", "tet"
  const char* widestIndex;  // the field is as wide as this text, with its +/- buttons
  const char* fieldTooltip; // how to select one
  const char* noneSelected; // shown instead of the numbers
};

// The index field (a typed index is kept within [-1, count - 1]) and the
// gradient-arrows checkbox; fieldRect, when given, receives the field's
// frame.
void drawInspectorField(const InspectorLabels& labels, int count, int& selected, bool& showGradients,
                        ItemRect* fieldRect);

// The whole inspector: the field, then inspect(selected) (an inspection
// with a `valid` flag) drawn by body, or labels.noneSelected. Returns
// whether an element was shown.
template <class Inspect, class Body>
bool drawInspector(const InspectorLabels& labels, int count, int& selected, bool& showGradients,
                   ItemRect* fieldRect, Inspect inspect, Body body) {
  drawInspectorField(labels, count, selected, showGradients, fieldRect);
  const auto inspection = inspect(selected);
  if (!inspection.valid) {
    ImGui::TextDisabled("%s", labels.noneSelected);
    return false;
  }
  body(inspection);
  return true;
}

// One of the inspector's tables: `rows` rows under these column headers,
// row(i) filling row i with cellText.
template <class Row>
void drawInspectorTable(const char* id, std::initializer_list<const char*> headers, std::size_t rows,
                        Row row) {
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable(id, int(headers.size()), flags))
    return;
  for (const char* header : headers)
    ImGui::TableSetupColumn(header);
  ImGui::TableHeadersRow();
  // A header in the measure glossary explains its column when hovered.
  int column = 0;
  for (const char* header : headers) {
    const char* tip = measureTip(header);
    if (tip && (ImGui::TableGetColumnFlags(column) & ImGuiTableColumnFlags_IsHovered) &&
        ImGui::IsWindowHovered())
      showTooltip(tip);
    ++column;
  }
  for (std::size_t i = 0; i < rows; ++i) {
    ImGui::TableNextRow();
    row(i);
  }
  ImGui::EndTable();
}

// Text formatted as printf formats `fmt`, in `column` of the table row being filled.
template <class... Args> void cellText(int column, const char* fmt, Args... args) {
  ImGui::TableSetColumnIndex(column);
  ImGui::Text(fmt, args...);
}

// The element's energy and its ratio to the regular element's, explained by
// `tooltip`.
void drawElementEnergy(double energy, double ratio, const char* tooltip);

} // namespace vdt::ui
