# The page template of eomsim --html: web/src/page.html with web/src/player.js and three.js
# (pinned in package.json / package-lock.json, installed by scripts/install-deps.sh through
# `npm ci`) bundled into it by esbuild (web/build-page.mjs). Without node or web/node_modules the
# page is not built and eomsim --html says so.
find_program(EOM_NODE node)
set(EOM_WEB_PAGE "" PARENT_SCOPE)
if(EOM_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three/package.json
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild/package.json)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/eom_page.html)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${EOM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build-page.mjs ${page}
    DEPENDS ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/build-page.mjs
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    COMMENT "Bundling three.js into the eomsim --html page"
    VERBATIM)
  add_custom_target(eom_web_page ALL DEPENDS ${page})
  set(EOM_WEB_PAGE ${page} PARENT_SCOPE)
else()
  message(STATUS "eomsim --html: no page (needs node and web/node_modules: scripts/install-deps.sh)")
endif()
