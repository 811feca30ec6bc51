# Geometry: predicates, 2D mesh, Delaunay, flips, quality, validation, file IO.
# No GL, no ImGui, no optimiser.
file(GLOB_RECURSE VDT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vdt_core STATIC ${VDT_CORE_SOURCES})
target_include_directories(vdt_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vdt_core PUBLIC OpenMeshCore glm::glm TBB::tbb PRIVATE vdt_warnings)
# Shewchuk's expansion arithmetic needs strict IEEE double evaluation.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/exact/predicates2.cpp ${CMAKE_CURRENT_SOURCE_DIR}/exact/predicates3.cpp PROPERTIES COMPILE_OPTIONS "-fno-fast-math;-ffp-contract=off")
