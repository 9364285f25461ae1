# FindOpenSubdiv.cmake
#
# Debian's libosd-dev ships an OpenSubdivConfig.cmake that names a static
# library the package does not contain, so find_package(OpenSubdiv CONFIG)
# fails there. This module finds the shared libraries directly.
#
# Defines the imported targets
#   OpenSubdiv::osdCPU   Far, Vtr, Sdc, Bfr and the CPU/OpenMP evaluators
#   OpenSubdiv::osdGPU   GL compute / transform-feedback evaluators and buffers
# and the variables OpenSubdiv_FOUND, OpenSubdiv_INCLUDE_DIR, OpenSubdiv_VERSION.

find_path(OpenSubdiv_INCLUDE_DIR NAMES opensubdiv/version.h)
find_library(OpenSubdiv_osdCPU_LIBRARY NAMES osdCPU)
find_library(OpenSubdiv_osdGPU_LIBRARY NAMES osdGPU)

if(OpenSubdiv_INCLUDE_DIR AND EXISTS "${OpenSubdiv_INCLUDE_DIR}/opensubdiv/version.h")
    file(STRINGS "${OpenSubdiv_INCLUDE_DIR}/opensubdiv/version.h" _osd_version_lines
         REGEX "#define OPENSUBDIV_VERSION_(MAJOR|MINOR|PATCH) ")
    foreach(_part MAJOR MINOR PATCH)
        string(REGEX REPLACE ".*OPENSUBDIV_VERSION_${_part} ([0-9]+).*" "\\1" _osd_${_part}
               "${_osd_version_lines}")
    endforeach()
    set(OpenSubdiv_VERSION "${_osd_MAJOR}.${_osd_MINOR}.${_osd_PATCH}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenSubdiv
    REQUIRED_VARS OpenSubdiv_osdCPU_LIBRARY OpenSubdiv_INCLUDE_DIR
    VERSION_VAR OpenSubdiv_VERSION)

if(OpenSubdiv_FOUND AND NOT TARGET OpenSubdiv::osdCPU)
    add_library(OpenSubdiv::osdCPU SHARED IMPORTED)
    set_target_properties(OpenSubdiv::osdCPU PROPERTIES
        IMPORTED_LOCATION "${OpenSubdiv_osdCPU_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenSubdiv_INCLUDE_DIR}")
endif()
if(OpenSubdiv_FOUND AND OpenSubdiv_osdGPU_LIBRARY AND NOT TARGET OpenSubdiv::osdGPU)
    add_library(OpenSubdiv::osdGPU SHARED IMPORTED)
    set_target_properties(OpenSubdiv::osdGPU PROPERTIES
        IMPORTED_LOCATION "${OpenSubdiv_osdGPU_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenSubdiv_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES OpenSubdiv::osdCPU)
endif()
mark_as_advanced(OpenSubdiv_INCLUDE_DIR OpenSubdiv_osdCPU_LIBRARY OpenSubdiv_osdGPU_LIBRARY)
