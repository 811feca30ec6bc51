# One test executable per library; each test is registered with ctest
# individually (gtest_discover_tests) so failures name the property that broke.
find_package(GTest REQUIRED)
find_package(CGAL REQUIRED) # reference predicates for cross-checks, tests only
include(GoogleTest)

set(VDT_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(vdt_test name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/tbb_thread_limit.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} vdt_core GTest::gtest_main vdt_warnings)
  target_compile_definitions(${name} PRIVATE VDT_TEST_DATA="${VDT_TEST_DATA}"
                                             VDT_EXECUTABLE="$<TARGET_FILE:vdt>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

vdt_test(test_core core vdt_core CGAL::CGAL)
vdt_test(test_optim optim vdt_optim nlohmann_json::nlohmann_json)
vdt_test(test_worker worker vdt_optim)
vdt_test(test_render render vdt_render)
vdt_test(test_ui ui vdt_ui)
vdt_test(test_app app vdt_app nlohmann_json::nlohmann_json)
add_dependencies(test_app vdt)
