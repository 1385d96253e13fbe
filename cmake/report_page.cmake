# The page of `heavesim report` (report/): its JavaScript bundled with three.js by esbuild
# into one HTML template, build/heavesim-report.html, beside the program (report/build.mjs).
# The bundle is made, not committed: report/package-lock.json pins three and esbuild, and
# scripts/setup.sh runs `npm ci` in report/. Without node or report/node_modules the rest
# of HeaveSim builds and `heavesim report` says what is missing.
find_program(HEAVESIM_NODE NAMES node nodejs)
set(HEAVESIM_REPORT_DIR ${CMAKE_SOURCE_DIR}/report)
if(HEAVESIM_NODE AND EXISTS ${HEAVESIM_REPORT_DIR}/node_modules/three/package.json
   AND EXISTS ${HEAVESIM_REPORT_DIR}/node_modules/esbuild/package.json)
  file(GLOB HEAVESIM_REPORT_SOURCES CONFIGURE_DEPENDS ${HEAVESIM_REPORT_DIR}/src/*)
  set(HEAVESIM_REPORT_PAGE ${CMAKE_BINARY_DIR}/heavesim-report.html)
  add_custom_command(
    OUTPUT ${HEAVESIM_REPORT_PAGE}
    COMMAND ${HEAVESIM_NODE} ${HEAVESIM_REPORT_DIR}/build.mjs ${HEAVESIM_REPORT_PAGE}
    DEPENDS ${HEAVESIM_REPORT_SOURCES} ${HEAVESIM_REPORT_DIR}/build.mjs ${HEAVESIM_REPORT_DIR}/package-lock.json
    WORKING_DIRECTORY ${HEAVESIM_REPORT_DIR}
    COMMENT "Bundling the report page (three.js, esbuild)"
    VERBATIM)
  add_custom_target(heavesim_report_page DEPENDS ${HEAVESIM_REPORT_PAGE})
else()
  message(WARNING "heavesim report: no page (needs node and `npm ci` in report/, as scripts/setup.sh does)")
endif()
