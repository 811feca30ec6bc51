# Drawing of mesh snapshots with OpenGL 3.3 core, in a window (the app gives
# the context) or offscreen through OSMesa; PNG output. Uses core only: no
# ImGui, no optimiser, no GLFW.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb) # stb_image_write, stb_easy_font

# The GL loader, generated at build time from the specs glad ships
# (--reproducible: without it glad tries to download them).
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(VDT_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${VDT_GLAD_DIR}/include/glad/gl.h ${VDT_GLAD_DIR}/include/KHR/khrplatform.h ${VDT_GLAD_DIR}/src/gl.c
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions "" --out-path ${VDT_GLAD_DIR} c
  COMMENT "Generating the OpenGL 3.3 core loader (glad)"
  VERBATIM)
# The project has no C language enabled; glad's output is valid C++ too.
set_source_files_properties(${VDT_GLAD_DIR}/src/gl.c PROPERTIES LANGUAGE CXX)
add_library(vdt_glad STATIC ${VDT_GLAD_DIR}/src/gl.c ${VDT_GLAD_DIR}/include/glad/gl.h)
target_include_directories(vdt_glad SYSTEM PUBLIC ${VDT_GLAD_DIR}/include)
set_target_properties(vdt_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shaders (top-level shaders/) become string constants in the library, so the
# executable does not read the source tree at run time.
file(GLOB VDT_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(VDT_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${VDT_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${VDT_EMBEDDED_SHADERS}" "-DINPUTS=${VDT_SHADER_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gl/embed_shaders.cmake
  DEPENDS ${VDT_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/gl/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

file(GLOB_RECURSE VDT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vdt_render STATIC ${VDT_RENDER_SOURCES} ${VDT_EMBEDDED_SHADERS})
target_include_directories(vdt_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
# The generated file includes render/gl/shader_sources.h from the source tree.
set_source_files_properties(${VDT_EMBEDDED_SHADERS} PROPERTIES INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vdt_render PUBLIC vdt_core vdt_glad PRIVATE PkgConfig::OSMESA PkgConfig::STB vdt_warnings)
