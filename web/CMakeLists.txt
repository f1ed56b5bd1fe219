# The editor page (issue 7): TypeScript + Vite + three.js, built with npm into
# ${CMAKE_BINARY_DIR}/web, where `femesh serve` finds it (web/ beside the
# executable). `npm ci` runs only when package-lock.json (or package.json)
# changed (a stamp file); `npm run build` when a source changed.
# This directory's own CMake files go to web-build/ (see the top CMakeLists.txt),
# so the page's folder holds only the page.
option(FEMESH_BUILD_WEB "Build the browser editor page (needs Node.js >= 18 and npm)" ON)
if(NOT FEMESH_BUILD_WEB)
  return()
endif()

find_program(FEMESH_NPM npm)
find_program(FEMESH_NODE node)
if(NOT FEMESH_NPM OR NOT FEMESH_NODE)
  message(WARNING "femesh: npm/node not found: the editor page (web/) is not built and its tests are not "
                  "registered; femesh serve shows its built-in page. Run scripts/install-deps.sh.")
  return()
endif()

set(FEMESH_WEB_SOURCE ${CMAKE_CURRENT_SOURCE_DIR})
set(FEMESH_WEB_DIR ${CMAKE_BINARY_DIR}/web)
set(npm_stamp ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp)

add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${FEMESH_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  WORKING_DIRECTORY ${FEMESH_WEB_SOURCE}
  DEPENDS ${FEMESH_WEB_SOURCE}/package-lock.json ${FEMESH_WEB_SOURCE}/package.json
  COMMENT "web: npm ci (package-lock.json changed)"
  VERBATIM)

file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS
  ${FEMESH_WEB_SOURCE}/src/*.ts ${FEMESH_WEB_SOURCE}/src/*.css)
add_custom_command(
  OUTPUT ${FEMESH_WEB_DIR}/index.html
  COMMAND ${FEMESH_NPM} run --silent build -- --outDir ${FEMESH_WEB_DIR} --logLevel warn
  WORKING_DIRECTORY ${FEMESH_WEB_SOURCE}
  DEPENDS ${npm_stamp} ${web_sources} ${FEMESH_WEB_SOURCE}/index.html
          ${FEMESH_WEB_SOURCE}/vite.config.ts ${FEMESH_WEB_SOURCE}/tsconfig.json
  COMMENT "web: type check and build the editor page into ${FEMESH_WEB_DIR}"
  VERBATIM)
add_custom_target(femesh_web ALL DEPENDS ${FEMESH_WEB_DIR}/index.html)

# End-to-end tests (web/e2e): one ctest entry per test, each with its own
# `femesh serve` on the built-in sample and a fresh headless Chromium profile.
# Screenshots go to web-artifacts/ in the build tree.
if(FEMESH_BUILD_TESTS AND EXISTS /usr/bin/chromium)
  set(web_tests drag_vertex drag_face split_edge extrude_face undo_redo build quality_colour threshold_shrink_save cutting_plane mirror click_nodes box_select boundary_load_export
    band_rule_survives_edits explicit_ids_remapped quality_always_current keys_after_controls
    glyphs_and_tree ogrid_tool second_tab_follows help_and_tooltips second_part_edited model_changes_undo model_items_edited export_without_rebuild rule_forms moved_mesh_same_geometry)
  foreach(t IN LISTS web_tests)
    add_test(NAME Web.${t}
      COMMAND ${FEMESH_NODE} ${FEMESH_WEB_SOURCE}/e2e/run.mjs
              --femesh $<TARGET_FILE:femesh> --web ${FEMESH_WEB_DIR}
              --artifacts ${CMAKE_BINARY_DIR}/web-artifacts ${t})
    set_tests_properties(Web.${t} PROPERTIES TIMEOUT 120 LABELS web)
  endforeach()
elseif(FEMESH_BUILD_TESTS)
  message(WARNING "femesh: /usr/bin/chromium not found: the editor's end-to-end tests are not registered")
endif()

# The page builds with Debian 12's own Node 18 and npm 9, without engine
# warnings (tests/web/node18_build_test.sh; Node 18 is unpacked into the build
# tree by scripts/debian-node18.sh when the installed one is newer).
if(FEMESH_BUILD_TESTS)
  add_test(NAME Web.node18_build
    COMMAND ${PROJECT_SOURCE_DIR}/tests/web/node18_build_test.sh ${FEMESH_WEB_SOURCE} ${CMAKE_BINARY_DIR}/node18)
  set_tests_properties(Web.node18_build PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS web)
endif()
