# `nvis shadows`: scenes, Embree ray casting, sampled and exact shading,
# images. nvis_shadows holds everything but the command line, so the tests
# (tests/test_scene*.cpp, tests/test_shading*.cpp) link it directly.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(tinyobjloader REQUIRED)

set(NVIS_SHADOWS_SOURCES image.cpp progress.cpp ray_scene.cpp render.cpp exact_method.cpp exact_pairs.cpp exact_cache.cpp
                          occluder_index.cpp shaft_planes.cpp run.cpp)
add_library(nvis_shadows STATIC ${NVIS_SHADOWS_SOURCES})
target_include_directories(nvis_shadows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. /usr/include/stb)
target_link_libraries(nvis_shadows PUBLIC nvis::nvis embree TBB::tbb tinyobjloader::tinyobjloader_double
                                          nlohmann_json::nlohmann_json PRIVATE nvis_instances)
nvis_warnings(nvis_shadows)

# The builder's identity, regenerated at every build (the file changes only
# with the commit), for the cache files the exact method writes.
set(NVIS_BUILD_ID_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/shadows/build_id.hpp)
add_custom_target(nvis_build_id
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${NVIS_BUILD_ID_HEADER}
                          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_id.cmake
                  BYPRODUCTS ${NVIS_BUILD_ID_HEADER})
add_dependencies(nvis_shadows nvis_build_id)
target_include_directories(nvis_shadows PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

target_sources(nvis_cli PRIVATE command.cpp)
target_link_libraries(nvis_cli PRIVATE nvis_shadows)

# The default scene's large mesh is generated, not committed: at build time
# next to the scene files, where scenes/default.json expects it.
set(NVIS_DEFAULT_MESH ${PROJECT_SOURCE_DIR}/scenes/default/lattice.obj)
add_executable(nvis_make_scenes make_scenes.cpp)
target_link_libraries(nvis_make_scenes PRIVATE CLI11::CLI11)
nvis_warnings(nvis_make_scenes)
add_custom_command(OUTPUT ${NVIS_DEFAULT_MESH}
                   COMMAND nvis_make_scenes ${NVIS_DEFAULT_MESH}
                   DEPENDS nvis_make_scenes
                   COMMENT "Generating the default scene's mesh")
add_custom_target(nvis_scenes ALL DEPENDS ${NVIS_DEFAULT_MESH})

# The real-mesh scenes' files come from Debian packages (scripts/meshes.sh),
# checked against scenes/meshes.sha256. The scanned mesh of the demo and
# its ground are made with the build; the larger meshes on demand
# (target nvis_real_meshes, which the shadows table builds).
add_executable(nvis_make_meshes make_meshes.cpp)
target_link_libraries(nvis_make_meshes PRIVATE CGAL::CGAL CLI11::CLI11)
nvis_warnings(nvis_make_meshes)
set(NVIS_SCENES ${PROJECT_SOURCE_DIR}/scenes)
set(NVIS_MESH_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/meshes.sh)
add_custom_command(OUTPUT ${NVIS_SCENES}/wuson/wuson.off ${NVIS_SCENES}/ground/tiles16.obj
                   COMMAND ${NVIS_MESH_SCRIPT} $<TARGET_FILE:nvis_make_meshes> ${NVIS_SCENES} wuson ground
                   DEPENDS nvis_make_meshes ${NVIS_MESH_SCRIPT} ${NVIS_SCENES}/meshes.sha256
                   COMMENT "Fetching the scanned mesh of the demo from assimp-testmodels")
add_custom_target(nvis_demo_meshes ALL DEPENDS ${NVIS_SCENES}/wuson/wuson.off ${NVIS_SCENES}/ground/tiles16.obj)
add_custom_target(nvis_real_meshes
                  COMMAND ${NVIS_MESH_SCRIPT} $<TARGET_FILE:nvis_make_meshes> ${NVIS_SCENES} wuson ground lion bunny
                  DEPENDS nvis_make_meshes ${NVIS_MESH_SCRIPT}
                  COMMENT "Fetching the real meshes from assimp-testmodels and libcgal-demo")

add_executable(nvis_shadows_standalone EXCLUDE_FROM_ALL standalone.cpp command.cpp)
set_target_properties(nvis_shadows_standalone PROPERTIES OUTPUT_NAME nvis-shadows RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(nvis_shadows_standalone PRIVATE nvis_shadows CLI11::CLI11)
nvis_warnings(nvis_shadows_standalone)

# Node counts with and without the builder's economies (docs/visibility.md).
add_executable(nvis_node_counts EXCLUDE_FROM_ALL node_counts.cpp)
set_target_properties(nvis_node_counts PROPERTIES OUTPUT_NAME nvis-node-counts RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(nvis_node_counts PRIVATE nvis_shadows CLI11::CLI11)
nvis_warnings(nvis_node_counts)
