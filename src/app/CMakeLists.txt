# The `vdt` executable: subcommand parsing and the headless commands.
file(GLOB VDT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM VDT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(vdt_app STATIC ${VDT_APP_SOURCES})
target_link_libraries(vdt_app PUBLIC vdt_render vdt_optim vdt_core CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE vdt_warnings)
add_executable(vdt main.cpp)
target_link_libraries(vdt PRIVATE vdt_app vdt_warnings)
set_target_properties(vdt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
