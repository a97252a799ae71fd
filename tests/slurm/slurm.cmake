# Tests on a real Slurm (label `slurm`, in the default suite): tests/slurm/localhost_slurm.sh starts munged,
# slurmctld and slurmd from Debian's slurm-wlm as a one-node 2-CPU cluster in the test's directory and tears it
# down after. If Slurm cannot start the test fails with the daemons' log lines (no silent skip); on a box where
# it cannot run, `ctest -LE slurm` leaves these out (docs/campaigns.md). One cluster at a time (RESOURCE_LOCK).
set(SID_SLURM_HARNESS ${CMAKE_CURRENT_LIST_DIR}/localhost_slurm.sh)
set(SID_SLURM_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

add_test(NAME slurm.srun
         COMMAND ${SID_SLURM_HARNESS} ${CMAKE_CURRENT_BINARY_DIR}/slurm_srun
                 /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/srun_ranks.py $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bed_526.data ${CMAKE_CURRENT_BINARY_DIR}/slurm_srun/test)
set_tests_properties(slurm.srun PROPERTIES LABELS "slurm;mpi" PROCESSORS 2 TIMEOUT 180
                     RESOURCE_LOCK localhost_slurm ENVIRONMENT "${SID_SLURM_ENV}")

# The plain templates jobs/slurm/*.sbatch: a tiny channel prepared, an impact run preempted (SIGUSR1 as at the
# time limit), requeued on exit 75, resumed bit for bit against the straight run.
add_test(NAME slurm.templates
         COMMAND ${SID_SLURM_HARNESS} ${CMAKE_CURRENT_BINARY_DIR}/slurm_templates
                 /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/job_templates.py $<TARGET_FILE:sid> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_templates/test)
set_tests_properties(slurm.templates PROPERTIES LABELS "slurm;mpi" PROCESSORS 2 TIMEOUT 400
                     RESOURCE_LOCK localhost_slurm ENVIRONMENT "${SID_SLURM_ENV}")

# `sid campaign` on that Slurm: a 3-run campaign of tiny channels, one run preempted mid-run (SIGUSR1, exit 75,
# requeue), all done, the preempted one bit for bit as a straight run, collect with three rows.
add_test(NAME slurm.campaign
         COMMAND ${SID_SLURM_HARNESS} ${CMAKE_CURRENT_BINARY_DIR}/slurm_campaign
                 /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/campaign_run.py slurm $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_campaign/test)
set_tests_properties(slurm.campaign PROPERTIES LABELS "slurm;mpi" PROCESSORS 2 TIMEOUT 400
                     RESOURCE_LOCK localhost_slurm ENVIRONMENT "${SID_SLURM_ENV}")

# The same state machine without Slurm (`submit --local -j 2`, stopped by SIGTERM and submitted again): it runs
# wherever sid builds, also where Slurm cannot start.
add_test(NAME campaign.local
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/campaign_run.py local $<TARGET_FILE:sid>
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_local)
set_tests_properties(campaign.local PROPERTIES LABELS "faults" PROCESSORS 2 TIMEOUT 400
                     ENVIRONMENT "${SID_SLURM_ENV}")
