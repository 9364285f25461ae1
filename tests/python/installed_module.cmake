# python.installed_module_imports: cmake --install BUILD_DIR into a temporary
# prefix, then import far_polar from PREFIX/PYDIR (the build tree is on no
# path) and refine data/globe.obj with it.
set(prefix "${BUILD_DIR}/python-install-test")
file(REMOVE_RECURSE "${prefix}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                        --component far_polar
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed:\n${out}")
endif()
file(WRITE "${prefix}/check.py" "import far_polar as fp
assert fp.__file__.startswith('${prefix}/${PYDIR}/'), fp.__file__
r = fp.Refiner(fp.read_obj('${SOURCE_DIR}/data/globe.obj'))
r.refine(2)
assert r.num_poles == 2, r
assert r.positions(2).shape == (r.num_vertices(2), 3)
m = fp.read_obj('${SOURCE_DIR}/tests/data/opensubdiv-shapes/catmark_fvar_bound1.obj')
r = fp.Refiner(m)
r.refine(2)
uv, uvi = r.refine_uvs(2)
assert m.uvs()[0].shape == (38, 2) and uvi.shape == r.faces(2)[1].shape and uvi.max() < len(uv)
print('installed module OK:', fp.__file__, r)
")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${prefix}/${PYDIR}"
                        ${PYTHON} "${prefix}/check.py"
                WORKING_DIRECTORY "${prefix}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
file(REMOVE_RECURSE "${prefix}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed module failed (exit ${rc})")
endif()
