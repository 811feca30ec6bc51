#include "ui/panels/panels3.h"

#include "core/tet/quality3.h" // kRegularTetDihedralDeg
#include "ui/panels/panel_inspector3.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace vdt::ui {

namespace {

constexpr std::array<const char*, 2> kDomains3{"cube", "cube-shell"};
constexpr std::array<const char*, kColourBy3Count> kColourNames{"min dihedral angle (deg)", "energy ratio",
                                                                "radius ratio 3r/R"};
constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};

float labelWidth(const char* widest) {
  return ImGui::CalcTextSize(widest).x + ImGui::GetStyle().ItemInnerSpacing.x;
}

void drawOptimiser(const WorkerStatus& status, OptimiserPanelState3& state, UiCommands3& out) {
  drawOptimiserControls<SetOptions3>(status, state, out,
                                     "fast: all vertices at once, L-BFGS + line search.\n"
                                     "thesis: vertex by vertex, normalised gradient step.");
  ImGui::Text("iterations %d   %s%s", status.iteration, phaseName(status.phase),
              status.converged ? "   converged" : "");
  drawWorkerProblems(status.hasScene, status.error);
}

void drawScene(ScenePanelState3& state, UiCommands3& out) {
  const SceneChoices choices{kDomains3,
                             "cube: uniform random points in the unit cube.\n"
                             "cube-shell: a grid on the cube's surface, random points inside.",
                             9,
                             10'000'000,
                             "Number of points.",
                             3,
                             "disk-ring"};
  if (drawSceneSpec(state.spec, choices, labelWidth("domain"), state.regenerateRect,
                    state.otherDimensionRect))
    out.push(Regenerate{state.spec});
  if (drawLoadRow(
          state.path, "3D points or mesh file",
          ".mesh .node .ele .vtk meshes (re-triangulated) or xyz points; or drop a file on the window.",
          state.pathRect, state.loadRect))
    out.push(LoadFile{state.path});
}

void drawView(ViewSettings3& view, ViewPanelState3& rects, UiCommands3& out) {
  const float labelW = labelWidth("threshold");
  int colour = int(view.colourBy);
  ImGui::SetNextItemWidth(-labelW);
  if (ImGui::Combo("colour", &colour, kColourNames.data(), int(kColourNames.size())))
    view.colourBy = ColourBy3(colour);
  ImGui::Checkbox("wireframe (W)", &view.wireframe);
  rects.wireframeRect = lastItemRect();
  ImGui::SameLine();
  ImGui::Checkbox("legend", &view.showLegend);

  ImGui::Checkbox("slice (X)", &view.slice);
  rects.sliceRect = lastItemRect();
  itemTooltip("Cut away the whole tets beyond a plane, to see inside.");
  ImGui::BeginDisabled(!view.slice);
  for (int a = 0; a < 3; ++a) {
    ImGui::SameLine();
    ImGui::RadioButton(kAxes[std::size_t(a)], &view.sliceAxis, a);
  }
  ImGui::SetNextItemWidth(-labelW);
  ImGui::SliderFloat("position", &view.slicePosition, 0.0f, 1.0f, "%.2f");
  rects.sliceSliderRect = lastFrameRect("position");
  itemTooltip("Where the plane lies across the mesh: tets whose centre is beyond it are hidden.");
  ImGui::EndDisabled();
  view.slicePosition = std::clamp(view.slicePosition, 0.0f, 1.0f);

  ImGui::SetNextItemWidth(-labelW);
  ImGui::SliderFloat("shrink", &view.shrink, 0.3f, 1.0f, "%.2f");
  rects.shrinkSliderRect = lastFrameRect("shrink");
  itemTooltip("Tets shrunk towards their centres, so each reads as a solid of its own (1: full size).");
  view.shrink = std::clamp(view.shrink, 0.05f, 1.0f);

  ImGui::Checkbox("only tets worse than", &view.filter);
  rects.filterRect = lastItemRect();
  itemTooltip("Show only the tets whose value (the quantity coloured by) is below the threshold:\n"
              "with the minimum dihedral angle, the slivers.");
  ImGui::BeginDisabled(!view.filter);
  float& threshold = view.filterThreshold[int(view.colourBy)];
  const float hi = float(colourByMax(view.colourBy));
  ImGui::SetNextItemWidth(-labelW);
  ImGui::SliderFloat("threshold", &threshold, 0.0f, hi,
                     view.colourBy == ColourBy3::MinDihedral ? "%.1f deg" : "%.3f");
  rects.thresholdSliderRect = lastFrameRect("threshold");
  ImGui::EndDisabled();
  threshold = std::clamp(threshold, 0.0f, hi);

  if (ImGui::Button("Fit view (F)"))
    out.push(FitView{});
  rects.fitRect = lastItemRect();
  ImGui::SameLine();
  if (ImGui::Button("Reset view"))
    out.push(ResetView3{});
  rects.resetViewRect = lastItemRect();
  itemTooltip("Back to the default camera angles, fitted.");
}

void drawStatistics(const PanelInputs3& in) {
  const Snapshot3* s = in.snapshot.get();
  if (!s) {
    ImGui::TextDisabled(in.status.hasScene ? "building the scene..." : "no scene loaded");
    return;
  }
  if (!ImGui::BeginTable("##stats3", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
    return;
  char buf[96];
  auto row = [&](const char* label, const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    tableRow(label, buf);
  };
  const Quality3& q = s->quality;
  row("iteration", "%d", s->iteration);
  row("vertices", "%zu (%zu hull)", s->vertices, s->boundaryVertices);
  row("tets", "%zu", q.simplices);
  row("tets shown", "%zu", in.shownTets);
  row("energy", "%.10g", s->energy);
  row("energy ratio", "%.6f", q.energyRatio);
  row("min dihedral", "%.3f deg", q.dihedralMinDeg);
  row("max dihedral", "%.3f deg", q.dihedralMaxDeg);
  row("min dihedral < 10 deg", "%.2f%% of tets", 100.0 * q.fracMinDihedralLt10);
  row("min dihedral < 20 deg", "%.2f%% of tets", 100.0 * q.fracMinDihedralLt20);
  row("interior slivers", "%zu", q.interiorSlivers);
  row("Delaunay", "%s", q.delaunay ? "yes" : "NO");
  if (q.inverted > 0)
    row("inverted tets", "%zu", q.inverted);
  if (s->iteration > 0) {
    const IterationRecord3& l = s->last;
    row("flips last iteration", "%zu", l.flips);
    row("  2-3 / 3-2 / 4-4", "%zu / %zu / %zu", l.flips23, l.flips32, l.flips44);
    row("repair path", "%s", l.stuckRepairs > 0 ? "flips stuck: rebuilt" : "flips");
    if (l.stuckRepairs > 0)
      row("  stuck repairs", "%zu", l.stuckRepairs);
    row("max move", "%.3g", l.maxDisplacement);
    row("iteration time", "%.1f ms", 1e3 * l.seconds);
  } else {
    row("flips last iteration", "%s", "-");
  }
  if (s->vertexStep.vertex != VertexStep3::kNone) {
    const VertexStep3& v = s->vertexStep;
    row("vertex step", "vertex %u (%zu done)", v.vertex, s->verticesDone);
    row("  move", "%s",
        v.moved ? (v.repair.stuckRepairs > 0 ? "moved, flips stuck: rebuilt" : "moved")
                : "skipped (would invert a tet)");
    row("  flips", "%zu", v.repair.flips);
  }
  // The history counts every iteration, also those the UI was not shown.
  std::size_t rebuilt = 0;
  for (const HistoryRow& r : in.history)
    rebuilt += r.rebuilds > 0 ? 1 : 0;
  if (!in.history.empty())
    row("iterations rebuilt", "%zu of %zu", rebuilt, in.history.size());
  ImGui::EndTable();
}

float plotHeight(int parts) {
  const float avail = ImGui::GetContentRegionAvail().y;
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  return std::max((avail - float(parts - 1) * spacing) / float(parts), 80.0f);
}

void drawEnergyPlot(const PanelInputs3& in, PlotsState3& state) {
  ImGui::Checkbox("log deficit", &state.logDeficit);
  itemTooltip("Plot E_best - E_k on a log scale (E_best: the largest energy so far).");
  std::vector<double> x, y;
  energySeries3(in.status, in.history, state.logDeficit, x, y);
  const Snapshot3* current = in.snapshot.get();
  const LinePlot plot = energyPlot(x, y, state.logDeficit, in.status.initial.energy, current != nullptr,
                                   current ? current->iteration : 0, current ? current->energy : 0.0);
  drawLinePlot("##energy3", plot, ImVec2(-1.0f, plotHeight(1)));
}

void drawMinDihedralPlot(const PanelInputs3& in, PlotsState3& state) {
  ImGui::Checkbox("% of tets < 10 deg", &state.sliverFraction);
  itemTooltip("Plot the share of tets whose smallest dihedral angle is below 10 deg\n"
              "instead of the smallest angle of all (which a single hull sliver decides).");
  if (in.snapshot) {
    ImGui::SameLine();
    const Quality3& q = in.snapshot->quality;
    ImGui::TextDisabled(state.sliverFraction ? "now %.2f%%" : "now %.3g deg",
                        state.sliverFraction ? 100.0 * q.fracMinDihedralLt10 : q.dihedralMinDeg);
  }
  std::vector<double> x, y;
  minDihedralSeries3(in.status, in.history, state.sliverFraction, x, y);
  LinePlot plot;
  plot.xLabel = "iteration";
  plot.wholeX = true;
  plot.yLabel = state.sliverFraction ? "tets with min dihedral < 10 deg (%)" : "min dihedral (deg)";
  plot.series.push_back({state.sliverFraction ? "< 10 deg" : "min dihedral", x, y, 0});
  if (in.snapshot && !y.empty()) {
    plot.hasMarker = true;
    plot.markerX = double(in.snapshot->iteration);
    const Quality3& q = in.snapshot->quality;
    plot.markerY = state.sliverFraction ? 100.0 * q.fracMinDihedralLt10 : q.dihedralMinDeg;
  }
  drawLinePlot("##mindihedral3", plot, ImVec2(-1.0f, plotHeight(1)));
}

void drawDihedralHistogram(const Snapshot3* s, PlotsState3& state) {
  static constexpr int kBins[] = {1, 2, 3, 5, 10};
  static constexpr const char* kBinNames[] = {"1 deg", "2 deg", "3 deg", "5 deg", "10 deg"};
  int index = 0;
  for (int i = 0; i < 5; ++i)
    if (kBins[i] == state.binDeg)
      index = i;
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("10 deg").x + ImGui::GetFrameHeight() +
                          2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::Combo("bin", &index, kBinNames, 5))
    state.binDeg = kBins[index];
  ImGui::SameLine();
  ImGui::Checkbox("iteration 0", &state.showInitial);
  itemTooltip("Outline: the distribution at iteration 0 of this run.");
  Histogram h;
  h.lo = 0.0;
  h.hi = 180.0;
  h.binWidth = double(state.binDeg);
  h.xLabel = "dihedral angle (deg)";
  if (s) {
    h.counts = mergeBins(s->quality.dihedralHistogram, state.binDeg);
    // Iteration 0 is its own overlay.
    const Snapshot3* zero = s->initial ? s->initial.get() : s->iteration == 0 ? s : nullptr;
    if (state.showInitial && zero)
      h.overlay = mergeBins(zero->quality.dihedralHistogram, state.binDeg);
  }
  drawHistogram("##dihedral3", h, ImVec2(-1.0f, plotHeight(1)));
}

} // namespace

const char* colourByName(ColourBy3 c) {
  return kColourNames[std::size_t(c)];
}

double colourByMax(ColourBy3 c) {
  return c == ColourBy3::MinDihedral ? kRegularTetDihedralDeg : 1.0;
}

const std::vector<double>& colourValues(const TetValues3& values, ColourBy3 c) {
  switch (c) {
  case ColourBy3::EnergyRatio:
    return values.energyRatio;
  case ColourBy3::RadiusRatio:
    return values.radiusRatio;
  case ColourBy3::MinDihedral:
    break;
  }
  return values.minDihedralDeg;
}

void energySeries3(const WorkerStatus& status, std::span<const HistoryRow> history, bool deficit,
                   std::vector<double>& x, std::vector<double>& y) {
  iterationSeries(
      status.hasScene, status.initial.energy, history, [](const HistoryRow& row) { return row.energy; }, x,
      y);
  if (deficit)
    toDeficit(y);
}

void minDihedralSeries3(const WorkerStatus& status, std::span<const HistoryRow> history, bool sliverFraction,
                        std::vector<double>& x, std::vector<double>& y) {
  iterationSeries(
      status.hasScene, sliverFraction ? 100.0 * status.initial.fracMinAngleLt10 : status.initial.minAngleDeg,
      history,
      [&](const HistoryRow& row) { return sliverFraction ? 100.0 * row.fracMinAngleLt10 : row.minAngleDeg; },
      x, y);
}

std::vector<std::size_t> mergeBins(std::span<const std::size_t> bins, int factor) {
  const std::size_t f = std::size_t(std::max(factor, 1));
  std::vector<std::size_t> out((bins.size() + f - 1) / f, 0);
  for (std::size_t i = 0; i < bins.size(); ++i)
    out[i / f] += bins[i];
  return out;
}

void handleShortcuts3(const PanelInputs3& in, PanelState3& state, UiCommands3& out) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.KeyCtrl || io.KeyAlt || io.KeySuper)
    return;
  const KeyMap3& k = state.keys;
  if (io.KeyShift) {
    // Orbit: the scene turns the way the arrow points.
    const double d = k.orbitStepDeg;
    if (keyPressed(k.left, true))
      out.push(Orbit3{d, 0.0});
    if (keyPressed(k.right, true))
      out.push(Orbit3{-d, 0.0});
    if (keyPressed(k.up, true))
      out.push(Orbit3{0.0, d});
    if (keyPressed(k.down, true))
      out.push(Orbit3{0.0, -d});
    return;
  }
  if (in.status.hasScene) {
    pushRunCommands(runKeysPressed(k.common), in.status.playing, state.optimiser.stepCount,
                    state.optimiser.perFrame, out);
    if (state.optimiser.options.scheme == Scheme::Thesis && keyPressed(k.common.stepVertex, true))
      out.push(StepVertex{});
  }
  if (keyPressed(k.common.screenshot, false))
    out.push(Screenshot{state.exporting.scale, state.exporting.withPanels});
  if (keyPressed(k.common.fitView, false))
    out.push(FitView{});
  if (keyPressed(k.wireframe, false))
    state.view.wireframe = !state.view.wireframe;
  if (keyPressed(k.slice, false))
    state.view.slice = !state.view.slice;
}

void drawPanels3(const PanelInputs3& in, PanelState3& state, UiCommands3& out) {
  const bool relayout = updateLayout(state.layout, state.layoutDisplaySize);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse;

  placeWindow(state.layout.controls, relayout);
  if (ImGui::Begin("Controls", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Optimiser", ImGuiTreeNodeFlags_DefaultOpen))
      drawOptimiser(in.status, state.optimiser, out);
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen))
      drawScene(state.scene, out);
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen))
      drawView(state.view, state.viewRects, out);
    if (ImGui::CollapsingHeader("Export"))
      pushExportCommands(drawExportControls(state.exporting,
                                            "The format follows the extension: .mesh (Medit), .node/.ele "
                                            "(TetGen), .vtk",
                                            nullptr),
                         state.exporting, out);
    drawMessage(in.message, in.messageIsError);
    drawKeysHint(
        "Keys: Space play/pause, N or Right step, V vertex step (thesis), R reset, S screenshot, F fit view, "
        "W wireframe, X slice, Shift+arrows orbit, Ctrl+Q quit. Mouse: left click inspects a tet, left drag "
        "orbits, right or "
        "middle drag pans, wheel zooms.");
  }
  ImGui::End();

  placeWindow(state.layout.details, relayout);
  if (ImGui::Begin("Mesh", nullptr, flags)) {
    if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen))
      drawStatistics(in);
    if (ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen))
      drawInspectorPanel3(in.snapshot.get(), state.view, &state.inspectorFieldRect);
  }
  ImGui::End();

  placeWindow(state.layout.plots, relayout);
  if (ImGui::Begin("Plots", nullptr,
                   flags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    if (ImGui::BeginTable("##plots3", 3, ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      drawEnergyPlot(in, state.plots);
      ImGui::TableSetColumnIndex(1);
      drawMinDihedralPlot(in, state.plots);
      ImGui::TableSetColumnIndex(2);
      drawDihedralHistogram(in.snapshot.get(), state.plots);
      ImGui::EndTable();
    }
  }
  ImGui::End();

  handleShortcuts3(in, state, out);
}

} // namespace vdt::ui
