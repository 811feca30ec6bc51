// Dear ImGui's OpenGL 3 backend, compiled here against the project's glad
// loader. The copy inside Debian's libimgui.a loads GL through GLX on its
// own and fails under OSMesa (STACK.md); this object file takes precedence
// over the archive's, so the window and offscreen pictures share one loader.
#include <glad/gl.h>
#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include VDT_IMGUI_OPENGL3_BACKEND
