# Batch commands on a cluster (docs/slurm.md): Slurm's variables read by the CLI, and the sbatch
# templates of scripts/slurm run on a real single-node Slurm that test_slurm starts itself.
if(TARGET aubs)
  foreach(t slurm_shard slurm)
    aubs_add_test(test_${t} test_${t}.cpp)
    target_compile_definitions(test_${t} PRIVATE AUBS_CLI="$<TARGET_FILE:aubs>")
    add_dependencies(test_${t} aubs)
  endforeach()
  # Slurm schedules with a few seconds' latency per job; the jobs themselves are small.
  set_tests_properties(test_slurm PROPERTIES RUN_SERIAL TRUE)
endif()
