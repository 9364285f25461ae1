# Runs Doxygen on docs/Doxyfile and fails when it reports anything.
#   cmake -DDOXYGEN=... -DDOXYFILE=... -DSOURCE_DIR=... -DOUTPUT_DIR=... -P runDoxygen.cmake
# The Doxyfile reads SOURCE_DIR and OUTPUT_DIR from the environment; it sets
# WARN_AS_ERROR = FAIL_ON_WARNINGS and WARN_LOGFILE, and both are checked here:
# a non-zero exit status or a non-empty warning log is a failure.
foreach(_v DOXYGEN DOXYFILE SOURCE_DIR OUTPUT_DIR)
    if(NOT DEFINED ${_v})
        message(FATAL_ERROR "runDoxygen.cmake: -D${_v}=... missing")
    endif()
endforeach()
file(REMOVE_RECURSE "${OUTPUT_DIR}/html")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
set(_log "${OUTPUT_DIR}/doxygen-warnings.log")
file(REMOVE "${_log}")
set(ENV{FAR_POLAR_SOURCE_DIR} "${SOURCE_DIR}")
set(ENV{FAR_POLAR_DOXYGEN_OUT} "${OUTPUT_DIR}")
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" RESULT_VARIABLE _rc
                OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
set(_warnings "")
if(EXISTS "${_log}")
    file(READ "${_log}" _warnings)
endif()
string(STRIP "${_warnings}" _warnings)
if(NOT _rc EQUAL 0 OR NOT _warnings STREQUAL "" OR NOT EXISTS "${OUTPUT_DIR}/html/index.html")
    message(FATAL_ERROR "Doxygen on the public headers failed (exit status ${_rc}):\n"
                        "${_warnings}\n${_out}${_err}")
endif()
message(STATUS "Doxygen: no warnings; reference in ${OUTPUT_DIR}/html/index.html")
