# Dear ImGui panels: read a snapshot (2D or 3D) and the worker's status and history,
# emit commands. No GL, no GLFW: the app owns the backend and the renderer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB_RECURSE VDT_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vdt_ui STATIC ${VDT_UI_SOURCES})
target_include_directories(vdt_ui PUBLIC ${CMAKE_SOURCE_DIR}/src)
# SYSTEM: ImGui's headers are not warning-clean under -Wconversion -Wshadow.
target_include_directories(vdt_ui SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(vdt_ui PUBLIC vdt_optim vdt_core PkgConfig::IMGUI PRIVATE vdt_warnings)
