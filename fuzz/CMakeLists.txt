# libFuzzer harnesses for every reader and format (top-level -DVDT_FUZZ=ON,
# clang; scripts/fuzz.sh builds and runs them). The whole build already has
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt);
# the harnesses add libFuzzer's main.
set(VDT_FUZZ_HARNESSES
  "points_xyz POINTS .xyz"
  "points_node POINTS .node"
  "mesh2_off MESH2 .off"
  "mesh2_obj MESH2 .obj"
  "mesh2_ply MESH2 .ply"
  "mesh2_msh MESH2 .msh"
  "mesh3_mesh MESH3 .mesh"
  "mesh3_ele MESH3 .ele"
  "mesh3_msh MESH3 .msh"
  "poly POLY .poly"
  "gmsh_binary GMSH .msh")
set(VDT_FUZZ_TARGETS "")
foreach(h IN LISTS VDT_FUZZ_HARNESSES)
  separate_arguments(parts UNIX_COMMAND "${h}")
  list(GET parts 0 name)
  list(GET parts 1 reader)
  list(GET parts 2 ext)
  add_executable(fuzz_${name} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE VDT_FUZZ_READER=VDT_FUZZ_${reader} VDT_FUZZ_EXT="${ext}")
  target_link_libraries(fuzz_${name} PRIVATE vdt_core vdt_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND VDT_FUZZ_TARGETS fuzz_${name})
endforeach()

# Valid files of every format (ASCII and binary .msh, binary .ply) for the
# seed corpora, written by vdt's own writers: fuzz_seeds DIR.
add_executable(fuzz_seeds make_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE vdt_core vdt_warnings)
add_custom_target(fuzz_all DEPENDS ${VDT_FUZZ_TARGETS} fuzz_seeds)
