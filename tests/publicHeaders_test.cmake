# Every public header compiles on its own under C++14 (what the installed
# package promises a client), twice in one translation unit (include guards),
# with -Wall -Wextra -Werror. The object library is built before the test.
file(GLOB _fp_headers RELATIVE "${PROJECT_SOURCE_DIR}/far_polar/include" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/far_polar/include/far_polar/*.h"
     "${PROJECT_SOURCE_DIR}/far_polar/include/far_polar/internal/*.h")
set(_fp_units "")
foreach(_h ${_fp_headers})
    string(MAKE_C_IDENTIFIER "${_h}" _id)
    set(_unit "${CMAKE_CURRENT_BINARY_DIR}/headerAlone/${_id}.cpp")
    file(CONFIGURE OUTPUT "${_unit}" CONTENT "#include \"${_h}\"\n#include \"${_h}\"\n")
    list(APPEND _fp_units "${_unit}")
endforeach()
add_library(publicHeadersAlone OBJECT ${_fp_units})
set_target_properties(publicHeadersAlone PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON
                                                    CXX_EXTENSIONS OFF)
target_include_directories(publicHeadersAlone PRIVATE "${PROJECT_SOURCE_DIR}/far_polar/include")
target_link_libraries(publicHeadersAlone PRIVATE OpenSubdiv::osdCPU)
target_compile_options(publicHeadersAlone PRIVATE -Wall -Wextra -Werror)
add_dependencies(publicHeaders_test publicHeadersAlone)
list(JOIN _fp_headers "," _fp_list)
target_compile_definitions(publicHeaders_test PRIVATE FAR_POLAR_PUBLIC_HEADERS="${_fp_list}")
