# cmake --install and cpack -G DEB (docs/install.md). The layout under a prefix P, which
# common/shared_module.h and heavesim/_paths.py find from their own files (nothing of the
# build's paths is compiled in):
#   P/bin/heavesim                          the command
#   P/lib/heavesim/heavesim-{render,import}.so   its modules
#   P/share/heavesim/{scenarios,assets,examples}  data; examples/python, examples/plugin
#   P/share/man/man1/heavesim.1
#   P/include/heavesim/winch_plugin.h, P/lib/cmake/HeaveSim/   plugin authors' (development)
#   P/${HEAVESIM_INSTALL_PYTHONDIR}/heavesim/   the Python package
# Components: runtime (all but the development files), development.
include(CMakePackageConfigHelpers)

# Debian's place for a package's Python modules under /usr; under another prefix P,
# PYTHONPATH=P/lib/python3/dist-packages (the wheel's build sets it to .., see setup.py)
set(HEAVESIM_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE STRING
    "where the Python package heavesim is installed, relative to the prefix")

install(TARGETS heavesim RUNTIME DESTINATION bin COMPONENT runtime)
install(TARGETS heavesim_render_commands heavesim_import LIBRARY DESTINATION lib/heavesim COMPONENT runtime)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenarios DESTINATION share/heavesim COMPONENT runtime)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets DESTINATION share/heavesim COMPONENT runtime
        PATTERN "*.py" EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/python DESTINATION share/heavesim/examples COMPONENT runtime)
install(FILES ${CMAKE_SOURCE_DIR}/src/plugin/example/ideal_winch.c ${CMAKE_SOURCE_DIR}/cmake/plugin_example/CMakeLists.txt
        DESTINATION share/heavesim/examples/plugin COMPONENT runtime)
install(FILES ${CMAKE_SOURCE_DIR}/docs/heavesim.1 DESTINATION share/man/man1 COMPONENT runtime)
# the report page's template (cmake/report_page.cmake), where the installed program looks
if(TARGET heavesim_report_page)
  install(FILES ${CMAKE_BINARY_DIR}/heavesim-report.html DESTINATION share/heavesim COMPONENT runtime)
endif()

# the plugin ABI: one C header, as the interface target HeaveSim::plugin_abi
set(HEAVESIM_INSTALL_INCLUDEDIR include)
add_library(heavesim_plugin_abi INTERFACE)
add_library(HeaveSim::plugin_abi ALIAS heavesim_plugin_abi)
set_target_properties(heavesim_plugin_abi PROPERTIES EXPORT_NAME plugin_abi)
target_include_directories(heavesim_plugin_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src/plugin/include> $<INSTALL_INTERFACE:${HEAVESIM_INSTALL_INCLUDEDIR}>)
install(TARGETS heavesim_plugin_abi EXPORT HeaveSimTargets COMPONENT development)
install(FILES ${CMAKE_SOURCE_DIR}/src/plugin/include/heavesim/winch_plugin.h DESTINATION ${HEAVESIM_INSTALL_INCLUDEDIR}/heavesim
        COMPONENT development)
install(EXPORT HeaveSimTargets NAMESPACE HeaveSim:: DESTINATION lib/cmake/HeaveSim COMPONENT development)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/HeaveSimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/HeaveSimConfig.cmake INSTALL_DESTINATION lib/cmake/HeaveSim
  PATH_VARS HEAVESIM_INSTALL_INCLUDEDIR)
# the plugin ABI's compatibility is its own version (HEAVESIM_WINCH_ABI_VERSION), checked at
# load; the package's version is the project's
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/HeaveSimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_BINARY_DIR}/cmake/HeaveSimConfig.cmake ${CMAKE_BINARY_DIR}/cmake/HeaveSimConfigVersion.cmake
        DESTINATION lib/cmake/HeaveSim COMPONENT development)

if(HEAVESIM_BUILD_PYTHON)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/python/heavesim DESTINATION ${HEAVESIM_INSTALL_PYTHONDIR}
          COMPONENT runtime FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed"
          PATTERN "__pycache__" EXCLUDE)
  install(TARGETS _heavesim LIBRARY DESTINATION ${HEAVESIM_INSTALL_PYTHONDIR}/heavesim COMPONENT runtime)
  # the path from the installed package to the prefix (heavesim/_paths.py)
  file(RELATIVE_PATH prefix_from_package /P/${HEAVESIM_INSTALL_PYTHONDIR}/heavesim /P)
  if(prefix_from_package STREQUAL "")
    set(prefix_from_package ".")
  endif()
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/python-install/_layout.py CONTENT
       "\"\"\"Written by cmake --install (cmake/install.cmake): the path from this package to its prefix.\"\"\"\n\nPREFIX_FROM_PACKAGE = \"${prefix_from_package}\"\n")
  install(FILES ${CMAKE_BINARY_DIR}/python-install/_layout.py DESTINATION ${HEAVESIM_INSTALL_PYTHONDIR}/heavesim
          COMPONENT runtime)
endif()

# cpack -G DEB: the libraries' packages from dpkg-shlibdeps, and what the Python package
# imports (the extension is built for this interpreter's minor version)
set(CPACK_PACKAGE_NAME heavesim)
set(CPACK_PACKAGE_VENDOR "HeaveSim")
set(CPACK_PACKAGE_CONTACT "HeaveSim maintainers <heavesim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulator of active heave compensation for offshore cranes")
set(CPACK_PACKAGE_DESCRIPTION
    "HeaveSim simulates a barge on a wave field carrying a crane whose winch holds a payload\nsteady; the heavesim command, its Python package and the winch plugin ABI.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
if(HEAVESIM_BUILD_PYTHON)
  math(EXPR next_minor "${HEAVESIM_PYTHON_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= 3.${HEAVESIM_PYTHON_VERSION_MINOR}), python3 (<< 3.${next_minor}), python3-numpy")
endif()
# `heavesim plot` runs gnuplot; everything else works without it
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox")
set(CPACK_GENERATOR DEB)
include(CPack)
