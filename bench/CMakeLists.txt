# Benchmark programs: they print figures and assert nothing about time.
# Only the comparisons against CGAL link it (CGAL adds -frounding-math).
find_package(CGAL REQUIRED)
set(VDT_BENCH_WITH_CGAL bench_delaunay2d bench_delaunay3d bench_predicates)
file(GLOB VDT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${VDT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vdt_optim vdt_core)
  if(name IN_LIST VDT_BENCH_WITH_CGAL)
    target_link_libraries(${name} PRIVATE CGAL::CGAL)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
