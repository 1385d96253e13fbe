# The heavesim Python package (docs/python.md): the pybind11 extension _heavesim and the
# pure-Python files of heavesim/, put together in build/python/heavesim/ so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import heavesim"
# works from the build tree. Debian's interpreter by default: the one that sees Debian's
# pybind11, numpy, pandas, matplotlib and pytest (a python3 earlier on PATH may not).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the Python module is built and tested for")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# the .deb's python3 dependency (cmake/install.cmake): the extension's minor version
set(HEAVESIM_PYTHON_VERSION_MINOR ${Python3_VERSION_MINOR} CACHE INTERNAL "")
# pybind11's own lookup (FindPython) on the same interpreter
set(Python_EXECUTABLE ${Python3_EXECUTABLE})
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(HEAVESIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# NO_EXTRAS: no LTO and no strip, the build stays quick on two cores
pybind11_add_module(_heavesim MODULE NO_EXTRAS ${binding_sources})
target_link_libraries(_heavesim PRIVATE heavesim_sim heavesim_campaign)
heavesim_pch(_heavesim HEADERS ${HEAVESIM_PCH_LIBRARY} <pybind11/pybind11.h> <pybind11/stl.h> <pybind11/numpy.h>)
# campaign() starts `heavesim campaign-case` for each case: the package finds the program
# from its own folder (heavesim/_paths.py), so nothing of the build is compiled in
target_compile_definitions(_heavesim PRIVATE HEAVESIM_VERSION="${PROJECT_VERSION}")
add_dependencies(_heavesim heavesim)
set_target_properties(_heavesim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HEAVESIM_PYTHON_DIR}/heavesim)

# the pure-Python files, copied at configure time (an edited file re-runs the configure)
file(GLOB_RECURSE package_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/heavesim/*.py)
foreach(f ${package_files})
  configure_file(${f} ${HEAVESIM_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# heavesim._render: frames for the environment's rgb_array mode, an extension apart so that
# `import heavesim` does not load OSMesa (src/python/frames/frames_module.cc says why);
# in_use.cc for the checks every Data passes before C++ reads it
pybind11_add_module(_render MODULE NO_EXTRAS frames/frames_module.cc in_use.cc)
target_link_libraries(_render PRIVATE heavesim_sim heavesim_render)
set_target_properties(_render PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HEAVESIM_PYTHON_DIR}/heavesim)

# the stubs and the PEP 561 marker, beside the .py files
foreach(f _heavesim.pyi _render.pyi py.typed)
  configure_file(heavesim/${f} ${HEAVESIM_PYTHON_DIR}/heavesim/${f} COPYONLY)
endforeach()

# one name for "the package is built" (tests/python, bench)
add_custom_target(heavesim_python ALL DEPENDS _heavesim _render)
