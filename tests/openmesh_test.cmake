# openmesh_test (built with FAR_POLAR_BUILD_OPENMESH, see tests/CMakeLists.txt):
# far_polar::openmesh, ReadMeshFile()'s OpenMesh formats, OpenMesh's own
# CatmullClarkT as a reference (OpenMeshTools), and polar_refine reading OFF.
target_link_libraries(openmesh_test PRIVATE far_polar::openmesh OpenMeshTools)
add_dependencies(openmesh_test polar_refine)
