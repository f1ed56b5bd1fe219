add_test(NAME Cli.CommandLine
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.CommandLine PROPERTIES TIMEOUT 600)

add_test(NAME Cli.Project
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/project_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Project PROPERTIES TIMEOUT 600)

add_test(NAME Cli.QualityReport
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/quality_report_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.QualityReport PROPERTIES TIMEOUT 600)

add_test(NAME Cli.Materials
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/materials_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Materials PROPERTIES TIMEOUT 600)

add_test(NAME Cli.ProjectModel
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/project_model_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.ProjectModel PROPERTIES TIMEOUT 600)

add_test(NAME Cli.ProjectMaterials
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/project_materials_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.ProjectMaterials PROPERTIES TIMEOUT 600)
add_test(NAME Cli.Serve
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Serve PROPERTIES TIMEOUT 300)

add_test(NAME Cli.Hardening
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Hardening PROPERTIES TIMEOUT 600)

add_test(NAME Cli.LabelMaps
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/label_map_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.LabelMaps PROPERTIES TIMEOUT 600)

add_test(NAME Cli.FrustumNodeSet
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/frustum_nset_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.FrustumNodeSet PROPERTIES TIMEOUT 600)

add_test(NAME Cli.Options
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/options_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Options PROPERTIES TIMEOUT 600)
add_test(NAME Cli.Grid
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/grid_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Grid PROPERTIES TIMEOUT 600)

add_test(NAME Cli.Batch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Batch PROPERTIES TIMEOUT 1200)

# A real single-node Slurm (scripts/slurm-local.sh); skipped (77) only where
# slurm-wlm and munge cannot be installed.
add_test(NAME Cli.BatchSlurm
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/batch_slurm_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.BatchSlurm PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME Cli.Stages
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stages_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.Stages PROPERTIES TIMEOUT 600)

add_test(NAME Cli.QualityVsVtk
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/quality_vs_vtk_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Cli.QualityVsVtk PROPERTIES TIMEOUT 600)

# ctest -j starts the costliest tests first; a build folder's first run has
# no measured costs yet (Testing/Temporary/CTestCostData.txt), and these
# scripts come last in the list, so without a COST the longest would start
# last. The COSTs are seconds measured under the sanitizers (make sanitize,
# docs/security.md); only their order matters.
set_tests_properties(Cli.LabelMaps PROPERTIES COST 445)
set_tests_properties(Cli.Stages PROPERTIES COST 297)
set_tests_properties(Cli.Materials PROPERTIES COST 291)
set_tests_properties(Cli.Options PROPERTIES COST 267)
set_tests_properties(Cli.FrustumNodeSet PROPERTIES COST 138)
set_tests_properties(Cli.Grid Cli.CommandLine PROPERTIES COST 300)
set_tests_properties(Cli.ProjectMaterials Cli.Batch Cli.BatchSlurm Cli.Project Cli.ProjectModel
                     PROPERTIES COST 200)
femesh_scale_test_timeouts()
