# Energies, gradients and the optimiser schemes. Uses core only.
file(GLOB_RECURSE VDT_OPTIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vdt_optim STATIC ${VDT_OPTIM_SOURCES})
target_link_libraries(vdt_optim PUBLIC vdt_core TBB::tbb PRIVATE vdt_warnings)
