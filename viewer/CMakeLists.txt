# The replay page's script (analysis/view.py embeds it): viewer/src bundled
# with three.js and uPlot by esbuild into ${CMAKE_BINARY_DIR}/viewer/
# aquasim-viewer.js. The packages come from viewer/node_modules, which
# scripts/bootstrap.sh installs with `npm ci` from package-lock.json; the
# build itself downloads nothing.
find_program(AQUASIM_NODE node)
set(VIEWER_MODULES ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
if(NOT AQUASIM_NODE OR NOT EXISTS ${VIEWER_MODULES}/esbuild OR NOT EXISTS ${VIEWER_MODULES}/three
   OR NOT EXISTS ${VIEWER_MODULES}/uplot)
  message(FATAL_ERROR
    "The replay viewer needs Node.js and viewer/node_modules (three.js, uPlot, esbuild from "
    "viewer/package-lock.json). Run scripts/bootstrap.sh, which installs nodejs and npm and "
    "runs `npm ci` in viewer/, or configure with -DAQUASIM_BUILD_VIEWER=OFF.")
endif()

file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
set(VIEWER_BUNDLE ${CMAKE_BINARY_DIR}/viewer/aquasim-viewer.js)
add_custom_command(
  OUTPUT ${VIEWER_BUNDLE}
  COMMAND ${AQUASIM_NODE} tools/bundle.mjs ${VIEWER_BUNDLE}
  DEPENDS ${VIEWER_SOURCES} tools/bundle.mjs ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Bundling the replay viewer (three.js, uPlot)")
add_custom_target(viewer ALL DEPENDS ${VIEWER_BUNDLE})

install(FILES ${VIEWER_BUNDLE} DESTINATION ${CMAKE_INSTALL_DATADIR}/aquasim/analysis/viewer)
