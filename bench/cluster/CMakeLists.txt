# The scaling of batch commands as Slurm array jobs (docs/slurm.md); starts its own Slurm with the
# tests' single-node cluster.
aubs_add_bench(bench_slurm_scaling bench_slurm_scaling.cpp LIBS aubs_bench_generated)
target_include_directories(bench_slurm_scaling PRIVATE "${PROJECT_SOURCE_DIR}/tests")
