# What a user sees in ParaView (label "paraview", not in the default set): a short 2D and 3D run
# opened through pvbatch with the default (Xdmf3) and the Xdmf2 reader, and a picture of each.
# Skipped (CTest's SKIP_RETURN_CODE) where pvbatch or xvfb-run is missing.
add_test(NAME ParaView.BothReadersDrawEveryParticleIn2DAnd3D
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_check.sh $<TARGET_FILE:grit> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/runs)
set_tests_properties(ParaView.BothReadersDrawEveryParticleIn2DAnd3D PROPERTIES LABELS paraview SKIP_RETURN_CODE 77
                     TIMEOUT 300)
