# The GL compute path needs a GL 4.3 context (a GLFW window; the test runs
# itself under xvfb-run when there is no DISPLAY) and libosdGPU. Left out of
# sanitizer builds (scripts/sanitize.sh): the GL driver it loads is not ours.
find_package(glfw3 3.3 QUIET)
if(TARGET glfw AND TARGET OpenSubdiv::osdGPU AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize"
   AND NOT FAR_POLAR_SANITIZE)
    target_link_libraries(polarPatchGL_test PRIVATE glfw OpenSubdiv::osdGPU)
    target_compile_definitions(polarPatchGL_test PRIVATE FAR_POLAR_HAVE_GL=1)
endif()
