# The Python module mrms (pybind11): the metrics core and the Table I replay from Python.
# Built into build/python/mrms/ (import it with PYTHONPATH=build/python) and installed
# into MRMS_PYTHON_INSTALL_DIR.
#
# MRMS_BUILD_PYTHON is ON when pybind11 (Debian pybind11-dev, python3-dev) is found, and OFF
# in sanitizer and fuzzer builds: an extension module built with ASan only loads into a
# python3 started with LD_PRELOAD of libasan, and LSan then reports the interpreter's own
# allocations; the ASan build tests the same library code through the C++ tests.
# Debian's python3-dev and python3-numpy belong to /usr/bin/python3; an interpreter earlier
# on PATH (pyenv, conda) would lack them. -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND NOT DEFINED Python_ROOT_DIR AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)  # CMake's FindPython (Python_EXECUTABLE) for pybind11 too
find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
set(mrms_python_default OFF)
if(pybind11_FOUND AND Python_NumPy_FOUND AND NOT MRMS_SANITIZE AND NOT MRMS_BUILD_FUZZERS)
  set(mrms_python_default ON)
endif()
option(MRMS_BUILD_PYTHON "Build the Python module mrms (needs pybind11; not with sanitizers)" ${mrms_python_default})
if(NOT MRMS_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND OR NOT Python_NumPy_FOUND)
  message(FATAL_ERROR "MRMS_BUILD_PYTHON needs pybind11 and NumPy (Debian: pybind11-dev python3-dev python3-numpy)")
endif()
if(MRMS_SANITIZE OR MRMS_BUILD_FUZZERS)
  message(FATAL_ERROR "MRMS_BUILD_PYTHON is not supported with MRMS_SANITIZE / MRMS_BUILD_FUZZERS (see sim/python/CMakeLists.txt)")
endif()

# the static libraries linked into the shared module are position-independent
# (CMAKE_POSITION_INDEPENDENT_CODE in the top-level CMakeLists.txt)

set(MRMS_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/mrms)
# NO_EXTRAS: no LTO or stripping (the libraries are not LTO objects; symbols help debugging)
pybind11_add_module(mrms_python MODULE NO_EXTRAS module.cc batch_metrics.cc mujoco_errors.cc)
# the libraries only: the tools (sim/tools) are not a layer the module builds on
target_link_libraries(mrms_python PRIVATE mrms_collide mrms_studies mrms_motion mrms_options Threads::Threads)
target_include_directories(mrms_python PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(mrms_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${MRMS_PYTHON_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

# the pure-Python part and the type stubs, next to the module in the build tree
set(mrms_python_files __init__.py iso15066.py __init__.pyi iso15066.pyi py.typed)
foreach(f ${mrms_python_files})
  configure_file(mrms/${f} ${MRMS_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# below the install prefix; Debian's python3 reads PREFIX/lib/python3.X/dist-packages for
# both /usr and /usr/local
set(MRMS_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the Python package mrms (relative to the prefix)")
install(TARGETS mrms_python LIBRARY DESTINATION ${MRMS_PYTHON_INSTALL_DIR}/mrms COMPONENT python)
list(TRANSFORM mrms_python_files PREPEND mrms/)
install(FILES ${mrms_python_files} DESTINATION ${MRMS_PYTHON_INSTALL_DIR}/mrms COMPONENT python)

# for the tests (tests/sim/python) and the example
set(MRMS_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "python3 the module is built for")
set(MRMS_PYTHON_INSTALL_DIR_USED ${MRMS_PYTHON_INSTALL_DIR} CACHE INTERNAL "")
