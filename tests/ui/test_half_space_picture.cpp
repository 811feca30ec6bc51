// The upper half-space picture: its projection puts the walls' tops above
// the plane and the near side in front, it draws the whole tetrahedron, and
// a drag on it turns it.
#include "headless_panels.h"
#include "ui/widgets/half_space_picture.h"

#include <cmath>

namespace vdt::ui {
namespace {

TEST(HalfSpaceProjection, UpIsUpAndTheNearSideIsNearer) {
  HalfSpaceCamera camera;
  const ImVec2 floor = halfSpaceProject(camera, {0.0, 0.0, 0.0});
  const ImVec2 high = halfSpaceProject(camera, {0.0, 0.0, 1.5});
  EXPECT_LT(high.y, floor.y); // screen y grows downwards
  EXPECT_NEAR(high.x, floor.x, 1e-6);
  // Looking down from above, the top of the hemisphere is nearer than the plane under it.
  float dTop = 0.0f, dFloor = 0.0f;
  halfSpaceProject(camera, {0.0, 0.0, 1.0}, &dTop);
  halfSpaceProject(camera, {0.0, 0.0, 0.0}, &dFloor);
  EXPECT_GT(dTop, dFloor);
  // The eye's side of the circle is nearer than the far side.
  const double yaw = camera.yawDeg * 3.14159265358979 / 180.0;
  const glm::dvec3 toward{-std::sin(yaw), std::cos(yaw), 0.0}; // away from the eye
  float dNear = 0.0f, dFar = 0.0f;
  halfSpaceProject(camera, -toward, &dNear);
  halfSpaceProject(camera, toward, &dFar);
  EXPECT_GT(dNear, dFar);
}

class HalfSpacePicture : public HeadlessPanels {
protected:
  void drawFrame() override {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 400));
    ImGui::Begin("picture");
    drawHalfSpacePicture("##hs", tet_, names_, camera_, ImVec2(300.0f, 300.0f));
    ImGui::End();
  }
  IdealTetrahedron tet_ = idealTetrahedron({0.0, 0.0}, {1.0, 0.0}, {0.3, 0.7});
  unsigned names_[3] = {4, 5, 6};
  HalfSpaceCamera camera_;
};

TEST_F(HalfSpacePicture, DrawsEveryFaceAndEdgeAndADragTurnsIt) {
  settle();
  const ImDrawData* d = ImGui::GetDrawData();
  ASSERT_TRUE(d->Valid);
  // The floor's and the walls' pieces and the edges: thousands of vertices.
  EXPECT_GT(d->TotalVtxCount, int(tet_.floor.size() * 3 + 3 * (tet_.arcs[0].size() - 1) * 4));

  const float yaw = camera_.yawDeg, pitch = camera_.pitchDeg;
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 start(150.0f, 150.0f);
  io.MousePos = start;
  frame();
  io.MouseDown[0] = true;
  frame();
  for (int k = 1; k <= 5; ++k) {
    io.MousePos = ImVec2(start.x + 10.0f * float(k), start.y + 4.0f * float(k));
    frame();
  }
  io.MouseDown[0] = false;
  frame();
  EXPECT_NE(camera_.yawDeg, yaw);
  EXPECT_NE(camera_.pitchDeg, pitch);
  EXPECT_GE(camera_.pitchDeg, 3.0f);
  EXPECT_LE(camera_.pitchDeg, 89.0f);
}

} // namespace
} // namespace vdt::ui
