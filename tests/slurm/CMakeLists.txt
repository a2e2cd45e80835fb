# Sweeps on Slurm. The submission pieces are unit-tested without a cluster (compiled from app/cli/); the script
# test starts a real one-node cluster (scripts/slurm-cluster) and needs root and the slurm-wlm/munge packages.
set(cli_dir ${PROJECT_SOURCE_DIR}/app/cli)
infosearch_add_qtest(slurm_test_slurm_submission
  SOURCES test_slurm_submission.cpp ${cli_dir}/slurm_array_script.cpp ${cli_dir}/slurm_client.cpp
          ${cli_dir}/slurm_jobs_file.cpp
  LIBS infosearch::core Qt6::Core nlohmann_json::nlohmann_json LABELS slurm)
target_include_directories(slurm_test_slurm_submission PRIVATE ${cli_dir})
infosearch_add_qtest(slurm_test_slurm_jobs_file SOURCES test_slurm_jobs_file.cpp ${cli_dir}/slurm_jobs_file.cpp
  LIBS infosearch::core Qt6::Core nlohmann_json::nlohmann_json LABELS slurm)
target_include_directories(slurm_test_slurm_jobs_file PRIVATE ${cli_dir})

add_test(NAME slurm_test_sweep_on_cluster
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_on_cluster.sh $<TARGET_FILE:infosearch-cli>
          ${PROJECT_SOURCE_DIR}/scripts/slurm-cluster)
set_tests_properties(slurm_test_sweep_on_cluster PROPERTIES LABELS slurm TIMEOUT 300)
infosearch_set_test_cost(slurm_test_sweep_on_cluster)
