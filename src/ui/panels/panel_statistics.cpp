#include "ui/panels/panel_statistics.h"

#include <algorithm>

namespace vdt::ui {

const HistoryRow* historyRow(std::span<const HistoryRow> history, int iteration) {
  if (iteration < 1 || std::size_t(iteration) > history.size())
    return nullptr;
  const HistoryRow& row = history[std::size_t(iteration) - 1];
  return row.iteration == iteration ? &row : nullptr;
}

void addEnergyRows(StatisticsRows& rows, double energy, double energyRatio, const char* angle,
                   double minAngleDeg, double maxAngleDeg) {
  addRow(rows, "energy", "%.8g", energy); // fits a split view column
  addRow(rows, "energy ratio", "%.6f", energyRatio);
  addMeasure(rows, (std::string("min ") + angle).c_str(), "deg", "%.3f", minAngleDeg);
  addMeasure(rows, (std::string("max ") + angle).c_str(), "deg", "%.3f", maxAngleDeg);
}

namespace {

const StatisticsRow* rowOf(const StatisticsRows& rows, const std::string& label) {
  for (const StatisticsRow& r : rows)
    if (r.label == label)
      return &r;
  return nullptr;
}

// The unit of the row `label` in any column.
std::string unitOf(std::span<const StatisticsColumn> columns, const std::string& label) {
  for (const StatisticsColumn& c : columns)
    if (const StatisticsRow* r = c.rows ? rowOf(*c.rows, label) : nullptr; r && !r->unit.empty())
      return r->unit;
  return {};
}

} // namespace

std::vector<StatisticsTableRow> statisticsTable(std::span<const StatisticsColumn> columns) {
  // The labels of all columns: the first's in its order, then those only a
  // later one has.
  std::vector<std::string> labels;
  for (const StatisticsColumn& c : columns)
    if (c.rows)
      for (const StatisticsRow& r : *c.rows)
        if (std::find(labels.begin(), labels.end(), r.label) == labels.end())
          labels.push_back(r.label);
  const bool unitInLabel = columns.size() > 1;
  std::vector<StatisticsTableRow> table;
  for (const std::string& label : labels) {
    StatisticsTableRow row;
    row.key = label;
    const std::string unit = unitOf(columns, label);
    row.label = unitInLabel && !unit.empty() ? label + " (" + unit + ")" : label;
    for (const StatisticsColumn& c : columns) {
      const StatisticsRow* r = c.rows ? rowOf(*c.rows, label) : nullptr;
      if (!r)
        row.cells.push_back(label == "iteration" && !c.rows ? c.absent : "-");
      else
        row.cells.push_back(unitInLabel || r->unit.empty() ? r->value : r->value + " " + r->unit);
    }
    table.push_back(std::move(row));
  }
  return table;
}

void drawStatisticsTable(const char* id, std::span<const StatisticsColumn> columns) {
  if (columns.size() == 1 && !columns[0].rows) {
    ImGui::TextDisabled("%s", columns[0].absent);
    return;
  }
  const bool headed = std::any_of(columns.begin(), columns.end(),
                                  [](const StatisticsColumn& c) { return c.heading != nullptr; });
  const std::vector<StatisticsTableRow> table = statisticsTable(columns);
  // Several runs' columns may be wider than the panel: they then scroll
  // sideways under the labels, which stay, and the table is as tall as its
  // rows (a scrolling table is a child window, which would take the rest of
  // the panel's height).
  ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  ImVec2 size(0.0f, 0.0f);
  if (columns.size() > 1) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float rowHeight = ImGui::GetTextLineHeight() + 2.0f * style.CellPadding.y;
    flags |= ImGuiTableFlags_ScrollX;
    size.y = rowHeight * float(table.size() + (headed ? 1 : 0)) + style.ScrollbarSize + 2.0f;
  }
  if (!ImGui::BeginTable(id, int(columns.size()) + 1, flags, size))
    return;
  if (columns.size() > 1)
    ImGui::TableSetupScrollFreeze(1, 0);
  if (headed) {
    ImGui::TableSetupColumn("");
    for (const StatisticsColumn& c : columns)
      ImGui::TableSetupColumn(c.heading ? c.heading : "");
    ImGui::TableHeadersRow();
  }
  for (const StatisticsTableRow& row : table) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(row.label.c_str());
    // A label with an entry in the measure glossary says what it is when hovered.
    const char* tip = measureTip(row.key);
    if (tip)
      itemTooltip(tip);
    for (std::size_t k = 0; k < row.cells.size(); ++k) {
      ImGui::TableSetColumnIndex(int(k) + 1);
      ImGui::TextUnformatted(row.cells[k].c_str());
      if (tip)
        itemTooltip(tip);
    }
  }
  ImGui::EndTable();
}

} // namespace vdt::ui
