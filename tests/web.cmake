# eomsim --html: eom_model.point_parents against hand-read models (tests/web/test_point_parents.c),
# eom_model.body_poses and the bodies' ellipsoids against hand-written kinematics and the spindle's
# ellipsoid (tests/web/test_body_poses.c), eom_model's joints against hand-written kinematics of
# tests/web/joints.def and models.def and rigid links at random states (tests/web/test_joints.c),
# the command line and the page's data (tests/web/html_cli_test.sh), and the page in headless
# chromium (tests/web/anim_test.mjs), which needs what scripts/install-deps.sh installs
# (chromium, web/node_modules); without it that test fails and says so, rather than passing
# untried.
if(TARGET eomsim)
  add_executable(anim_point_parents ${CMAKE_CURRENT_SOURCE_DIR}/web/test_point_parents.c)
  target_compile_options(anim_point_parents PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(anim_point_parents PRIVATE eom_runtime_test_support)
  add_test(NAME anim_point_parents COMMAND anim_point_parents)
  add_executable(anim_body_poses ${CMAKE_CURRENT_SOURCE_DIR}/web/test_body_poses.c)
  target_compile_options(anim_body_poses PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(anim_body_poses PRIVATE eom_runtime_test_support)
  add_test(NAME anim_body_poses COMMAND anim_body_poses)
  mech_generated_library(eom_web_joints ${CMAKE_CURRENT_SOURCE_DIR}/web/joints.def)
  add_executable(anim_joints ${CMAKE_CURRENT_SOURCE_DIR}/web/test_joints.c)
  target_compile_options(anim_joints PRIVATE ${EOM_STRICT_C_FLAGS})
  target_link_libraries(anim_joints PRIVATE eom_web_joints eom_runtime_test_support)
  add_test(NAME anim_joints COMMAND anim_joints)
  add_test(NAME anim_eomsim_html COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web/html_cli_test.sh $<TARGET_FILE:eomsim>)
  if(EOM_WEB_PAGE)
    add_test(NAME anim_browser
             COMMAND ${EOM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/anim_test.mjs
                     --eomsim $<TARGET_FILE:eomsim> --web ${PROJECT_SOURCE_DIR}/web
                     --out ${CMAKE_CURRENT_BINARY_DIR}/web)
  else()
    add_test(NAME anim_browser
             COMMAND sh -c "echo 'no eomsim --html page was built: run scripts/install-deps.sh and reconfigure'; exit 1")
  endif()
  set_tests_properties(anim_browser PROPERTIES TIMEOUT 180)
endif()
