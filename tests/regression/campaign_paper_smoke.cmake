# The paper's campaign base files end to end on small channels: re-settles of their channel's pour, the
# lunar-like grain, the bi- and tri-disperse mixtures (label long: ~3 min on a shared 2-core host).
add_test(NAME campaign.paper_smoke
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/campaign_paper_smoke.py $<TARGET_FILE:sid>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign_paper_smoke)
set_tests_properties(campaign.paper_smoke PROPERTIES LABELS "long" PROCESSORS 2 TIMEOUT 900
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
