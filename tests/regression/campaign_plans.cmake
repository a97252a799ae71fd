# `sid campaign plan` (docs/campaigns.md): every shipped campaign plans; [cadence] intervals follow the wave
# (c0 ~ E^(1/3) rho^(-1/3)); the paper-scale costs of paper_base against 600k x 2e6 and BASELINE.md's rate.
foreach(mode all cadence paper)
  add_test(NAME campaign.plan_${mode}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/campaign_plans.py ${mode} $<TARGET_FILE:sid>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign_plan_${mode})
  set_tests_properties(campaign.plan_${mode} PROPERTIES LABELS unit TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
