# reyes-farm through the local one-node Slurm cluster (scripts/slurm-local.sh).
# The tests that need the cluster exit 77 (skipped) when it is down, unless
# REYES_FARM_REQUIRED=1 (CI's scripts/test.sh), where that is a failure.
foreach(name usage tiles frames failure)
  add_test(NAME farm.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE_DIR:reyes_cmd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(farm.${name} PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
