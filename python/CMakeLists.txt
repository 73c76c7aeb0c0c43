# The Python package foid: the extension module foid._foid (pybind11) beside the pure-Python
# files of foid/, assembled in ${CMAKE_CURRENT_BINARY_DIR}/foid so that PYTHONPATH=<build>/python
# imports the build tree, and installed by `cmake --install BUILD --component python`
# (docs/python.md).
#
# Debian's python3-pybind11 and python3-numpy belong to /usr/bin/python3, which may not be the
# python3 first on PATH (a pyenv or venv one): that interpreter unless told otherwise.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "FOID_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-dev, "
                      "`bash .ci/install_dependencies.sh`), or configure with -DFOID_BUILD_PYTHON=OFF")
endif()

pybind11_add_module(foid_python MODULE src/module.cc src/python_json.cc src/python_errors.cc
                    src/in_process_jobs.cc src/service_client.cc)
set_target_properties(foid_python PROPERTIES OUTPUT_NAME _foid
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/foid)
target_include_directories(foid_python PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/client/generated)
target_link_libraries(foid_python PRIVATE foid_client_lib foid_job ${CMAKE_DL_LIBS})

# The pure-Python part, copied beside the module (configure_file re-copies on a change).
set(foid_python_files __init__.py __init__.pyi errors.py py.typed)
foreach(file IN LISTS foid_python_files)
  configure_file(foid/${file} ${CMAKE_CURRENT_BINARY_DIR}/foid/${file} COPYONLY)
endforeach()

# Where Python looks for packages installed by hand (Debian: /usr/local/lib/python3.X/dist-packages).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE foid_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FOID_PYTHON_INSTALL_DIR "${foid_python_platlib}" CACHE PATH
    "Where `cmake --install --component python` puts the package foid")
install(TARGETS foid_python LIBRARY DESTINATION ${FOID_PYTHON_INSTALL_DIR}/foid COMPONENT python)
list(TRANSFORM foid_python_files PREPEND foid/)
install(FILES ${foid_python_files} DESTINATION ${FOID_PYTHON_INSTALL_DIR}/foid COMPONENT python)
message(STATUS "foid: Python package for ${Python3_EXECUTABLE}, installed into ${FOID_PYTHON_INSTALL_DIR}")
# The interpreter the tests (tests/CMakeLists.txt) and the examples' checks run the package with.
set(FOID_PYTHON3 ${Python3_EXECUTABLE} CACHE INTERNAL "the Python of the package foid")
