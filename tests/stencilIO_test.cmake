# A second, independent reader of the stencil format: tests/stencilIOReader_test.py,
# written from docs/stencil-format.md alone (Python's struct and zlib), reads
# polar_refine's files (vertex chain and face-varying channels) and compares
# with polar_refine --out.
add_dependencies(stencilIO_test polar_refine)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME StencilFormat.PythonReaderFromTheDocumentReproducesOut
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stencilIOReader_test.py
                     ${PROJECT_BINARY_DIR}/bin/polar_refine ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR})
endif()
