# The `vdt` executable: subcommand parsing, the headless commands, and the
# window (GLFW + Dear ImGui) over the worker, renderer and panels.
find_package(glfw3 3.3 REQUIRED)

# Dear ImGui's OpenGL 3 backend built against glad (see imgui_opengl3_backend.cpp).
# An OBJECT library: its symbols then win over the copy inside libimgui.a.
set(VDT_IMGUI_BACKEND_SRC /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${VDT_IMGUI_BACKEND_SRC})
  message(FATAL_ERROR "${VDT_IMGUI_BACKEND_SRC} not found: install libimgui-dev")
endif()
add_library(vdt_imgui_gl3 OBJECT gui/imgui_opengl3_backend.cpp)
target_compile_definitions(vdt_imgui_gl3 PRIVATE VDT_IMGUI_OPENGL3_BACKEND="${VDT_IMGUI_BACKEND_SRC}")
target_include_directories(vdt_imgui_gl3 SYSTEM PRIVATE /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(vdt_imgui_gl3 PRIVATE vdt_glad)

file(GLOB_RECURSE VDT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
list(REMOVE_ITEM VDT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gui/imgui_opengl3_backend.cpp)
add_library(vdt_app STATIC ${VDT_APP_SOURCES} $<TARGET_OBJECTS:vdt_imgui_gl3>)
target_include_directories(vdt_app SYSTEM PRIVATE /usr/include/imgui/backends)
target_link_libraries(vdt_app PUBLIC vdt_ui vdt_render vdt_optim vdt_core CLI11::CLI11 nlohmann_json::nlohmann_json glfw
                      PRIVATE vdt_warnings)
add_executable(vdt main.cpp)
target_link_libraries(vdt PRIVATE vdt_app vdt_warnings)
set_target_properties(vdt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
