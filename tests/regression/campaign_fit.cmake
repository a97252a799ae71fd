# `sid fit` and `sid report` end to end on a real tiny campaign (label `campaign`): four impact runs at
# v0 = 4, 6, 8, 12 m/s on one poured 32 R x 8 R x 16 R bed, run with `sid campaign submit --local -j 2`.
add_test(NAME campaign.fit_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/campaign_fit.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_fit)
set_tests_properties(campaign.fit_report PROPERTIES LABELS campaign PROCESSORS 2 TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
