# Looking at runs: scripts/eom-plot's panels against a hand transcription, the units of the
# sidecar and the labels against models.def, eomsim's progress line
# on a pseudo-terminal, scripts/eomsim-sweep against single runs, eomgen stability --plot against
# known stability boundaries.
if(TARGET eomsim)
  add_test(NAME plots_eom_plot
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots/eom_plot_test.sh $<TARGET_FILE:eomsim>
                   ${CMAKE_SOURCE_DIR}/scripts/eom-plot)
  add_test(NAME plots_units
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots/units_test.sh $<TARGET_FILE:eomsim>
                   ${CMAKE_SOURCE_DIR}/scripts/eom-plot ${CMAKE_SOURCE_DIR}/models.def)
  add_test(NAME runtime_eomsim_progress
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots/eomsim_progress_test.sh $<TARGET_FILE:eomsim>)
  add_test(NAME plots_eomsim_sweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots/eomsim_sweep_test.sh $<TARGET_FILE:eomsim>
                   ${CMAKE_SOURCE_DIR}/scripts/eomsim-sweep ${CMAKE_SOURCE_DIR}/scripts/sweep-array.sbatch)
endif()
add_test(NAME plots_stability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots/stability_plot_test.sh $<TARGET_FILE:eomgen>)
