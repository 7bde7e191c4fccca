# The report's browser code: npm installs three.js, uPlot and esbuild from the lock file, esbuild bundles
# src/ into one script that `momentum report` inlines into each HTML file.
find_program(NPM npm REQUIRED)
set(viewer ${CMAKE_CURRENT_BINARY_DIR}/viewer.js PARENT_SCOPE)
set(viewer ${CMAKE_CURRENT_BINARY_DIR}/viewer.js)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json)
add_custom_command(OUTPUT ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.package-lock.json
  COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "npm ci (report)")
add_custom_command(OUTPUT ${viewer}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js --bundle
    --minify --format=iife --loader:.css=text --log-level=warning --outfile=${viewer}
  DEPENDS ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.package-lock.json
  COMMENT "esbuild: the report viewer")
add_custom_target(report_viewer ALL DEPENDS ${viewer})
