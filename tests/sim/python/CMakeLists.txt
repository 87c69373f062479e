# Tests of the Python module mrms (sim/python): `python3 -m unittest`, one ctest per file,
# against the C++ tools' output (build/bin/mrm --json, build/bin/collide). Only when the
# module is built (MRMS_BUILD_PYTHON).
if(NOT TARGET mrms_python)
  return()
endif()
set(mrms_python_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "MRMS_BIN_DIR=${PROJECT_BINARY_DIR}/bin"
  "PYTHONDONTWRITEBYTECODE=1"
  "MPLBACKEND=Agg")
foreach(name metrics batch errors iso15066 replay gil refcount motion)
  add_test(NAME python_${name}_test
    COMMAND ${MRMS_PYTHON_EXECUTABLE} -m unittest -v ${name}_test
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${name}_test PROPERTIES ENVIRONMENT "${mrms_python_env}")
endforeach()

# the example of the README's "From Python": runs without a display, writes its plot here
add_test(NAME python_example_q7_sweep
  COMMAND ${MRMS_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/sim/examples/python/q7_sweep.py
          --out ${CMAKE_CURRENT_BINARY_DIR}/q7_sweep.png)
set_tests_properties(python_example_q7_sweep PROPERTIES ENVIRONMENT "${mrms_python_env}")

# the installed tree: `cmake --install --component python` into a scratch prefix, then
# import from there (not from the build tree: PYTHONPATH names only the installed folder;
# the whole tree is installed, as a user would, so the shipped data is found beside it)
set(mrms_python_prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME python_installed_import
  COMMAND sh -c "rm -rf '${mrms_python_prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${mrms_python_prefix}' > /dev/null && cd / && PYTHONPATH='${mrms_python_prefix}/${MRMS_PYTHON_INSTALL_DIR_USED}' '${MRMS_PYTHON_EXECUTABLE}' -c 'import mrms, sys; assert mrms.__file__.startswith(sys.argv[1]), mrms.__file__; print(mrms.Robot.from_urdf().metrics(mrms.postures()[\"q_min\"]).mrm_kg)' '${mrms_python_prefix}'")
set_tests_properties(python_installed_import PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
